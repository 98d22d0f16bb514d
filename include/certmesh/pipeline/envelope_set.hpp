// certmesh/pipeline/envelope_set.hpp — steps 1 and 2 of Sec. 5.2: corner envelopes at
// joints and the bisection loop that makes all curve envelopes valid and disjoint.
//
// Every network curve is cut into pieces (sub-curves over [s0, s1] of its parameter).
// Each piece has two sides, 0 = Left and 1 = Right of its direction p0 -> pn; a side is
// covered either by a curve envelope triangle (apex + warp map, Def. 4.1) or by the
// corner envelope triangle of a joint sector (Construction 4.3); corner pieces (the
// first piece of a curve end inside a corner sector) are never bisected: their joint's
// radius is halved instead.
//
//        apex (Left)                    joint J, sector s between ends e_s, e_s+1:
//        /       \                      the corner triangle (J, q_s, q_s+1) covers
//   p0 ---curve--- pn                   the Left side of e_s's outgoing direction and
//        \       /                      the Right side of e_s+1's
//        apex (Right)
//
// The loop (Sec. 5.2 step 2) bisects while (a) no valid apex, (b) an outer angle between
// envelope triangles at an on-curve vertex is < phi (the piece with the larger control
// angle is bisected), (c) warp MIPS > mu_g, (d) warp scaled Jacobian < rho, (e) two
// envelope triangles overlap, or non-adjacent ones come closer than lambda times their
// longest edge (Sec. 5.2.3; the larger one is bisected).
// Only sides that border the domain (domain_sides.hpp) get envelopes, corner envelopes and
// virtual bisectors; a gap between envelope triangles that opens onto the exterior is not
// subject to the outer-angle bound (nothing is meshed there).
#pragma once

#include "certmesh/envelope/warp.hpp"
#include "certmesh/pipeline/domain_sides.hpp"
#include "certmesh/pipeline/network.hpp"
#include "certmesh/pipeline/options.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace certmesh::pipeline {

struct Piece {
  std::size_t curve = 0;      // network curve
  Rational s0, s1;            // parameter range on it, s0 < s1
  BezierCurve bez;            // the network curve restricted to [s0, s1]
  // joint index whose corner fan holds this piece (never bisected), if any
  std::optional<std::size_t> corner_joint;
  // per side: the corner triangle covering it (index into EnvelopeSet::corners), if any
  std::array<std::optional<std::size_t>, 2> corner_side;
  // per side: the curve envelope, once built and certified
  std::array<std::optional<envelope::EnvelopeTriangle>, 2> env;
  bool alive = true;
};

// A domain edge of an envelope triangle that the warp maps onto a network curve: the
// segment from domain[l] to domain[l+1] goes to the curve over [s_from, s_to] (linearly).
struct EdgeOnCurve {
  std::size_t curve = 0;
  Rational s_from, s_to;
};

// The side of the curve (0 Left, 1 Right) opposite the triangle that has this edge: the
// triangle is CCW, so it lies Left of the edge's direction.
inline int side_beyond(const EdgeOnCurve& e) { return e.s_from < e.s_to ? 1 : 0; }

// The base edge (domain vertices 0 -> 1) of a piece's envelope on side s: Left envelopes
// run along the curve, Right ones against it, so that the domain triangle is CCW.
inline EdgeOnCurve base_edge(const Piece& p, int side) {
  return side == 0 ? EdgeOnCurve{p.curve, p.s0, p.s1} : EdgeOnCurve{p.curve, p.s1, p.s0};
}

struct CornerTriangle {
  std::size_t joint = 0;
  std::size_t sector = 0;     // sector index at the joint
  envelope::EnvelopeTriangle tri;
  bool sharp = false;         // corner angle < phi: MIPS beyond mu is inevitable there
  // edges 0 (p0 -> q_i) and 2 (q_j -> p0) lie on curves; edge 1 is straight
  std::array<std::optional<EdgeOnCurve>, 3> on_curve;
};

struct EnvelopeStats {
  std::size_t bisections = 0, radius_halvings = 0, iterations = 0, virtual_curves = 0;
  std::size_t fail_apex = 0, fail_sj = 0, fail_mips = 0, fail_outer_angle = 0, fail_overlap = 0;
  long long ms_step1 = 0, ms_2ad = 0, ms_2b = 0, ms_2e = 0;  // time per step
};

struct EnvelopeSet {
  std::vector<Piece> pieces;          // alive ones are the current cover of the network
  std::vector<CornerTriangle> corners;
  EnvelopeStats stats;
  DomainSides sides;                  // as given, extended to the virtual curves
};

// Adds virtual bisectors to `net` (Fig. 10), builds corner envelopes and runs the loop on
// the sides that border the domain. Throws LimitError when options.max_bisections is
// exceeded.
EnvelopeSet build_envelopes(CurveNetwork& net, const MeshOptions& options, const DomainSides& sides);

}  // namespace certmesh::pipeline
