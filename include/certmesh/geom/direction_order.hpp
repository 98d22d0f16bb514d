// certmesh/geom/direction_order.hpp — exact angular order of direction vectors.
//
// Directions are sorted counter-clockwise starting at the positive x axis:
//
//        2nd |  1st        half 0: y > 0, or y == 0 and x > 0   (angles [0°, 180°))
//     -------+------->     half 1: y < 0, or y == 0 and x < 0   (angles [180°, 360°))
//        3rd |  4th        within a half, u before v iff cross(u, v) > 0
//
// Used to order the curve ends and envelope edges around a vertex (joints, Sec. 4.2;
// outer angles, step 2b of Sec. 5.2). Parallel directions compare equal.
#pragma once

#include "certmesh/geom/point.hpp"

namespace certmesh {

// -1, 0, +1: direction u comes before, together with, after v (u, v nonzero).
inline int compare_directions(const Point2& u, const Point2& v) {
  auto half = [](const Point2& d) { return (d.y.sign() > 0 || (d.y.sign() == 0 && d.x.sign() > 0)) ? 0 : 1; };
  const int hu = half(u), hv = half(v);
  if (hu != hv) return hu < hv ? -1 : 1;
  return -sign_of(cross(u, v));
}

inline bool direction_less(const Point2& u, const Point2& v) { return compare_directions(u, v) < 0; }

}  // namespace certmesh
