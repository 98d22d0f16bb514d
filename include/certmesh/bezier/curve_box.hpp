// certmesh/bezier/curve_box.hpp — where a planar Bézier curve passes through a closed
// axis-aligned box: enclosures of the parameters t in [0, 1] with c(t) in the box, by
// subdivision at t = 1/2 with bounding-box pruning (each piece lies in the convex hull of
// its control points, hence in their bounding box; paper Sec. 3.1 for the curves).
//
//   a piece [a, b] (dyadic), the curve restricted to it:
//     its control box misses the box     -> no t in [a, b] has c(t) in the box: dropped
//     every control point in the box     -> all of [a, b] maps into the box (a witness)
//     c(a) or c(b) in the box, or the control range of one coordinate inside the box's
//     range and the end values of the other on both sides of (or in) its range
//                                        -> some t in [a, b] maps into the box (a witness:
//                                           intermediate values of that coordinate)
//     otherwise                          -> split in halves, at most max_depth levels
//   A piece is also split while its control box is not within the box grown on each side
//   by the larger of its width and height (at least 2^-64 of the curve's control box), so
//   that the intervals returned are tight (the
//   pieces kept map near the box): a curve end in the box does not make all of [0, 1].
//
//        box                     Components: maximal runs of kept pieces whose intervals
//      +-----+                   touch. Split further: pieces of components without a
//   ---|-----|---  c             witness, and loose pieces.
//      +-----+
//
// Holds: every component has a witness; the intervals returned (sorted, disjoint) contain
// every t with c(t) in the box, and each contains at least one. Fails: no t maps into the
// box (all pieces dropped), proven. Undecided: the depth limit came first (e.g. a curve
// that only grazes a corner of the box). All arithmetic exact.
#pragma once

#include "certmesh/bezier/certainty.hpp"
#include "certmesh/bezier/curve.hpp"
#include "certmesh/geom/bounding_box.hpp"

#include <vector>

namespace certmesh {

struct CurveInBox {
  Certainty answer = Certainty::Undecided;
  std::vector<RationalInterval> parameters;  // with Holds: the components, sorted
};

// Whether p lies in the closed box b.
bool box_contains(const BoundingBox& b, const Point2& p);

CurveInBox curve_in_box(const BezierCurve& c, const BoundingBox& box, int max_depth);

}  // namespace certmesh
