// certmesh/domain/split_crossings.hpp — straight input segments that cross are split
// exactly at their crossing (Sec. 3.1: "curves intersect only at their end points, which
// can be ensured by splitting at other intersections").
//
// "Straight" means exactly an elevated degree-1 segment: poles p_i = p_0 + i/n (p_n - p_0),
// p_0 != p_n. Such a curve is linear in t, so the parameter of a point on it is
// s = (x - p_0).(p_n - p_0) / |p_n - p_0|^2, rational, and the pieces are again straight.
// Collinear but unevenly spaced poles are not straight here (t is not linear in the point).
//
//      crossing                   T-junction (end of B inside A)
//          B                            B
//          |                            |
//    A ----+---- A      ->  A1 --+-- A2     A ----+---- A   ->  A1 --+-- A2
//          |              (B1, B2 below/above)                (B untouched)
//
// Split: both curves at a proper crossing; at a T-junction only the curve touched in its
// interior, also when the touching end belongs to a curved curve (an end point is rational).
// Collinear overlaps are split at the end points inside the other segment, so that the
// common part becomes two identical pieces, merged by merge_duplicate_curves. Not split
// (left to validate_network, which reports them): crossings involving a curved curve
// (generally irrational).
// The pieces of a curve replace it in place, in parameter order; each keeps id and
// input_index and gets the input range [t0 + s_k (t1 - t0), t0 + s_{k+1} (t1 - t0)].
#pragma once

#include "certmesh/domain/network.hpp"

#include <cstddef>

namespace certmesh::domain {

// Exactly an elevated segment p_0 -> p_n with p_0 != p_n (see above).
bool is_straight(const BezierCurve& c);

// Splits every pair of straight network curves at their proper crossings and T-junctions
// (bounding-box sweep, exact tests), then rebuilds the joints if anything changed.
// Returns the number of distinct points at which some curve was split.
std::size_t split_straight_crossings(CurveNetwork& net);

// Collinear overlapping straight curves are first split at each other's end points (by
// split_straight_crossings); then every network curve identical to an earlier one (same
// poles, or the same reversed) is removed and recorded as an alias of it. Returns the
// number removed.
std::size_t merge_duplicate_curves(CurveNetwork& net);

}  // namespace certmesh::domain
