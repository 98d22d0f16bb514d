// src/pipeline/envelope_set.hpp — (internal) the state of steps 1 and 2 of Sec. 5.2: the
// pieces of every curve with their envelope triangles, and the corner envelopes.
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
// Only sides that border the domain (domain/domain_sides.hpp) get envelopes.
#pragma once

#include "certmesh/domain/domain_sides.hpp"
#include "certmesh/domain/network.hpp"
#include "certmesh/envelope/warp.hpp"
#include "certmesh/pipeline/stats.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace certmesh::pipeline {

using domain::CurveEnd;
using domain::CurveNetwork;
using domain::DomainSides;
using domain::Joint;
using domain::NetworkCurve;

inline constexpr std::size_t kNone = static_cast<std::size_t>(-1);

struct Piece {
  std::size_t curve = 0;      // network curve
  Rational s0, s1;            // parameter range on it, s0 < s1
  BezierCurve bez;            // the network curve restricted to [s0, s1] (piece_curve)
  std::vector<Rational> weights;  // rational curves: bez's weights, both end weights 1; else empty
  // joint index whose corner fan holds this piece (never bisected), if any
  std::optional<std::size_t> corner_joint;
  // per side: the corner triangle covering it (index into EnvelopeSet::corners), if any
  std::array<std::optional<std::size_t>, 2> corner_side;
  // per side: the curve envelope, once built and certified
  std::array<std::optional<envelope::EnvelopeTriangle>, 2> env;
  bool alive = true;
  // Once bisected: the two halves (indices into EnvelopeSet::pieces), and whether a
  // neighbour (2b or 2e) asked for it, the envelopes above having passed 2a-2d: then the
  // piece may replace its halves again (step2_merge.hpp).
  std::optional<std::array<std::size_t, 2>> halves;
  bool split_for_neighbours = false;
};

// A domain edge of an envelope triangle that the warp maps onto a network curve: the
// segment from domain[l] to domain[l+1] goes to the curve over [s_from, s_to] (linearly;
// NearUnitEnds pieces by a Möbius map, piece_moebius_factor).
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
  bool sharp = false;         // corner angle (curve tangents at the joint) < phi
  // The warp MIPS limit met by tri (Sec. 5.4.1, compensated for this corner's domain
  // angles: envelope::corner_mips_limit); none: the corner is exempt from mu (sharp, and
  // mu_phi(corner angle) >= mu or its compensation ran out of radius halvings).
  std::optional<Rational> mips_limit;
  // edges 0 (p0 -> q_i) and 2 (q_j -> p0) lie on curves; edge 1 is straight
  std::array<std::optional<EdgeOnCurve>, 3> on_curve;
  std::size_t generation = 0;  // how often it was rebuilt (step 2e tests new ones only)
};

// Corner state of one joint: which sectors have a corner triangle and where the curves
// are cut (network parameter of q per end).
struct JointCorners {
  std::vector<int> sectors;            // sector index k: from end k CCW to end k+1
  std::vector<std::size_t> corner_ids; // per entry of `sectors`, index in EnvelopeSet::corners
  std::vector<bool> end_in_corner;     // per end of the joint
  std::vector<Rational> s_q;           // per end: network parameter of q (if in a corner)
  // per end: Algorithm 1 searches q on the curve (oriented from the joint) over [0, limit]
  std::vector<Rational> limit;
  Rational r_squared;
};

// The network curve over [s0, s1] at the mesh order: the restriction (curve_ops.hpp) of a
// polynomial curve; for a rational one the restriction normalised as the network says
// (bezier/weighted_curve.hpp): to end weights 1 one degree up, so that everything outside
// the envelopes stays polynomial, or to end weights near 1 at the order itself. Either way
// the two envelopes of the piece share its net exactly.
WeightedCurve piece_curve(const CurveNetwork& net, std::size_t curve, const Rational& s0, const Rational& s1);

// The Möbius factor of the normalised piece of oc against the restriction over [s_from,
// s_to]: 1, except for NearUnitEnds pieces, reweighted by q(s_to) / q(s_from)
// (point_weight_ratio, bezier/weighted_curve.hpp). The piece at its parameter sigma is the
// restriction at moebius_parameter(factor, sigma) (rational_curve.hpp).
Rational piece_moebius_factor(const CurveNetwork& net, const EdgeOnCurve& oc);

struct EnvelopeSet {
  std::vector<Piece> pieces;          // alive ones are the current cover of the network
  std::vector<CornerTriangle> corners;
  std::vector<JointCorners> joints;   // per network joint
  EnvelopeStats stats;
  DomainSides sides;                  // as given, extended to the virtual curves

  // Adds the piece of `curve` over [s0, s1] (alive, no envelopes yet).
  void add_piece(const CurveNetwork& net, std::size_t curve, const Rational& s0, const Rational& s1);
  // Topology first (alive pieces of each curve cover [0, 1] without gaps or overlap, corner
  // references in range, corner pieces at a curve end), then geometry (pieces are their
  // curve's restriction, envelope triangles CCW on the piece's end points, corner triangles
  // at their joint); once step 2 is done, every domain side of an alive piece is covered.
  // Empty when valid, else what is wrong.
  std::string is_valid(const CurveNetwork& net, bool step2_done) const;
};

}  // namespace certmesh::pipeline
