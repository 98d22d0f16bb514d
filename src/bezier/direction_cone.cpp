// Incremental pointed-cone construction. With the current sector [lo, hi] (< 180°) and a
// new vector v, let a = sign cross(lo, v), b = sign cross(hi, v):
//   a >= 0, b <= 0  v inside (a == 0 or b == 0 need the same direction, dot > 0)
//   a > 0,  b > 0   v beyond hi, within 180° of lo   -> hi = v
//   a < 0,  b < 0   v beyond lo, within 180° of hi   -> lo = v
//   a < 0,  b > 0   v opposite the sector: no half plane holds all of them
#include "certmesh/bezier/direction_cone.hpp"

namespace certmesh {

std::optional<DirectionCone> pointed_cone(const std::vector<Point2>& vectors) {
  if (vectors.empty() || is_zero_vector(vectors.front())) return std::nullopt;
  DirectionCone cone{vectors.front(), vectors.front()};
  for (std::size_t i = 1; i < vectors.size(); ++i) {
    const Point2& v = vectors[i];
    if (is_zero_vector(v)) return std::nullopt;
    const int a = sign_of(cross(cone.lo, v));
    const int b = sign_of(cross(cone.hi, v));
    if (a == 0 && sign_of(dot(cone.lo, v)) < 0) return std::nullopt;
    if (b == 0 && sign_of(dot(cone.hi, v)) < 0) return std::nullopt;
    if (a >= 0 && b <= 0) continue;
    if (a > 0 && b > 0) {
      cone.hi = v;
    } else if (a < 0 && b < 0) {
      cone.lo = v;
    } else {
      return std::nullopt;
    }
  }
  return cone;
}

bool cone_contains(const DirectionCone& cone, const Point2& v) {
  if (is_zero_vector(v)) return false;
  const int a = sign_of(cross(cone.lo, v));
  const int b = sign_of(cross(cone.hi, v));
  if (a == 0 && sign_of(dot(cone.lo, v)) < 0) return false;
  if (b == 0 && sign_of(dot(cone.hi, v)) < 0) return false;
  return a >= 0 && b <= 0;
}

bool cones_overlap(const DirectionCone& a, const DirectionCone& b) {
  // Two arcs of the circle, each shorter than a half circle, meet iff an end of one lies
  // in the other.
  return cone_contains(a, b.lo) || cone_contains(a, b.hi) || cone_contains(b, a.lo) ||
         cone_contains(b, a.hi);
}

}  // namespace certmesh
