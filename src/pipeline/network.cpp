// Curve network and joints (pipeline/network.hpp).
#include "certmesh/pipeline/network.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_regularity.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/bezier/tangent_joint.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/direction_order.hpp"

#include <algorithm>
#include <map>

namespace certmesh::pipeline {

Point2 CurveNetwork::outgoing_tangent(const CurveEnd& e) const {
  const BezierCurve& c = curves[e.curve].curve;
  return e.at_start ? start_tangent(c) : end_tangent(c);
}

BezierCurve CurveNetwork::oriented_from(const CurveEnd& e) const {
  const BezierCurve& c = curves[e.curve].curve;
  return e.at_start ? c : reversed(c);
}

std::string CurveNetwork::describe(std::size_t curve) const {
  const NetworkCurve& c = curves[curve];
  if (c.is_virtual) return "virtual bisector " + std::to_string(curve);
  return "curve " + std::to_string(c.input_index) + " (curve_id " + std::to_string(c.id) + ")";
}

namespace {

// Sign of K(end k) - K(end l) for two ends leaving in the same direction.
int compare_bending(const CurveNetwork& net, const CurveEnd& k, const CurveEnd& l) {
  const Point2 u = net.outgoing_tangent(k);
  return bending_at_start(net.oriented_from(k), u).compare(bending_at_start(net.oriented_from(l), u));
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

CurveNetwork build_network(const CurveInput& input, int order) {
  CurveNetwork net;
  int max_degree = 1;
  for (const InputCurve& c : input.curves) max_degree = std::max(max_degree, c.curve.degree());
  net.order = order == 0 ? max_degree : order;
  for (std::size_t i = 0; i < input.curves.size(); ++i) {
    const InputCurve& in = input.curves[i];
    const std::string name = "curve " + std::to_string(i) + " (curve_id " + std::to_string(in.id) + ")";
    if (in.curve.poles.size() < 2 || is_constant(in.curve))
      throw InputError(input.source_name + ": " + name + " has zero length (all poles equal)");
    if (in.curve.degree() > net.order)
      throw InputError(input.source_name + ": " + name + " has degree " +
                       std::to_string(in.curve.degree()) + ", above the requested order " +
                       std::to_string(net.order));
    // Before any split or joint order: both look at end tangents and bendings, which a
    // zero derivative (an out-and-back curve, c'(1/2) = 0) leaves without meaning.
    const std::size_t line = static_cast<std::size_t>(std::max(in.source_line, 0));
    require_regular(in.curve, input.source_name + ": " + name, ErrorSite{input.source_name, line, {i}, {}, {}});
    BezierCurve elevated = elevate(in.curve, net.order);
    if (elevated.front() == elevated.back()) {
      // A closed curve has no base line (Def. 3.2): split it into two halves.
      auto [a, b] = split(elevated, Rational(1, 2));
      net.curves.push_back({std::move(a), i, Rational(0), Rational(1, 2), in.id, false, {}});
      net.curves.push_back({std::move(b), i, Rational(1, 2), Rational(1), in.id, false, {}});
    } else {
      net.curves.push_back({std::move(elevated), i, Rational(0), Rational(1), in.id, false, {}});
    }
  }
  net.rebuild_joints();
  return net;
}

}  // namespace certmesh::pipeline
