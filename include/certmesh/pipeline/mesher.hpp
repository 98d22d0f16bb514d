// certmesh/pipeline/mesher.hpp — the whole algorithm of Sec. 5.2 on a curve input.
//
//   validate (Sec. 3.1) -> step 1 corner envelopes -> step 2 bisection loop (2a-d warp
//   validity and quality, 2b outer angles, 2e disjointness with margin) -> step 3 CDT of
//   all envelope segments + Chew refinement -> step 4 warping into order-n Bézier
//   triangles with certified per-element bounds.
// Deterministic: the same input and options give the same mesh (no hashing, no
// addresses, no floating point).
#pragma once

#include "certmesh/model/curve_input.hpp"
#include "certmesh/model/mesh.hpp"
#include "certmesh/pipeline/assemble.hpp"
#include "certmesh/pipeline/domain_sides.hpp"
#include "certmesh/pipeline/envelope_set.hpp"
#include "certmesh/pipeline/options.hpp"

namespace certmesh::pipeline {

struct MeshStats {
  std::size_t input_curves = 0, network_curves = 0, joints = 0;
  std::size_t split_points = 0;  // where straight input segments crossed (split_crossings.hpp)
  std::size_t curve_envelopes = 0, corner_envelopes = 0;
  bool box_mode = false;
  std::size_t bounded_faces = 0;   // of the curve arrangement (loop mode)
  std::size_t exterior_sides = 0;  // curve sides outside the domain: no envelope built
  bool both_sides_fallback = false;  // domain-side envelopes failed the face check
  std::size_t zero_angles = 0;       // at joints, all outside the domain
  std::size_t merged_duplicates = 0;  // network curves identical to another one (shared sides)
  std::size_t curves_outside = 0;    // network curves with the exterior on both sides: not meshed
  EnvelopeStats envelopes;
  AssembleStats assemble;
  long long ms_validate = 0, ms_step1 = 0, ms_step2 = 0, ms_total = 0;
};

struct MeshResult {
  Mesh mesh;
  MeshStats stats;
};

// InputError for invalid input (named curves/joints), LimitError when a limit is reached.
MeshResult mesh_curves(const CurveInput& input, const MeshOptions& options);

}  // namespace certmesh::pipeline
