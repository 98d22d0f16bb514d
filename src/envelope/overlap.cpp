#include "certmesh/envelope/overlap.hpp"

#include "certmesh/geom/predicates.hpp"

#include <algorithm>

namespace certmesh::envelope {

namespace {

Triangle2 counter_clockwise(const Triangle2& t) {
  if (triangle_area2(t).sign() < 0) return {t[0], t[2], t[1]};
  return t;
}

// Some edge line of a (CCW) has all of b in its closed outer half-plane.
bool edge_of_separates(const Triangle2& a, const Triangle2& b) {
  for (std::size_t k = 0; k < 3; ++k) {
    const Point2& p = a[k];
    const Point2& q = a[(k + 1) % 3];
    if (std::all_of(b.begin(), b.end(), [&](const Point2& x) { return orient2d(p, q, x) <= 0; }))
      return true;
  }
  return false;
}

// Which point of segment [s0, s1] is nearest to v: 0 = s0, 1 = s1, 2 = an interior point.
int closest_point_kind(const Point2& v, const Point2& s0, const Point2& s1) {
  if (dot(v - s0, s1 - s0).sign() <= 0) return 0;
  if (dot(v - s1, s0 - s1).sign() <= 0) return 1;
  return 2;
}

// Some vertex of a lies nearer than sqrt(threshold) to an edge of b, not counting the
// distance between two on-curve vertices.
bool vertex_edge_nearer(const Triangle2& a, const std::array<bool, 3>& a_on, const Triangle2& b,
                        const std::array<bool, 3>& b_on, const Rational& threshold) {
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t m = 0; m < 3; ++m) {
      const std::size_t m1 = (m + 1) % 3;
      const int kind = closest_point_kind(a[k], b[m], b[m1]);
      const bool exempt = a_on[k] && ((kind == 0 && b_on[m]) || (kind == 1 && b_on[m1]));
      if (!exempt && point_segment_squared_distance(a[k], b[m], b[m1]) < threshold) return true;
    }
  return false;
}

}  // namespace

Rational triangle_area2(const Triangle2& t) { return cross(t[1] - t[0], t[2] - t[0]); }

bool interiors_overlap(const Triangle2& a, const Triangle2& b) {
  if (triangle_area2(a).sign() == 0 || triangle_area2(b).sign() == 0) return false;
  const Triangle2 ca = counter_clockwise(a);
  const Triangle2 cb = counter_clockwise(b);
  // Convex polygons with disjoint interiors are separated by an edge line of one of them.
  return !edge_of_separates(ca, cb) && !edge_of_separates(cb, ca);
}

bool closer_than_margin(const Triangle2& a, const std::array<bool, 3>& a_on_curve,
                        const Triangle2& b, const std::array<bool, 3>& b_on_curve,
                        const Rational& lambda) {
  // The margin is relative to the SMALLER of the two elements (each measured by its own
  // longest edge): near a sharp corner a large corner-piece envelope sits at a distance
  // proportional to the corner radius from the small envelopes beyond the other curve's q,
  // and a margin relative to the larger one would shrink the corner forever (the ratio is
  // scale invariant). Relative to the smaller one, bisection still removes every violation.
  auto longest_edge = [](const Triangle2& t) {
    Rational l(0);
    for (std::size_t k = 0; k < 3; ++k) l = std::max(l, squared_distance(t[k], t[(k + 1) % 3]));
    return l;
  };
  const Rational threshold = lambda * lambda * std::min(longest_edge(a), longest_edge(b));
  if (threshold.sign() <= 0) return false;  // nothing is nearer than distance 0
  if (interiors_overlap(a, b)) return true;
  // Distance 0 away from vertex pairs: crossing or collinear overlapping edges.
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t m = 0; m < 3; ++m) {
      const SegmentRelation r = segment_relation(a[k], a[(k + 1) % 3], b[m], b[(m + 1) % 3]);
      if (r == SegmentRelation::Crossing || r == SegmentRelation::Overlapping) return true;
    }
  // Otherwise the closed triangles' distance is attained between a vertex of one and an
  // edge of the other.
  return vertex_edge_nearer(a, a_on_curve, b, b_on_curve, threshold) ||
         vertex_edge_nearer(b, b_on_curve, a, a_on_curve, threshold);
}

}  // namespace certmesh::envelope
