// Curve network and joints (domain/network.hpp).
#include "certmesh/domain/network.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_regularity.hpp"
#include "certmesh/bezier/rational_curve.hpp"
#include "certmesh/domain/repair_handles.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/bezier/tangent_joint.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/simplest_rational.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/geom/direction_order.hpp"

#include <algorithm>
#include <map>

namespace certmesh::domain {

Point2 CurveNetwork::outgoing_tangent(const CurveEnd& e) const {
  const BezierCurve& c = curves[e.curve].curve;
  return e.at_start ? start_tangent(c) : end_tangent(c);
}

BezierCurve CurveNetwork::oriented_from(const CurveEnd& e) const {
  const BezierCurve& c = curves[e.curve].curve;
  return e.at_start ? c : reversed(c);
}

std::vector<Rational> CurveNetwork::oriented_weights(const CurveEnd& e) const {
  const std::vector<Rational>& w = curves[e.curve].weights;
  return e.at_start ? w : std::vector<Rational>(w.rbegin(), w.rend());
}

Rational CurveNetwork::end_weight(const CurveEnd& e) const {
  const std::vector<Rational>& w = curves[e.curve].weights;
  if (w.empty()) return Rational(1);
  return e.at_start ? w.front() : w.back();
}

Rational CurveNetwork::joint_weight(const Joint& j) const {
  return pieces == PieceWeights::NearUnitEnds ? end_weight(j.ends.front()) : Rational(1);
}

std::string CurveNetwork::describe(std::size_t curve) const {
  const NetworkCurve& c = curves[curve];
  if (c.is_virtual) return "virtual bisector " + std::to_string(curve);
  return "curve " + std::to_string(c.input_index) + " (curve_id " + std::to_string(c.id) + ")";
}

ErrorSite CurveNetwork::site(const std::string& file, const std::vector<std::size_t>& network_curves,
                            const std::optional<Point2>& at) const {
  ErrorSite s = file_site(file);
  for (std::size_t c : network_curves)
    if (c < curves.size() && !curves[c].is_virtual) s.curves.push_back(curves[c].input_index);
  if (at) s.point = std::array<Rational, 2>{at->x, at->y};
  return s;
}

namespace {

// Sign of K(end k) - K(end l) for two ends leaving in the same direction.
int compare_bending(const CurveNetwork& net, const CurveEnd& k, const CurveEnd& l) {
  const Point2 u = net.outgoing_tangent(k);
  return bending_at_start(net.oriented_from(k), u, net.oriented_weights(k))
      .compare(bending_at_start(net.oriented_from(l), u, net.oriented_weights(l)));
}

}  // namespace

bool CurveNetwork::sector_is_zero(const Joint& j, std::size_t k) const {
  const std::size_t m = j.ends.size();
  if (m < 2) return false;
  const CurveEnd& a = j.ends[k];
  const CurveEnd& b = j.ends[(k + 1) % m];
  return compare_directions(outgoing_tangent(a), outgoing_tangent(b)) == 0 && compare_bending(*this, a, b) <= 0;
}

bool CurveNetwork::sector_is_full_turn(const Joint& j, std::size_t k) const {
  const std::size_t m = j.ends.size();
  if (m < 2) return true;
  return compare_directions(outgoing_tangent(j.ends[k]), outgoing_tangent(j.ends[(k + 1) % m])) == 0 &&
         !sector_is_zero(j, k);
}

void CurveNetwork::rebuild_joints() {
  std::map<Point2, std::size_t> index;
  joints.clear();
  start_joint.assign(curves.size(), 0);
  end_joint.assign(curves.size(), 0);
  auto joint_at = [&](const Point2& p) {
    auto [it, fresh] = index.emplace(p, joints.size());
    if (fresh) joints.push_back(Joint{p, {}});
    return it->second;
  };
  for (std::size_t i = 0; i < curves.size(); ++i) {
    start_joint[i] = joint_at(curves[i].curve.front());
    joints[start_joint[i]].ends.push_back({i, true});
    end_joint[i] = joint_at(curves[i].curve.back());
    joints[end_joint[i]].ends.push_back({i, false});
  }
  for (Joint& j : joints) {
    std::stable_sort(j.ends.begin(), j.ends.end(), [&](const CurveEnd& a, const CurveEnd& b) {
      return direction_less(outgoing_tangent(a), outgoing_tangent(b));
    });
    // Runs of one direction are contiguous; ordered by bending they are in CCW order
    // (also at the +x axis, where direction_less starts: the run stays contiguous).
    for (auto run = j.ends.begin(); run != j.ends.end();) {
      auto end = run + 1;
      while (end != j.ends.end() && compare_directions(outgoing_tangent(*run), outgoing_tangent(*end)) == 0) ++end;
      if (end - run > 1)
        std::stable_sort(run, end, [&](const CurveEnd& a, const CurveEnd& b) { return compare_bending(*this, a, b) < 0; });
      run = end;
    }
  }
}

std::string CurveNetwork::is_valid() const {
  if (start_joint.size() != curves.size() || end_joint.size() != curves.size())
    return "joint index arrays do not match the curves";
  std::vector<int> listed(2 * curves.size(), 0);
  for (std::size_t ji = 0; ji < joints.size(); ++ji)
    for (const CurveEnd& e : joints[ji].ends) {
      if (e.curve >= curves.size()) return "joint " + std::to_string(ji) + " lists a curve that does not exist";
      if ((e.at_start ? start_joint : end_joint)[e.curve] != ji)
        return describe(e.curve) + " is listed at a joint that is not its end's";
      ++listed[2 * e.curve + (e.at_start ? 0 : 1)];
    }
  for (std::size_t c = 0; c < curves.size(); ++c) {
    if (listed[2 * c] != 1 || listed[2 * c + 1] != 1) return describe(c) + ": an end is not listed exactly once";
    if (start_joint[c] >= joints.size() || end_joint[c] >= joints.size()) return describe(c) + ": joint out of range";
  }
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const NetworkCurve& nc = curves[c];
    const bool one_below = nc.is_rational() && pieces == PieceWeights::UnitEnds;
    if (nc.curve.degree() != (one_below ? order - 1 : order)) return describe(c) + " is not of the network order";
    if (nc.is_rational() && nc.weights.size() != nc.curve.poles.size()) return describe(c) + ": weights do not match its poles";
    if (is_constant(nc.curve)) return describe(c) + " is constant";
    if (!nc.is_virtual && !(nc.input_t0 < nc.input_t1)) return describe(c) + " has an empty input range";
    if (joints[start_joint[c]].point != nc.curve.front() || joints[end_joint[c]].point != nc.curve.back())
      return describe(c) + " does not end at its joints";
  }
  for (std::size_t ji = 0; ji < joints.size(); ++ji) {
    const Joint& j = joints[ji];
    for (std::size_t k = 0; k + 1 < j.ends.size(); ++k)
      if (direction_less(outgoing_tangent(j.ends[k + 1]), outgoing_tangent(j.ends[k])))
        return "the ends at joint " + std::to_string(ji) + " are not in CCW order";
  }
  return {};
}

namespace {

ErrorSite curve_site(const CurveInput& input, std::size_t i) {
  ErrorSite s = file_site(input.source_name, static_cast<std::size_t>(std::max(0, input.curves[i].source_line)));
  s.curves = {i};
  return s;
}

}  // namespace

Rational NetworkCurve::input_fraction(const Rational& u) const { return moebius_parameter(moebius_rho, u); }

namespace {

// The simplest rational rho with rho^4 within a factor 1 +- 1/16 of x > 0 (the bracket is
// widened a little by the square-root bounds), so that the reweighted curve's weights stay
// short: the quarter circle's 1/sqrt 2 becomes 5/7.
Rational fourth_root_near(const Rational& x) {
  if (x < 1) return Rational(1) / fourth_root_near(Rational(1) / x);  // brackets relative to the size
  const Rational lo = sqrt_lower(sqrt_lower(x * Rational(15, 16), 16), 16);
  const Rational hi = sqrt_upper(sqrt_upper(x * Rational(17, 16), 16), 16);
  return simplest_rational_in(lo, hi);
}

}  // namespace

void balance_rational_speeds(CurveNetwork& net) {
  for (NetworkCurve& nc : net.curves) {
    if (!nc.is_rational()) continue;
    const Rational v0 = squared_length(derivative_at(nc.curve, nc.weights, Rational(0)));
    const Rational v1 = squared_length(derivative_at(nc.curve, nc.weights, Rational(1)));
    if (v0 == 0 || v1 == 0) continue;
    // speeds rho |c'(0)| and |c'(1)| / rho after the reweighting: equal for rho^4 = v1 / v0
    const Rational rho = fourth_root_near(v1 / v0);
    if (rho == 1) continue;
    WeightedCurve b = as_weighted(reweighted(as_rational(nc.curve, nc.weights), rho));
    nc.curve = std::move(b.curve);
    nc.weights = std::move(b.weights);
    nc.moebius_rho *= rho;  // Möbius maps compose by multiplying their factors
  }
}

WeightedCurve weighted_segment(const Point2& a, const Point2& b, const Rational& wa, const Rational& wb, int order) {
  const BezierCurve seg(std::vector<Point2>{a, b});
  if (wa == 1 && wb == 1) return {elevate(seg, order), {}};
  return as_weighted(elevate(RationalBezierCurve(seg.poles, {wa, wb}), order));
}

namespace {

// "square", "cube", "4th power", ... for messages.
std::string power_name(int n) {
  if (n == 2) return "square";
  if (n == 3) return "cube";
  return std::to_string(n) + "th power";
}

// A curve that is the elevation of one of lower degree (a segment at any order, a conic
// written as a cubic): its lower net times a linear weight factor takes any end weights at
// the same degree, same points, same parameters (weighted_curve.hpp with_end_weights).
std::optional<RationalBezierCurve> lower_degree_form(const NetworkCurve& nc) {
  // A Möbius reweighting (balance_rational_speeds) keeps the degree of the curve but makes
  // its net a product with a linear factor, not an elevation: undone for the test, redone on
  // the lower net (same points at the same parameters).
  const RationalBezierCurve c = as_rational(nc.curve, nc.weights);
  if (nc.moebius_rho == 1) return degree_reduced(c);
  const std::optional<RationalBezierCurve> lower = degree_reduced(reweighted(c, 1 / nc.moebius_rho));
  if (!lower) return std::nullopt;
  return reweighted(*lower, nc.moebius_rho);
}

}  // namespace

void share_joint_weights(CurveNetwork& net, const std::string& source_name) {
  const std::size_t n = net.curves.size();
  std::vector<std::optional<RationalBezierCurve>> lower(n);  // free curves: their lower-degree form
  for (std::size_t c = 0; c < n; ++c) lower[c] = lower_degree_form(net.curves[c]);
  const auto ratio = [&](std::size_t c) {  // w_n / w_0 of curve c
    const NetworkCurve& nc = net.curves[c];
    return nc.is_rational() ? nc.weights.back() / nc.weights.front() : Rational(1);
  };
  std::vector<std::optional<Rational>> weight(net.joints.size());
  for (std::size_t root = 0; root < net.joints.size(); ++root) {
    if (weight[root]) continue;
    weight[root] = Rational(1);
    std::vector<std::size_t> stack{root};
    while (!stack.empty()) {
      const std::size_t j = stack.back();
      stack.pop_back();
      for (const CurveEnd& e : net.joints[j].ends) {
        if (lower[e.curve]) continue;
        const std::size_t k = e.at_start ? net.end_joint[e.curve] : net.start_joint[e.curve];
        const Rational wanted = *weight[j] * (e.at_start ? ratio(e.curve) : 1 / ratio(e.curve));  // up to order-th powers
        if (!weight[k]) {
          weight[k] = near_unit_weight(wanted, net.order);
          stack.push_back(k);
        } else if (!exact_root(*weight[k] / wanted, net.order)) {
          throw InputError(source_name + ": the curves around the loop through " + net.describe(e.curve) +
                               " cannot share one weight at the joint (" + to_decimal(net.joints[k].point.x) + ", " +
                               to_decimal(net.joints[k].point.y) + ") at order " + std::to_string(net.order) +
                               " (the end-weight ratios of its rational curves multiply to no rational " +
                               power_name(net.order) + "); --order " +
                               std::to_string(net.order + 1) + " meshes it",
                           net.site(source_name, {e.curve}, net.joints[k].point));
        }
      }
    }
  }
  for (std::size_t c = 0; c < n; ++c) {
    NetworkCurve& nc = net.curves[c];
    const Rational& ws = *weight[net.start_joint[c]];
    const Rational& we = *weight[net.end_joint[c]];
    if (lower[c]) {
      if (nc.is_rational() ? (nc.weights.front() == ws && nc.weights.back() == we) : (ws == 1 && we == 1)) continue;
      WeightedCurve w = with_end_weights(*lower[c], ws, we);
      nc.curve = std::move(w.curve);
      nc.weights = std::move(w.weights);
      continue;
    }
    if (!nc.is_rational() && ws == 1 && we == 1) continue;
    const RationalBezierCurve r = as_rational(nc.curve, nc.weights);
    const Rational scale = ws / r.weights.front();
    const Rational rho = *exact_root(we / (scale * r.weights.back()), net.order);  // an order-th power by construction
    RationalBezierCurve out = reweighted(r, rho);
    for (Rational& w : out.weights) w *= scale;
    nc.weights = std::move(out.weights);
    nc.moebius_rho *= rho;
  }
}

CurveNetwork build_network(const CurveInput& input, int order, const std::vector<bool>* skip) {
  CurveNetwork net;
  net.order = order == 0 ? default_order(input) : order;
  for (std::size_t i = 0; i < input.curves.size(); ++i)
    if (!(skip && (*skip)[i]) && input.curves[i].is_rational() && input.curves[i].curve.degree() >= net.order)
      net.pieces = PieceWeights::NearUnitEnds;
  const bool one_below = net.pieces == PieceWeights::UnitEnds;
  for (std::size_t i = 0; i < input.curves.size(); ++i) {
    const InputCurve& in = input.curves[i];
    if (skip && (*skip)[i]) continue;
    const std::string name = "curve " + std::to_string(i) + " (curve_id " + std::to_string(in.id) + ")";
    if (in.curve.poles.size() < 2 || is_constant(in.curve))
      throw InputError(input.source_name + ": " + name + " has zero length (all poles equal)", curve_site(input, i));
    if (in.curve.degree() > net.order)
      throw InputError(input.source_name + ": " + name + " has degree " + std::to_string(in.curve.degree()) +
                           ", above the requested order " + std::to_string(net.order),
                       curve_site(input, i));
    // Before any split or joint order: both look at end tangents and bendings, which a
    // zero derivative (an out-and-back curve, c'(1/2) = 0) leaves without meaning.
    if (const auto handle = degenerate_handle(in.curve))
      throw InputError(input.source_name + ": " + name + ": " + *handle +
                           "; --repair-handles moves such handles by the smallest dyadic offset that keeps the curve valid",
                       curve_site(input, i));
    if (in.is_rational()) require_regular(in.rational(), input.source_name + ": " + name, curve_site(input, i));
    else require_regular(in.curve, input.source_name + ": " + name, curve_site(input, i));
    WeightedCurve elevated = elevate(in.curve, in.weights, in.is_rational() && one_below ? net.order - 1 : net.order);
    if (elevated.curve.front() == elevated.curve.back()) {
      // A closed curve has no base line (Def. 3.2): split it into two halves.
      auto [a, b] = split(elevated.curve, elevated.weights, Rational(1, 2));
      net.curves.push_back({std::move(a.curve), i, Rational(0), Rational(1, 2), in.id, false, {}, std::move(a.weights)});
      net.curves.push_back({std::move(b.curve), i, Rational(1, 2), Rational(1), in.id, false, {}, std::move(b.weights)});
    } else {
      net.curves.push_back({std::move(elevated.curve), i, Rational(0), Rational(1), in.id, false, {}, std::move(elevated.weights)});
    }
  }
  net.rebuild_joints();
  return net;
}

}  // namespace certmesh::domain
