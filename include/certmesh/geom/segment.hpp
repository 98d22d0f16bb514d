// certmesh/geom/segment.hpp — exact tests between closed line segments.
//
// Segments are closed: [a, b] contains both end points. Relations (non-degenerate):
//
//   Disjoint         Crossing          TouchAtEndpoint          Overlapping
//   a---b  c---d        c               a---b---d    a---b       a---c===b---d
//                   a---+---b               |        c---d       (collinear, common
//                       d                   c    (shared end)     part of positive length)
//
// Crossing: exactly one common point, interior to both segments.
// TouchAtEndpoint: exactly one common point, which is an end point of at least one of
//   them (shared end points, T-junctions, collinear segments meeting end to end).
// Degenerate (zero-length) segments a == b are single points: they are TouchAtEndpoint
//   with anything containing that point (including an equal degenerate segment) and
//   Disjoint otherwise; they are never Crossing or Overlapping.
// Used for input validation (curves must not cross, DESIGN.md/Sec. 3.1), the constraint
// conflicts of the CDT and the envelope margins.
#pragma once

#include "certmesh/geom/point.hpp"

#include <optional>

namespace certmesh {

// p lies on the closed segment [a, b] (p == a when a == b).
bool point_on_segment(const Point2& p, const Point2& a, const Point2& b);

enum class SegmentRelation { Disjoint, TouchAtEndpoint, Crossing, Overlapping };

SegmentRelation segment_relation(const Point2& a, const Point2& b, const Point2& c,
                                 const Point2& d);

// The single common point for Crossing and TouchAtEndpoint; nullopt for Disjoint and
// Overlapping.
std::optional<Point2> segment_intersection_point(const Point2& a, const Point2& b,
                                                 const Point2& c, const Point2& d);

// Exact squared distance from p to the closed segment [a, b] (a == b allowed).
Rational point_segment_squared_distance(const Point2& p, const Point2& a, const Point2& b);

// Exact squared distance between the closed segments [a, b] and [c, d]; 0 when they meet.
Rational closed_segments_squared_distance(const Point2& a, const Point2& b, const Point2& c,
                                          const Point2& d);

}  // namespace certmesh
