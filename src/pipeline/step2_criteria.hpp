// src/pipeline/step2_criteria.hpp — (internal) the bisection criteria of step 2 of Sec. 5.2,
// each a function with one job that marks what must be refined (envelope_triangles.hpp):
//
//   2a, 2c, 2d  build_curve_envelopes: every domain side of an alive piece without a
//               certified envelope gets one: a valid apex (Construction 4.1) must exist
//               (2a), the warp's MIPS must be <= mu_g (2c) and its scaled Jacobian >= rho
//               (2d), all certified, and with --max-edge its control net must fit the
//               size (mesh_params.hpp net_within_size); a failure marks the piece
//               (pieces certified on params.options.threads threads, applied in
//               piece order: the result does not depend on the thread count)
//   2b          check_outer_angles: around every on-curve vertex the gaps between envelope
//               triangles are >= phi_o, or exactly zero where two triangles share an edge;
//               the piece with the larger control angle is bisected
//   2e          DisjointEnvelopes (step2e_disjoint.hpp)
#pragma once

#include "envelope_triangles.hpp"
#include "mesh_params.hpp"
#include "certmesh/pipeline/observer.hpp"

#include <unordered_map>
#include <utility>
#include <vector>

namespace certmesh::pipeline {

void build_curve_envelopes(EnvelopeSet& set, const MeshParams& params, RefinementMarks& marks,
                           const RunObserver& observer);

// 2b passes of one bisection loop: the vertices whose gaps passed, each with the envelope
// triangles it had then. The test at a vertex reads nothing but the wedges of those
// triangles, and within one loop an envelope triangle never changes under its name (a curve
// envelope is built once per piece and side, a corner's triangles once per generation; a
// bisection or a shrink makes new names), so a vertex with the same names in a later pass
// passes again and is skipped: only vertices next to new triangles are tested.
struct OuterAngleCache {
  struct Key {
    bool corner;
    std::size_t index;  // piece or corner
    int side;
    std::size_t generation;
    int at;  // which corner of the triangle is the vertex
    bool operator==(const Key&) const = default;
  };
  std::unordered_map<Point2, std::vector<Key>, Point2Hash> passed;
};

// The pairs (indices into tris) of the gaps 2b refuses, in a fixed order (no marks). With a
// cache, vertices it holds with unchanged wedges are skipped and passing ones recorded.
std::vector<std::pair<std::size_t, std::size_t>> outer_angle_violations(const std::vector<EnvelopeTriangleView>& tris,
                                                                        const MeshParams& params,
                                                                        OuterAngleCache* cache = nullptr);

void check_outer_angles(EnvelopeSet& set, const std::vector<EnvelopeTriangleView>& tris, const MeshParams& params,
                        RefinementMarks& marks, OuterAngleCache& cache);

}  // namespace certmesh::pipeline
