// certmesh/domain/network.hpp — the input curves as a network of joints (Sec. 3.1, 4.2).
//
// All curves are elevated to the common order n. A joint is a point where curve ends
// meet (exactly equal end points). Around a joint the incident curve ends are sorted
// counter-clockwise by their outgoing tangent (first nonzero control vector leaving the
// joint); sector s is the CCW angle from end s to end s+1 (mod count):
//
//            end 1
//             \   sector 0
//              \______ end 0          a single end (dangling curve) has one
//   sector 1   /J                     sector of 360°
//             /   sector 2
//            end 2
//
// Ends leaving in the same direction (a zero angle, allowed outside the domain) are ordered
// by their bending K (bezier/tangent_joint.hpp), smaller K first: the sector between two
// such neighbours is then of angle zero, except the sector that wraps around from the
// last to the first when all ends of the joint leave in one direction (a full turn).
// Closed single curves (p_0 == p_n) are split at t = 1/2 first, so that every curve has
// a base line. Virtual curves (Fig. 10) are straight segments added later by step 1; they
// are constraints, not input curves (no curve_edges, never a region boundary).
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/bezier/weighted_curve.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/model/curve_input.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace certmesh::domain {

// Another input curve that is exactly the same piece (a side listed by two adjacent
// polygons): it runs from input_t_start at this curve's start to input_t_end at its end
// (input_t_start > input_t_end when it runs the other way). Its curve_edges are emitted too.
struct CurveAlias {
  std::size_t input_index = 0;
  Rational input_t_start, input_t_end;
};

struct NetworkCurve {
  BezierCurve curve;            // elevated to the network order
  std::size_t input_index = 0;  // index in the input array (the first half for split closed curves)
  Rational input_t0{0}, input_t1{1};  // this curve is input[input_index] on [input_t0, input_t1]
  long long id = 0;             // curve_id for messages
  bool is_virtual = false;
  std::vector<CurveAlias> aliases;
  // Rational curves: one weight > 0 per pole of `curve` (bezier/weighted_curve.hpp), which
  // is then of degree order - 1 (each envelope piece gets degree order: pipeline's
  // piece_curve), or of degree order when the network's pieces are NearUnitEnds; empty:
  // polynomial, of degree order.
  std::vector<Rational> weights{};
  // Rational curves: the Möbius factor rho of balance_rational_speeds (rational_curve.hpp's
  // `reweighted`); this curve at u is the input range at the fraction input_fraction(u).
  Rational moebius_rho{1};

  bool is_rational() const { return !weights.empty(); }
  // rho u / ((1 - u) + rho u): where network parameter u lies in [input_t0, input_t1], as a
  // fraction of that range (u itself for rho = 1).
  Rational input_fraction(const Rational& u) const;
};

struct CurveEnd {
  std::size_t curve = 0;
  bool at_start = true;  // the end c(0) (else c(1))
};

struct Joint {
  Point2 point;
  std::vector<CurveEnd> ends;  // CCW by outgoing tangent
};

struct CurveNetwork {
  int order = 1;
  // UnitEnds: every rational curve is below the order. NearUnitEnds: some rational curve is
  // of the order itself (a conic at order 2); then all are stored at the order, every joint
  // has one weight near 1 shared by its curve ends (share_joint_weights) and mesh points on
  // curves carry weights (bezier/weighted_curve.hpp).
  PieceWeights pieces = PieceWeights::UnitEnds;
  std::vector<NetworkCurve> curves;
  std::vector<Joint> joints;
  // joint index of each curve's start and end
  std::vector<std::size_t> start_joint, end_joint;

  // Outgoing tangent of an end (direction leaving the joint into the curve).
  Point2 outgoing_tangent(const CurveEnd& e) const;
  // The curve oriented away from the joint at that end (c(0) == joint).
  BezierCurve oriented_from(const CurveEnd& e) const;
  // Its weights in the same orientation (empty for a polynomial curve).
  std::vector<Rational> oriented_weights(const CurveEnd& e) const;
  // The weight of the curve at that end (1 for a polynomial curve).
  Rational end_weight(const CurveEnd& e) const;
  // The mesh point's weight at joint j: its curve ends' (share_joint_weights) for
  // NearUnitEnds pieces, else 1 (pieces normalised to end weights 1).
  Rational joint_weight(const Joint& j) const;
  std::string describe(std::size_t curve) const;  // "curve 3 (curve_id 7)"
  // Where an input problem is, for InputError: the file, the input curves of these network
  // curves (virtual ones left out) and a point, if any.
  ErrorSite site(const std::string& file, const std::vector<std::size_t>& network_curves,
                 const std::optional<Point2>& at = std::nullopt) const;
  // Sector k of joint j (from end k CCW to end k+1) has angle zero.
  bool sector_is_zero(const Joint& j, std::size_t k) const;
  // Sector k is the full turn (360°): its two ends leave in one direction and it is not zero.
  bool sector_is_full_turn(const Joint& j, std::size_t k) const;
  // Recomputes joints (after adding virtual curves); sorted ends, deterministic order.
  void rebuild_joints();
  // Topology first (joint indices, every curve end listed once at the joint at its end
  // point), then geometry (curves of the network order, not constant, joint ends in CCW
  // order of their outgoing tangents). Empty when valid, else what is wrong.
  std::string is_valid() const;
};

// Elevates to `order` (0: the max degree, a rational curve's degree counting one more;
// smaller than a curve's degree is an InputError; rational curves are elevated to
// order - 1 when all are below the order, else to the order, with pieces NearUnitEnds),
// splits closed curves, builds joints. Throws InputError naming the curve for constant
// curves.
// `skip` (may be null): input curves left out of the network (stroke-only curves outside
// every filled shape, prepare.hpp); their indices stay those of the input.
CurveNetwork build_network(const CurveInput& input, int order, const std::vector<bool>* skip = nullptr);

// Reparametrises every rational curve by a Möbius map (same points, same ends, weights
// w_i rho^i) with rho ~ (|c'(1)| / |c'(0)|)^(1/2): the simplest rational with rho^4 within a
// factor 1 +- 1/16 of that ratio squared (exact/simplest_rational.hpp), so that its speed is
// about the same at both ends and its weights stay short. A conic arc in a standard form
// with w_0 != w_n (a quarter circle (1, 1, 2); rho = 5/7) moves twice as fast at one end as
// at the other; step 2 bisects at the parameter midpoint (Sec. 5.2) and its warps carry that
// speed, so an unbalanced arc needs more envelopes (the unit disc of 4 such arcs: 24, not 16).
// Polynomial curves are unchanged. Run last, when the network's curves are final.
void balance_rational_speeds(CurveNetwork& net);

// For NearUnitEnds networks, after balance_rational_speeds: gives every joint one weight W
// and reweights the curves so that their ends there have exactly that weight. A curve of
// degree n can take end weights (W_s, W_e) only when W_e / W_s is its own end ratio
// w_n / w_0 times a rational n-th power (a scale and a Möbius factor, weights
// w_i lambda rho^i), so W is fixed up to n-th powers along chains of curves; each joint takes
// the near_unit_weight of its class. A curve that is the elevation of one of lower degree
// (a uniform segment, a conic written as a cubic) takes any end weights (its lower net times
// a linear weight factor: same points at the same parameters), so it ends no chain. Around a loop the ratios must multiply to an n-th power: InputError naming
// the joint and "--order n+1" otherwise (one circle always passes at order 2; two arcs of
// different circles may not).
void share_joint_weights(CurveNetwork& net, const std::string& source_name);

// The segment a -> b of degree `order` with end weights wa, wb (weights 1 give the
// polynomial segment, weights left empty).
WeightedCurve weighted_segment(const Point2& a, const Point2& b, const Rational& wa, const Rational& wb, int order);

}  // namespace certmesh::domain
