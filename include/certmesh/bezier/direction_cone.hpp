// certmesh/bezier/direction_cone.hpp — the angular sector spanned by a set of vectors,
// when it is pointed (strictly less than 180°), decided with exact cross/dot signs.
//
//            hi
//           /        every vector lies in the closed sector swept counter-clockwise
//          /  . v    from lo to hi; the sector is < 180°, so it lies in an open half
//   apex  +------ lo plane {x : dot(d, x) > 0} (e.g. d = lo + hi normalised).
//
// A set of vectors has a pointed cone iff 0 is not in its convex hull, i.e. iff some
// direction d has dot(d, v) > 0 for all of them. That is the exact certificate used for
// regularity (hodograph coefficients, paper Sec. 3.1 "regular"), monotone curves (no
// self-intersection) and for curves leaving a shared end point (curve_intersection.hpp).
// Lives in bezier/ because only the curve algorithms use it so far.
#pragma once

#include "certmesh/geom/point.hpp"

#include <optional>
#include <vector>

namespace certmesh {

inline bool is_zero_vector(const Point2& v) { return sign_of(v.x) == 0 && sign_of(v.y) == 0; }

struct DirectionCone {
  Point2 lo;  // clockwise-most vector
  Point2 hi;  // counter-clockwise-most vector (angle lo -> hi CCW in [0°, 180°))
};

// The pointed cone of `vectors`; nullopt when it is empty, contains a zero vector, or the
// vectors do not fit in an open half plane (0 in their convex hull).
std::optional<DirectionCone> pointed_cone(const std::vector<Point2>& vectors);

// v != 0 lies in the closed sector of the cone.
bool cone_contains(const DirectionCone& cone, const Point2& v);

// The two closed sectors share a ray (so they meet outside the apex).
bool cones_overlap(const DirectionCone& a, const DirectionCone& b);

}  // namespace certmesh
