// certmesh/bezier/barycentric.hpp — exact barycentric coordinates on a triangle domain.
//
// A Bary (u0, u1, u2) with u0 + u1 + u2 = 1 names the point u0 v0 + u1 v1 + u2 v2 of a
// domain triangle v0, v1, v2 (counter-clockwise, as in bezier/triangle.hpp). Corners are
// (1,0,0), (0,1,0), (0,0,1); coordinates outside [0, 1] name points outside the domain.
//
//  Linear domain triangle given by points (a, b, c):  u0 = [p b c] / [a b c],
//  u1 = [a p c] / [a b c], u2 = [a b p] / [a b c], with [x y z] = cross(y - x, z - x).
#pragma once

#include "certmesh/geom/point.hpp"

#include <array>

namespace certmesh {

using Bary = std::array<Rational, 3>;

inline Bary bary_corner(int l) {
  Bary b{Rational(0), Rational(0), Rational(0)};
  b[static_cast<std::size_t>(l)] = Rational(1);
  return b;
}

inline Bary bary_midpoint(const Bary& a, const Bary& b) {
  const Rational half(1, 2);
  return {half * (a[0] + b[0]), half * (a[1] + b[1]), half * (a[2] + b[2])};
}

// The point with barycentrics b in the triangle whose corners have barycentrics c
// (composition of sub-domain parameterisations).
inline Bary bary_compose(const std::array<Bary, 3>& c, const Bary& b) {
  Bary r;
  for (std::size_t m = 0; m < 3; ++m) r[m] = b[0] * c[0][m] + b[1] * c[1][m] + b[2] * c[2][m];
  return r;
}

// Signed determinant of three barycentric points: the area ratio of the sub-triangle they
// span to the domain triangle (positive when they are counter-clockwise).
inline Rational bary_area_ratio(const std::array<Bary, 3>& c) {
  return c[0][0] * (c[1][1] * c[2][2] - c[1][2] * c[2][1]) -
         c[0][1] * (c[1][0] * c[2][2] - c[1][2] * c[2][0]) +
         c[0][2] * (c[1][0] * c[2][1] - c[1][1] * c[2][0]);
}

// Barycentrics of p with respect to the triangle (a, b, c); InputError when the triangle
// is degenerate (zero area).
Bary barycentric_of(const Point2& p, const std::array<Point2, 3>& tri);

// The point named by barycentrics u on the linear triangle tri.
inline Point2 point_of(const Bary& u, const std::array<Point2, 3>& tri) {
  return u[0] * tri[0] + u[1] * tri[1] + u[2] * tri[2];
}

}  // namespace certmesh
