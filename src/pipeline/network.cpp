// Curve network and joints (pipeline/network.hpp).
#include "certmesh/pipeline/network.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_shape.hpp"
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
    BezierCurve elevated = elevate(in.curve, net.order);
    if (elevated.front() == elevated.back()) {
      // A closed curve has no base line (Def. 3.2): split it into two halves.
      auto [a, b] = split(elevated, Rational(1, 2));
      net.curves.push_back({std::move(a), i, Rational(0), Rational(1, 2), in.id, false});
      net.curves.push_back({std::move(b), i, Rational(1, 2), Rational(1), in.id, false});
    } else {
      net.curves.push_back({std::move(elevated), i, Rational(0), Rational(1), in.id, false});
    }
  }
  net.rebuild_joints();
  return net;
}

}  // namespace certmesh::pipeline
