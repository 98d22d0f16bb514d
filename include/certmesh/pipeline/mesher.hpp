// certmesh/pipeline/mesher.hpp — the whole algorithm of Sec. 5.2 on a curve input.
//
//   prepare (Sec. 3.1, domain/prepare.hpp)
//   -> step 1   corner envelopes, virtual bisectors           (src/pipeline/step1_corners)
//   -> step 2   bisection loop: 2a apex, 2c/2d warp quality,   (src/pipeline/step2_loop)
//               2b outer angles, 2e disjointness with margin
//   -> step 3   CDT of all envelope segments + Chew refinement (src/pipeline/step3_linear_mesh)
//   -> step 4   warping into order-n Bézier triangles with     (src/pipeline/step4_warp)
//               certified per-element bounds
// If the straight envelope edges on the domain side do not bound the faces as the curves
// do (step 3's face check), steps 1-4 are repeated with envelopes on both sides.
// Deterministic: the same input and options give the same mesh (no hashing, no
// addresses, no floating point).
#pragma once

#include "certmesh/model/curve_input.hpp"
#include "certmesh/model/mesh.hpp"
#include "certmesh/pipeline/observer.hpp"
#include "certmesh/pipeline/options.hpp"
#include "certmesh/pipeline/stats.hpp"

namespace certmesh::pipeline {

struct MeshResult {
  Mesh mesh;
  MeshStats stats;
};

// InputError for invalid input or options (named curves, joints, options), LimitError when
// a limit is reached (the observer then holds the failure state).
MeshResult mesh_curves(const CurveInput& input, const MeshOptions& options, RunObserver& observer);
MeshResult mesh_curves(const CurveInput& input, const MeshOptions& options);

}  // namespace certmesh::pipeline
