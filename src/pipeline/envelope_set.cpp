// The state of steps 1 and 2 (src/pipeline/envelope_set.hpp).
#include "envelope_set.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/geom/predicates.hpp"

#include <algorithm>
#include <map>

namespace certmesh::pipeline {

WeightedCurve piece_curve(const CurveNetwork& net, std::size_t curve, const Rational& s0, const Rational& s1) {
  const NetworkCurve& nc = net.curves[curve];
  if (!nc.is_rational()) return {restrict_to(nc.curve, s0, s1), {}};
  return normalised_piece(as_rational(nc.curve, nc.weights), s0, s1, net.pieces);
}

Rational piece_moebius_factor(const CurveNetwork& net, const EdgeOnCurve& oc) {
  const NetworkCurve& nc = net.curves[oc.curve];
  if (net.pieces == PieceWeights::UnitEnds || !nc.is_rational()) return Rational(1);
  return point_weight_ratio(nc.weights, oc.s_from, oc.s_to);
}

void EnvelopeSet::add_piece(const CurveNetwork& net, std::size_t curve, const Rational& s0, const Rational& s1) {
  Piece p;
  p.curve = curve;
  p.s0 = s0;
  p.s1 = s1;
  WeightedCurve c = piece_curve(net, curve, s0, s1);
  p.bez = std::move(c.curve);
  p.weights = std::move(c.weights);
  pieces.push_back(std::move(p));
}

namespace {

std::string piece_cover_problem(const EnvelopeSet& set, const CurveNetwork& net) {
  std::map<std::size_t, std::vector<std::pair<Rational, Rational>>> ranges;
  for (const Piece& p : set.pieces) {
    if (!p.alive) continue;
    if (p.curve >= net.curves.size()) return "a piece of a curve that does not exist";
    if (!(p.s0 < p.s1)) return "a piece of " + net.describe(p.curve) + " with an empty range";
    for (const auto& c : p.corner_side)
      if (c && *c >= set.corners.size()) return "a piece refers to a corner triangle that does not exist";
    if (p.corner_joint && p.s0 != 0 && p.s1 != 1) return "a corner piece of " + net.describe(p.curve) + " not at an end";
    ranges[p.curve].push_back({p.s0, p.s1});
  }
  for (std::size_t c = 0; c < net.curves.size(); ++c) {
    auto& r = ranges[c];
    std::sort(r.begin(), r.end());
    Rational reach = 0;
    for (const auto& [a, b] : r) {
      if (a != reach) return "the pieces of " + net.describe(c) + " leave a gap or overlap at " + to_fraction_string(a);
      reach = b;
    }
    if (reach != 1) return "the pieces of " + net.describe(c) + " do not reach its end";
  }
  return {};
}

std::string envelope_problem(const Piece& p, int s) {
  const envelope::EnvelopeTriangle& e = *p.env[s];
  const Point2 &a = p.bez.front(), &b = p.bez.back();
  const bool base_ok = s == 0 ? (e.domain[0] == a && e.domain[1] == b) : (e.domain[0] == b && e.domain[1] == a);
  if (!base_ok) return "an envelope whose base is not its piece";
  if (orient2d(e.domain[0], e.domain[1], e.domain[2]) <= 0) return "an envelope triangle that is not CCW";
  return {};
}

}  // namespace

std::string EnvelopeSet::is_valid(const CurveNetwork& net, bool step2_done) const {
  if (std::string why = piece_cover_problem(*this, net); !why.empty()) return why;
  if (joints.size() != net.joints.size()) return "corner state for another number of joints";
  for (const CornerTriangle& c : corners) {
    if (c.joint >= net.joints.size()) return "a corner triangle at a joint that does not exist";
    if (c.tri.domain[0] != net.joints[c.joint].point) return "a corner triangle away from its joint";
    if (orient2d(c.tri.domain[0], c.tri.domain[1], c.tri.domain[2]) <= 0) return "a corner triangle that is not CCW";
  }
  for (const Piece& p : pieces) {
    if (!p.alive) continue;
    const WeightedCurve expected = piece_curve(net, p.curve, p.s0, p.s1);
    if (p.bez.poles != expected.curve.poles || p.weights != expected.weights)
      return "a piece of " + net.describe(p.curve) + " that is not the curve's restriction";
    for (int s = 0; s < 2; ++s) {
      if (p.env[s]) {
        if (std::string why = envelope_problem(p, s); !why.empty()) return why + " (" + net.describe(p.curve) + ")";
      } else if (step2_done && !p.corner_side[s] && sides.borders_domain(p.curve, s)) {
        return "a domain side of " + net.describe(p.curve) + " without an envelope after step 2";
      }
    }
  }
  return {};
}

}  // namespace certmesh::pipeline
