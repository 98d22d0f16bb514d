// certmesh/envelope/warp_quality.hpp — certified MIPS of a Bézier triangle relative to an
// arbitrary straight domain triangle (the warp maps g of Def. 4.1 / Construction 4.2 map
// their envelope triangle, not the equilateral one; Sec. 5.2.1, condition (2c)).
//
// Convention of bezier/jacobian.hpp (derivatives on the unit right triangle with
// v0 = (1,0), v1 = (0,1), v2 = (0,0), u = u0, v = u1): a domain point is
// v2 + u e1 + v e2 with e1 = v0 - v2, e2 = v1 - v2, and x_u, x_v are derivative_u/_v of
// the map. With X = [x_u x_v] and E = [e1 e2], the Jacobian of g over the domain is X E^-1:
//
//   MIPS = |X E^-1|_F^2 / det(X E^-1)
//        = (|e2|^2 |x_u|^2 - 2 (e1.e2) x_u.x_v + |e1|^2 |x_v|^2) / (det E * det X)
//
// (|X adj E|_F^2 expanded; adj E = det E * E^-1). det E = cross(e1, e2) = doubled area > 0.
// For the equilateral domain (|e1| = |e2| = 1, e1.e2 = 1/2, det E = sqrt3/2) this is
// (2/sqrt3) (|x_u|^2 - x_u.x_v + |x_v|^2) / det X, the MIPS of quality/ (DESIGN.md).
// Numerator N and det X are Bernstein polynomials of degree 2(n-1); the test is termwise on
// the difference: MIPS <= mu on a piece if every det X coefficient is > 0 and every
// coefficient of mu det E det X - N is >= 0 (sharper than the paper's max N / min det,
// equally sound by the convex hull property),
// refined by 1-to-4 subdivision of the domain (Leroy 2008) up to `depth` levels.
// Implementation: map and domain are scaled to integers (MIPS is invariant under both
// scalings), N and det X become Integer nets with quality/'s scale convention
// (IntegerJacobianNets with q := N), tested and bounded by quality/'s quotient_at_most and
// max_quotient_enclosure (certified_tests.hpp, enclosures.hpp: one subdivision code for both);
// the quality module's own tests are the equilateral special case of this one. Corner
// coefficients of each piece are exact values: one of them with N > mu detE detX (or
// det X <= 0) is an exact counterexample (Fails).
#pragma once

#include "certmesh/bezier/barycentric.hpp"
#include "certmesh/bezier/certainty.hpp"
#include "certmesh/bezier/rational_jacobian.hpp"
#include "certmesh/bezier/triangle.hpp"
#include "certmesh/exact/number.hpp"

#include <array>
#include <optional>

namespace certmesh::envelope {

// Gram matrix of E (the domain's metric): |e1|^2, e1.e2, |e2|^2.
struct DomainMetric {
  Rational e1e1, e1e2, e2e2;
};
DomainMetric domain_metric(const std::array<Point2, 3>& domain);

// N for any metric (for (1, 1/2, 1), the equilateral one, N is quality's Q exactly).
BernsteinTriangle<Rational> mips_numerator_net(const BezierTriangle& g, const DomainMetric& metric);

// The scalar nets of one map: N (numerator above) and det X, both of degree 2(n-1), and
// the constant det E (> 0 for a CCW domain). MIPS(u) = N(u) / (det_e * det_x(u)).
struct WarpMipsNets {
  BernsteinTriangle<Rational> numerator;
  BernsteinTriangle<Rational> det_x;
  Rational det_e;
};

// InputError for a degree-0 map or a domain that is not CCW (det E <= 0).
WarpMipsNets warp_mips_nets(const BezierTriangle& g, const std::array<Point2, 3>& domain);

// MIPS of g relative to domain at barycentrics u, exactly; nullopt where det X <= 0.
std::optional<Rational> warp_mips_at(const BezierTriangle& g, const std::array<Point2, 3>& domain,
                                     const Bary& u);

// Certified "MIPS <= mu everywhere on the domain" (Holds / Fails with an exact witness /
// Undecided at the depth limit).
Certainty warp_mips_at_most(const BezierTriangle& g, const std::array<Point2, 3>& domain,
                            const Rational& mu, int depth);

// Certified upper bound of the MIPS over the domain (refining the worst pieces up to
// `depth` levels); nullopt when det X > 0 could not be certified (no finite bound).
std::optional<Rational> warp_mips_upper(const BezierTriangle& g, const std::array<Point2, 3>& domain,
                                        int depth);

// Rational maps F = X / w (bezier/rational_jacobian.hpp): with N_u = X_u w - X w_u the
// derivative is F_u = N_u / w^2, so the formula above becomes
//   MIPS = (|e2|^2 |N_u|^2 - 2 (e1.e2) N_u.N_v + |e1|^2 |N_v|^2) / (det E * w D),
// numerator (degree 4n - 2) over det E * w D (4n - 3) from rational_metric_quotient_nets,
// certified by the same termwise quotient test and subdivision (det E folded into the
// denominator net). The weights must be positive (InputError otherwise).
Certainty rational_warp_mips_at_most(const RationalBezierTriangle& g, const std::array<Point2, 3>& domain,
                                     const Rational& mu, int depth);
// The same from the factors shared with the scaled Jacobian test (warp.hpp's check_warp).
Certainty rational_warp_mips_at_most(const RationalJacobianFactors& f, const std::array<Point2, 3>& domain,
                                     const Rational& mu, int depth);
std::optional<Rational> rational_warp_mips_upper(const RationalBezierTriangle& g, const std::array<Point2, 3>& domain,
                                                 int depth);

}  // namespace certmesh::envelope
