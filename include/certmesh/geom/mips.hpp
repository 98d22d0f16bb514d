// certmesh/geom/mips.hpp — MIPS distortion of straight triangles (Appendix B).
//
// MIPS of the linear map from the equilateral triangle onto (a, b, c) is
// sigma1/sigma2 + sigma2/sigma1 = S / (sqrt(3) D), with S the sum of the squared edge
// lengths and D the doubled signed area (CCW positive). It is 2 for an equilateral
// triangle. Square roots are avoided by working with squares: MIPS^2 = S^2 / (3 D^2).
//
// Worst case over triangles with all angles >= phi (t = tan phi): the isosceles triangle
// with two angles phi, MIPS = (3 + t^2) / (sqrt(3) t) — this is mu_phi of Sec. 5.1/5.4.1;
// the paper's 3.4915.. belongs to 28.6°, t = 109/200 gives 3.4927...
#pragma once

#include "certmesh/exact/fixed_int.hpp"
#include "certmesh/exact/number.hpp"
#include "certmesh/geom/point.hpp"

#include <array>
#include <optional>

namespace certmesh {

// S^2 / (3 D^2); nullopt when D <= 0 (CW or degenerate: MIPS undefined or unbounded).
std::optional<Rational> linear_mips_squared(const Point2& a, const Point2& b, const Point2& c);

// S and D over one common denominator of the coordinates, as integers s, a (the same positive
// factor on both: MIPS^2 = s^2 / (3 a^2)): MIPS values compared without forming reduced
// quotients (no gcd), for the many comparisons of coarsening. nullopt when D <= 0.
struct LinearMipsParts {
  Integer s, a;
};
std::optional<LinearMipsParts> linear_mips_parts(const Point2& a, const Point2& b, const Point2& c);
// The same from integer coordinates v = (ax, ay, bx, by, cx, cy), each below 2^125, that are
// the true ones times one positive factor (cdt/kernel.hpp's aligned points): s and a scale
// by its square alike, so MIPS is the same.
std::optional<LinearMipsParts> linear_mips_parts_of_integers(const std::array<FixedInt<2>, 6>& v);
// s^2 / (3 a^2) in lowest terms (linear_mips_squared's value); a > 0.
Rational mips_squared_of(const LinearMipsParts& p);
// -1, 0, +1 as MIPS(x) <, =, > MIPS(y) (a > 0 and s >= 0 in both).
int compare_mips(const LinearMipsParts& x, const LinearMipsParts& y);
// MIPS^2 <= mu2 (mu2 >= 0).
bool mips_squared_at_most(const LinearMipsParts& x, const Rational& mu2);

// D > 0 and MIPS <= mu (mu >= 0), tested as S^2 <= 3 mu^2 D^2.
bool linear_mips_at_most(const Point2& a, const Point2& b, const Point2& c, const Rational& mu);

// mu_phi^2 = (3 + t^2)^2 / (3 t^2) for t = tan(phi) > 0 (std::invalid_argument otherwise).
Rational worst_mips_squared_for_min_angle(const Rational& tan_phi);

}  // namespace certmesh
