// certmesh/geom/predicates.hpp — exact orientation and in-circle predicates.
//
// All answers are exact signs (-1, 0, +1). orient2d brings the three points to a common
// denominator (a similarity with a positive factor: the sign is unchanged) and decides on the
// integer numerators, in fixed-width limbs when they fit (geom/integer_predicates.hpp), in GMP
// integers otherwise: no gcd is taken. incircle is computed in rational arithmetic.
//  orient2d(a, b, c)    > 0  iff a, b, c are counter-clockwise (left turn)
//  incircle(a, b, c, d) > 0  iff d is strictly inside the circle through the CCW
//                            triangle a, b, c (sign flips for a CW triangle)
// Segment tests (point on segment, segment/segment relation) are in geom/segment.hpp,
// included here so that one include gives all exact predicates.
#pragma once

#include "certmesh/geom/point.hpp"
#include "certmesh/geom/segment.hpp"

namespace certmesh {

int orient2d(const Point2& a, const Point2& b, const Point2& c);

inline int incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const Point2 ad = a - d, bd = b - d, cd = c - d;
  const Rational la = squared_length(ad), lb = squared_length(bd), lc = squared_length(cd);
  const Rational det = la * cross(bd, cd) - lb * cross(ad, cd) + lc * cross(ad, bd);
  return sign_of(det);
}

}  // namespace certmesh
