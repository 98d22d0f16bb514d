// certmesh/envelope/overlap.hpp — exact tests between two straight envelope triangles
// (paper step (2e) of Sec. 5.2, margins of Sec. 5.2.3).
//
//   interiors_overlap:   a shared vertex or edge alone is not an overlap;
//      /\  /\            containment is. Decided by separating lines: two convex
//     /  \/  \           polygons have disjoint interiors iff an edge line of one of
//    /___/\___\          them has the other in its closed outer half-plane.
//
//   closer_than_margin:  dist(a, b) < lambda * L with L = min(longest edge of a, of b) (see overlap.cpp),
//   ignoring the distance between two on-curve vertices (invariant under bisection:
//   adjacent envelopes along a curve, envelopes meeting at a joint).
// Triangles may be given in either orientation; degenerate ones have no interior.
#pragma once

#include "certmesh/geom/point.hpp"

#include <array>

namespace certmesh::envelope {

using Triangle2 = std::array<Point2, 3>;

// Signed doubled area (CCW positive), for "equal or smaller area" of step (2e).
Rational triangle_area2(const Triangle2& t);

bool interiors_overlap(const Triangle2& a, const Triangle2& b);

// Disjoint interiors, but a vertex of one triangle lies on a (closed) edge of the other
// without being one of its vertices: the closed triangles touch in a way no triangulation
// has (a T-junction, or edges overlapping in part), which step 3's constrained triangulation
// cannot take even where no margin is asked (a shared vertex, a cusp).
bool touch_off_vertices(const Triangle2& a, const Triangle2& b);

// Both tests of step (2e) on one alignment of the six vertices (overlap.cpp): Overlap when
// the interiors overlap, else TooClose when closer_than_margin holds, else Apart. For
// lambda 0 (no margin, never TooClose): Touch when touch_off_vertices holds, else Apart.
enum class Relation : unsigned char { Apart, Overlap, TooClose, Touch };
Relation relation(const Triangle2& a, const std::array<bool, 3>& a_on_curve, const Triangle2& b,
                  const std::array<bool, 3>& b_on_curve, const Rational& lambda);

// True when the closed triangles are nearer than lambda * L (L as above), where the distance is the
// minimum over point pairs (x in a, y in b) except pairs where x and y are both on-curve
// vertices (on_curve flags per vertex). Candidates: edge crossings, collinear overlaps,
// interior overlap (distance 0, never exempt) and every vertex-edge pair with its closest
// point classified (an on-curve vertex against an on-curve end point is exempt).
// Exact: squared distances against lambda^2 L^2. Callers skip pairs sharing an edge.
bool closer_than_margin(const Triangle2& a, const std::array<bool, 3>& a_on_curve,
                        const Triangle2& b, const std::array<bool, 3>& b_on_curve,
                        const Rational& lambda);

}  // namespace certmesh::envelope
