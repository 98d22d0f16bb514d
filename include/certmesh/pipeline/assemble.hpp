// certmesh/pipeline/assemble.hpp — steps 3 and 4 of Sec. 5.2: the linear mesh constrained
// by all envelope segments, refined with Chew's algorithm, then warped.
//
//  - Every envelope triangle's three edges become constraints of one exact CDT (owners:
//    envelope index * 4 + local edge); envelopes are disjoint by step 2, so a conflict
//    here is a bug and is reported as such.
//  - Faces: flood fill across all edges except those on input curves (and the box sides).
//    A face is kept iff the curve sides around it are domain sides (`domain`, from
//    domain_sides.hpp; box sides count their inner side); each kept face is a region.
//    Every face must get one answer: with envelopes on the domain side only, a curve that
//    bulges past its straight edge around another part of the input can break that, and
//    SideMismatch is thrown (the caller then envelopes both sides, which cannot).
//  - Chew refinement inside the kept faces (min angle tan_phi_linear).
//  - Each triangle inside an envelope triangle E becomes the Bézier triangle of E's warp map
//    over it (Appendix C sub-triangle extraction); the others are linear, elevated to n.
//    Its certified bounds: free: scaled Jacobian 1, MIPS of the linear triangle; warped:
//    E's certified scaled Jacobian bound (a sub-domain cannot lower min/max det J) and the
//    composition bound s(g o l) <= s(g) s(l) of Sec. 5.4.1.
#pragma once

#include "certmesh/model/mesh.hpp"
#include "certmesh/pipeline/envelope_set.hpp"

#include <optional>
#include <stdexcept>

namespace certmesh::pipeline {

struct AssembleStats {
  std::size_t cdt_vertices = 0, steiner_points = 0;
  std::size_t corner_elements = 0, curve_elements = 0, free_elements = 0;
  std::size_t sharp_corner_elements = 0;
  std::size_t max_bits = 0;     // largest coordinate bit length in the linear mesh
  std::optional<Rational> min_sj, max_mips_away_from_corners, max_mips_sharp_corners;
  long long ms_cdt = 0, ms_refine = 0, ms_warp = 0;
};

struct SideMismatch : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Mesh assemble_mesh(const CurveNetwork& net, const EnvelopeSet& env, const DomainSides& domain,
                   const MeshOptions& options, bool box_mode, AssembleStats& stats);

}  // namespace certmesh::pipeline
