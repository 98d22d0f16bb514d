// certmesh/pipeline/uniform_refinement.hpp — exact uniform refinement of a certified mesh,
// for convergence studies: every element is split `times` times into 4 (the 1-to-4 midpoint
// split of paper Appendix C, bezier/triangle_subdivision.hpp), so each child is the
// restriction of its parent's map: the curves are still reproduced exactly, and the mesh
// stays conforming (neighbours split their common edge at the same parameter midpoint).
//
//                 v2            child l < 3 keeps corner v_l, child 3 is the centre;
//                /C2\           parent edge l (v_l -> v_l+1) on a curve over [t0, t1]
//             m20 -- m12        becomes edge l of child l over [t0, tm] and edge l of
//             /C0\C3/C1\        child l+1 over [tm, t1], tm = (t0 + t1) / 2
//           v0 -- m01 -- v1
//
// Certificates: a child is a sub-domain of its parent, so its min det J is not smaller
// and its max det J and max MIPS not larger: it keeps the parent's bounds, or its own
// certified ones (quality/element_certificate.hpp) where those are better. Linear
// children are similar to their parent: same bounds exactly. Tags and regions are kept.
#pragma once

#include "certmesh/model/curve_input.hpp"
#include "certmesh/model/mesh.hpp"

#include <cstddef>

namespace certmesh::pipeline {

// Rational meshes (point_weights): the homogeneous nets are split, so children keep exact
// weights; a curve_edge's split parameter is where the edge's own midpoint lies on its input
// curve (edge and input agree up to a Möbius map), which needs `input`, the curves the mesh
// was made from (InputError without them). Polynomial meshes of polynomial curves split at
// (t0 + t1) / 2 and need no input.
// LimitError (limit "--max-elements") when the result would have more than max_elements.
Mesh refine_uniformly(const Mesh& mesh, int times, std::size_t max_elements, int quality_depth = 10,
                      const CurveInput* input = nullptr);

}  // namespace certmesh::pipeline
