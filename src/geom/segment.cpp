#include "certmesh/geom/segment.hpp"

#include "certmesh/geom/predicates.hpp"

#include <algorithm>

namespace certmesh {

namespace {

bool within_box(const Point2& p, const Point2& a, const Point2& b) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Common part of collinear non-degenerate [a, b] and [c, d] as parameters along a->b,
// scaled by |b - a|^2: the interval [lo, hi] (empty when lo > hi).
struct CollinearOverlap {
  Rational lo, hi;
};

CollinearOverlap collinear_overlap(const Point2& a, const Point2& b, const Point2& c,
                                   const Point2& d) {
  const Point2 dir = b - a;
  const Rational sc = dot(c - a, dir), sd = dot(d - a, dir);
  return {std::max(Rational(0), std::min(sc, sd)), std::min(squared_length(dir), std::max(sc, sd))};
}

}  // namespace

bool point_on_segment(const Point2& p, const Point2& a, const Point2& b) {
  return orient2d(a, b, p) == 0 && within_box(p, a, b);
}

SegmentRelation segment_relation(const Point2& a, const Point2& b, const Point2& c,
                                 const Point2& d) {
  if (a == b) return point_on_segment(a, c, d) ? SegmentRelation::TouchAtEndpoint : SegmentRelation::Disjoint;
  if (c == d) return point_on_segment(c, a, b) ? SegmentRelation::TouchAtEndpoint : SegmentRelation::Disjoint;
  const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
  const int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  if (o1 == 0 && o2 == 0) {
    const CollinearOverlap ov = collinear_overlap(a, b, c, d);
    if (ov.lo > ov.hi) return SegmentRelation::Disjoint;
    return ov.lo == ov.hi ? SegmentRelation::TouchAtEndpoint : SegmentRelation::Overlapping;
  }
  if (o1 * o2 > 0 || o3 * o4 > 0) return SegmentRelation::Disjoint;
  if (o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) return SegmentRelation::Crossing;
  return SegmentRelation::TouchAtEndpoint;
}

std::optional<Point2> segment_intersection_point(const Point2& a, const Point2& b,
                                                 const Point2& c, const Point2& d) {
  const SegmentRelation rel = segment_relation(a, b, c, d);
  if (rel == SegmentRelation::Disjoint || rel == SegmentRelation::Overlapping) return std::nullopt;
  if (a == b) return a;
  if (c == d) return c;
  const Point2 ab = b - a, cd = d - c;
  const Rational denom = cross(ab, cd);
  if (denom.is_zero()) {  // collinear, meeting end to end in one point
    const CollinearOverlap ov = collinear_overlap(a, b, c, d);
    return a + ab * (ov.lo / squared_length(ab));
  }
  return a + ab * (cross(c - a, cd) / denom);
}

Rational point_segment_squared_distance(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const Rational len2 = squared_length(ab);
  if (len2.is_zero()) return squared_distance(p, a);
  const Rational t = std::clamp(dot(p - a, ab) / len2, Rational(0), Rational(1));
  return squared_distance(p, a + ab * t);
}

Rational closed_segments_squared_distance(const Point2& a, const Point2& b, const Point2& c,
                                          const Point2& d) {
  if (segment_relation(a, b, c, d) != SegmentRelation::Disjoint) return Rational(0);
  // Disjoint segments: the closest pair involves an end point of one of them.
  return std::min({point_segment_squared_distance(a, c, d), point_segment_squared_distance(b, c, d),
                   point_segment_squared_distance(c, a, b), point_segment_squared_distance(d, a, b)});
}

}  // namespace certmesh
