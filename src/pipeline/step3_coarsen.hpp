// src/pipeline/step3_coarsen.hpp — (internal) bound-preserving coarsening of step 3's
// linear mesh (on by default, `mesh --no-coarsen` turns it off), between Chew's refinement
// and the warp of step 4.
//
// Sec. 7 of the paper ("parsimony", Fig. 21 right) observes that the meshes are denser than
// the bounds require and suggests removing elements afterwards where the certificates still
// hold. Only free triangles (outside every envelope) are touched: they become output
// elements as they are, linear, with scaled Jacobian 1 and the MIPS of the straight triangle
// (geom/mips.hpp), so re-certifying them is exact and cheap. Triangles inside envelopes are
// warped by step 4 and are never changed.
//
//  - Operation: removal of a free Steiner vertex v (no constraint at v, not a box vertex)
//    whose whole star is domain and outside envelopes. Its link polygon L (CCW) is
//    re-triangulated without new vertices by the triangulation that minimises the largest
//    MIPS (dynamic programme over the triangulations of a polygon, O(|L|^3)):
//
//          a ---- b              a ---- b
//         / \    / \            / \      \    every new triangle CCW,
//        f - v -- c     ->     f   \      c    MIPS <= mu,
//         \ /    \ /            \   \    /     edges <= --max-edge
//          e ---- d              e ---- d      (here: the fan from a)
//
//    A triangulation of a simple polygon whose triangles are all CCW covers it exactly once
//    (no interior vertex, so no folding), so the mesh stays conforming; every vertex on a
//    curve, an envelope, the domain boundary or at a corner lies on a constraint and is
//    never moved or removed.
//  - Acceptance: each new triangle has D > 0, S^2 <= 3 mu^2 D^2 and the 32-bit rounded-up
//    MIPS that step 4 writes (exact/sqrt_bounds.hpp) <= mu; with --max-edge every edge is
//    at most max_edge; with --min-angle every angle is >= atan(tan_linear), the bound the
//    refinement kept for free elements. Nothing else changes, so all other certificates
//    stay as they were.
//  - Flips: after each removal pass, a free edge between two free triangles is flipped when
//    both new triangles pass the same test and the larger MIPS of the pair drops strictly
//    (better shaped neighbours let more vertices go; the sorted MIPS values drop
//    lexicographically, so this ends).
//  - Order: vertex ids ascending, then triangle ids; passes repeated until one changes
//    nothing; single
//    threaded, so the result does not depend on --threads. The clock is checked per vertex
//    (--time-limit stops the run as in every step); the mesh only shrinks, so
//    --max-elements cannot be passed here.
// The triangulation is no longer constrained Delaunay afterwards (cdt::replace_star).
#pragma once

#include "step3_linear_mesh.hpp"

namespace certmesh::pipeline {

// Removes what it can; returns the number of removed vertices.
std::size_t coarsen_linear_mesh(LinearMesh& mesh, const MeshParams& params, const RunObserver& observer);

}  // namespace certmesh::pipeline
