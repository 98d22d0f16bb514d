// certmesh/pipeline/options.hpp — the parameters of `certmesh mesh` (paper Sec. 5.1).
//
// rho: scaled Jacobian lower bound; mu: MIPS upper bound (vs the equilateral triangle,
// away from input corners sharper than phi); tan_phi: the angle parameter of the envelope
// construction and of the linear mesh (default kDefaultTanPhi = 109/200, phi = 28.59°
// just below 28.6°); lambda: envelope margin of Sec. 5.2.3. Separate angles for the
// envelopes' outer angles and the linear mesh (Fig. 26) default to tan_phi.
// Plain data: what follows from them (mu_g, the angles, the checks) is derived once, in
// src/pipeline/mesh_params.hpp.
#pragma once

#include "certmesh/domain/prepare.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/number.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/geom/point.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace certmesh::pipeline {

using domain::BoxMode;

// Where step 2 bisects a curve piece (src/pipeline/split_parameter.hpp): at its parameter
// midpoint as the paper does, or at a dyadic parameter in [1/4, 3/4] that halves the
// control polygon's turning (`mesh --split curvature`; opt-in, bench/README.md "Split parameters").
enum class SplitRule { Midpoint, Curvature };

struct MeshOptions {
  Rational rho{1, 2};
  Rational mu{5};
  Rational tan_phi = kDefaultTanPhi;
  std::optional<Rational> tan_phi_outer;   // step 2b; default tan_phi
  // Step 3 (Chew) outside the envelopes, Fig. 26's phi_l. Those triangles are output elements
  // as they are (never warped), so any phi_l with mu_phi(phi_l) < mu keeps the MIPS bound;
  // the default is the smallest such on a 2^-24 grid of tangents (fewest elements; the
  // paper's choice phi_l = phi is tan_phi_linear = tan_phi).
  std::optional<Rational> tan_phi_linear;
  Rational lambda{1, 5};
  // Every element not flagged sharp_corner gets a smallest interior (curved) corner angle of
  // at least this many degrees (exact decimal). Met by construction: Chew's bound outside the
  // envelopes is raised to it and the warp limit mu_g lowered by Appendix E's relation
  // (src/pipeline/mesh_params.hpp); the exact corner angles are checked afterwards.
  std::optional<Rational> min_angle_degrees;
  // Size control: every output element's corner-to-corner distances are at most max_edge
  // (envelopes are bisected until their control nets fit, Chew's refinement bounds the
  // linear edges). None: the graded mesh of the paper.
  std::optional<Rational> max_edge;
  // Bound-preserving coarsening of the linear mesh outside the envelopes before the warp
  // (src/pipeline/step3_coarsen.hpp; paper Sec. 7): fewer elements, the same certificates.
  // On by default since it measured better (bench/README.md "Coarsening"); false gives the
  // refined mesh of step 3 as it is (`mesh --no-coarsen`).
  bool coarsen = true;
  // After step 2, a piece bisected for a neighbour (2b, 2e) replaces its two halves again
  // where the set still passes 2b and 2e with it (src/pipeline/step2_merge.hpp; paper Sec. 7):
  // fewer curve pieces, the same certificates. Opt-in (`mesh --merge-envelopes`): it
  // rarely applies and measured no better (bench/README.md "Merging envelope pieces").
  bool merge_envelopes = false;
  SplitRule split = SplitRule::Midpoint;
  int order = 0;                  // 0: the largest input degree
  int quality_depth = 10;         // adaptive subdivision levels of the certified tests
  int rounding_k = 20;            // constructed points rounded within 2^-k of local size
  std::size_t max_elements = 5'000'000;
  std::size_t max_bisections = 1'000'000;
  // Threads for the independent per-item work (exact/parallel.hpp): step 2's per-piece
  // envelope certificates, 2e's pair tests, step 4's warping. The output does not depend
  // on it. The library default is 1 (no thread started unasked); the CLI's the hardware's.
  unsigned threads = 1;
  // Bit length of any constructed coordinate (numerator or denominator); inputs are held to
  // the same number by the readers (exact/decimal.hpp kDefaultMaxBits).
  std::size_t max_bits = kDefaultMaxBits;
  BoxMode box = BoxMode::Auto;
  // Which faces of the loop curves are domain (domain/domain_sides.hpp): by default those
  // behind an odd number of loop curves; all_faces makes every bounded face domain
  // (inclusions become regions); a hole point makes the face holding it a hole.
  bool all_faces = false;
  std::vector<Point2> hole_points;
  // Fill by winding numbers with this rule (domain/domain_sides.hpp); none: the contour
  // groups' own rules (SVG), or the nesting rule for inputs without groups (curve JSON).
  std::optional<FillRule> fill_rule;
};

}  // namespace certmesh::pipeline
