// src/pipeline/mesh_params.hpp — (internal) the parameters of one run, derived once from
// MeshOptions: every check of the options and every derived bound in one place.
//
//   tan_phi          envelope inner angles (Sec. 4.1, Construction 4.1)
//   tan_outer        outer angles of step 2b (Fig. 26: phi_o <= phi)
//   tan_linear       Chew's bound in step 3 outside the envelopes (Fig. 26: phi_l <=
//                    kMaxTanLinear, mu_phi(phi_l) < mu: those elements are linear triangles)
//   tan_inside       Chew's bound in step 3 inside the envelopes: min(tan_phi,
//                    kMaxTanLinear); the warped linear triangles keep these angles
//   mu_g             the warp MIPS limit of Sec. 5.4.1 (envelope/params.hpp mu_g_lower) for
//                    tan_inside, so that mu_g * MIPS(linear) <= mu holds for every warped
//                    element; with --min-angle DEG also at most Appendix E's limit that
//                    keeps every warped corner of angle >= phi_inside at >= DEG
//   tan_linear       with --min-angle also >= tan(DEG): free elements are linear triangles
//
// --min-angle DEG: the linear triangles inside envelopes have angles >= phi_inside (Chew,
// tan_inside) and a warp of MIPS <= mu_g maps a corner of angle tau to one of at least
// tau'(tau, s(mu_g)) <= tau (envelope/params.hpp warp_mips_for_angle), so DEG must be below
// phi_inside (28.59 degrees by default), and tan_linear >= tan(DEG) must stay <= 109/200.
#pragma once

#include "certmesh/bezier/triangle.hpp"
#include "certmesh/envelope/params.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/pipeline/options.hpp"

namespace certmesh::pipeline {

// Chew's second refinement is known to terminate for minimum angles up to 28.6 degrees;
// kDefaultTanPhi is the rational just below.
inline const Rational& kMaxTanLinear = kDefaultTanPhi;

// Whether every pair of the net's control points is at most max_edge apart (always true
// without a size bound): the curved triangle lies in their convex hull, so every two of its
// points, the corners of any element inside it among them, are then at most max_edge apart.
bool net_within_size(const BezierTriangle& net, const MeshOptions& options);

struct MeshParams {
  MeshOptions options;  // as given
  Rational tan_phi, tan_outer, tan_linear, tan_inside;
  RationalAngle phi, phi_outer, four_phi;
  Rational mu_g;
  // The MIPS bound free linear triangles keep (tan_linear, coarsening): mu, or mu (1 - 1/16)
  // when free elements beside curve points become projective (rational curves at their own
  // degree, step 4), so that their own certificate has room to stay within mu.
  Rational free_mu;
  envelope::QualityParams quality;  // tan_phi, rho, mu, depth, rounding for envelope/
  // Step 1 also shrinks corners that are sharp by their chords but not by their tangents
  // (envelope::corner_chords_sharp); the mesher's second attempt when a corner element
  // missed mu without it (pipeline/mesher.cpp).
  bool chords_keep_phi = false;
};

// LimitError (limit "--max-bits") when constructed coordinates need more than
// options.max_bits bits (numerator or denominator), naming where.
void check_bits(std::size_t bits, const MeshParams& params, const std::string& where);

// InputError naming the option for every value the algorithm cannot honour (rho outside
// [0, 1), angles above what termination allows, lambda outside [0, 1], mu <= mu_phi).
// projective_free: the network's pieces are NearUnitEnds (free_mu above).
MeshParams derive_params(const MeshOptions& options, bool projective_free = false);

}  // namespace certmesh::pipeline
