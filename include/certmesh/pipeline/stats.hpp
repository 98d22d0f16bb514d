// certmesh/pipeline/stats.hpp — what a run of the mesher counted and measured, per step of
// Sec. 5.2 (printed by `certmesh mesh`, written by --stats).
//
// Counts and certified bounds are deterministic; the times (StepTimes, milliseconds of wall
// clock) are the only part that varies between runs of the same input.
#pragma once

#include "certmesh/exact/number.hpp"

#include <cstddef>
#include <optional>

namespace certmesh::pipeline {

struct StepTimes {
  long long validate = 0;     // Sec. 3.1 preparation (domain/prepare.hpp)
  long long steps_1_2 = 0;    // steps 1 and 2 together
  long long step1 = 0;        // corner envelopes and virtual bisectors
  long long step2ad = 0;      // curve envelopes: apex (2a), warp quality (2c, 2d)
  long long step2b = 0;       // outer angles
  long long step2e = 0;       // disjointness and margin
  long long step2_merge = 0;  // halves merged back (src/pipeline/step2_merge.hpp)
  long long step3_cdt = 0;    // CDT of the envelope segments, faces
  long long step3_refine = 0;  // Chew's refinement
  long long step3_coarsen = 0;  // coarsening (src/pipeline/step3_coarsen.hpp)
  long long step4_warp = 0;   // warping and certificates
  long long total = 0;
};

// Steps 1 and 2 (src/pipeline/step2_loop.hpp).
struct EnvelopeStats {
  std::size_t bisections = 0, radius_halvings = 0, iterations = 0, virtual_curves = 0;
  std::size_t fail_apex = 0, fail_sj = 0, fail_mips = 0, fail_outer_angle = 0, fail_overlap = 0;
  std::size_t fail_size = 0;  // an envelope's control net wider than --max-edge
  std::size_t off_center_splits = 0;  // bisections not at t = 1/2 (`--split curvature`)
  std::size_t merged_pieces = 0;      // bisections undone after step 2 (src/pipeline/step2_merge.hpp)
};

// Steps 3 and 4: the linear mesh and the certified elements.
struct ElementStats {
  std::size_t cdt_vertices = 0, steiner_points = 0;
  std::size_t coarsened_vertices = 0;  // Steiner points removed again by coarsening
  std::size_t corner_elements = 0, curve_elements = 0, free_elements = 0;
  // elements flagged sharp_corner (exempt from mu: model/mesh.hpp); the two MIPS maxima are
  // over the other elements (all <= mu) and over the flagged ones
  std::size_t sharp_corner_elements = 0;
  std::size_t max_bits = 0;     // largest coordinate bit length in the linear mesh
  std::optional<Rational> min_sj, max_mips_away_from_corners, max_mips_sharp_corners;
};

struct MeshStats {
  std::size_t input_curves = 0, network_curves = 0, joints = 0;
  std::size_t split_points = 0;  // where straight input segments crossed (domain/split_crossings.hpp)
  std::size_t curve_envelopes = 0, corner_envelopes = 0;
  bool box_mode = false;
  std::size_t bounded_faces = 0;   // of the curve arrangement (loop mode)
  std::size_t exterior_sides = 0;  // curve sides outside the domain: no envelope built
  bool both_sides_fallback = false;  // domain-side envelopes failed the face check
  bool chord_corner_retry = false;   // steps 1-4 again with MeshParams::chords_keep_phi
  std::size_t zero_angles = 0;       // at joints, all outside the domain
  std::size_t merged_duplicates = 0;  // network curves identical to another one (shared sides)
  std::size_t curves_outside = 0;    // network curves with the exterior on both sides
  std::size_t skipped_curves = 0;    // stroke-only input curves outside every filled shape
  std::size_t kept_faces = 0;        // even faces kept as domain by the nesting rule
  EnvelopeStats envelopes;
  ElementStats elements;
  StepTimes ms;
};

}  // namespace certmesh::pipeline
