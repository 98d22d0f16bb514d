// certmesh/geom/circumcenter.hpp — exact and grid-rounded circumcenters.
//
// DESIGN.md "Bit growth": circumcenters of circumcenters grow their bit lengths twofold, so
// every point the mesher is free to move (Chew Steiner points, Sec. 5.2 step (3);
// envelope apexes) is rounded to a dyadic grid 2^-m Z chosen from the local size r.
//
// Rule (grid_exponent_for): with e = floor_log2(r^2) (so r^2 >= 2^e) take
//   m = ceil((2k - 1 - e) / 2).
// Rounding each coordinate to 2^-m Z moves it by at most 2^-(m+1), so the squared move
// is <= 2 * 2^-(2m+2) = 2^-(2m+1) <= 2^(e-2k) <= 2^-2k r^2, i.e. |p - center| <= 2^-k r,
// guaranteed by construction. Callers re-check the properties they need on p exactly.
#pragma once

#include "certmesh/exact/number.hpp"
#include "certmesh/geom/point.hpp"

namespace certmesh {

// Exact circumcenter; std::invalid_argument when a, b, c are collinear.
Point2 circumcenter(const Point2& a, const Point2& b, const Point2& c);
Rational circumradius_squared(const Point2& a, const Point2& b, const Point2& c);

// Each coordinate rounded to the nearest point of 2^-m Z (ties to even).
Point2 round_to_dyadic_grid(const Point2& p, long m);

// The m of the rule above, for r_squared > 0 (std::invalid_argument otherwise).
long grid_exponent_for(const Rational& r_squared, int k);

struct RoundedPoint {
  Point2 p;
  long grid_exponent_m;
};

// Circumcenter rounded to 2^-m Z with m = grid_exponent_for(r^2, k):
// squared_distance(p, circumcenter) <= 2^-2k r^2.
RoundedPoint rounded_circumcenter(const Point2& a, const Point2& b, const Point2& c, int k = 20);

}  // namespace certmesh
