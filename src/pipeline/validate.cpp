// Input validation (pipeline/validate.hpp).
#include "certmesh/pipeline/validate.hpp"

#include "certmesh/bezier/control_hull.hpp"
#include "certmesh/bezier/curve_intersection.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_regularity.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/direction_order.hpp"

#include <algorithm>
#include <numeric>

namespace certmesh::pipeline {

namespace {

std::string approx(const Point2& p) { return "(" + to_decimal(p.x, 8) + ", " + to_decimal(p.y, 8) + ")"; }

void check_curve(const CurveNetwork& net, std::size_t i, const std::string& src) {
  const BezierCurve& c = net.curves[i].curve;
  const RegularityResult reg = regularity(c, 20);
  if (reg.status == Certainty::Fails)
    throw InputError(src + ": " + net.describe(i) + " is not regular: its derivative vanishes at t = " +
                     to_decimal(reg.t0, 8) + ", point " + approx(evaluate(c, reg.t0)));
  if (reg.status == Certainty::Undecided)
    throw InputError(src + ": " + net.describe(i) + ": regularity could not be certified near t in [" +
                     to_decimal(reg.t0, 8) + ", " + to_decimal(reg.t1, 8) + "] (derivative nearly vanishes)");
  const SelfIntersection self = self_intersection(c, 20);
  if (self.kind == SelfIntersectionKind::Intersect)
    throw InputError(src + ": " + net.describe(i) + " intersects itself" +
                     (self.point ? " at " + approx(*self.point) : std::string()));
  if (self.kind == SelfIntersectionKind::Undecided)
    throw InputError(src + ": " + net.describe(i) + ": self-intersection undecided at the depth limit");
}

void check_pair(const CurveNetwork& net, std::size_t i, std::size_t j, const std::string& src) {
  const CurveIntersection x = intersect(net.curves[i].curve, net.curves[j].curve, 28);
  const std::string both = net.describe(i) + " and " + net.describe(j);
  switch (x.kind) {
    case IntersectionKind::Disjoint:
    case IntersectionKind::MeetAtSharedEndpoints:
      return;
    case IntersectionKind::Intersect:
      if (x.overlap) throw InputError(src + ": " + both + " overlap (duplicate or coincident curves)");
      throw InputError(src + ": " + both + " intersect other than at shared end points" +
                       (x.point ? " at " + approx(*x.point)
                                : " near " + approx(evaluate(net.curves[i].curve, x.where.a0))) +
                       " (split them there)");
    case IntersectionKind::Undecided:
      throw InputError(src + ": " + both +
                       (x.tangent_at_joint ? " meet at a zero angle at a joint"
                                           : " come too close to decide whether they intersect") +
                       " near " + approx(evaluate(net.curves[i].curve, x.where.a0)));
  }
}

}  // namespace

void validate_network(const CurveNetwork& net, const std::string& src) {
  const std::size_t n = net.curves.size();
  for (std::size_t i = 0; i < n; ++i) check_curve(net, i, src);

  // Zero angles at joints: two ends leaving in the same direction.
  for (const Joint& j : net.joints) {
    if (j.ends.size() < 2) continue;
    for (std::size_t a = 0; a < j.ends.size(); ++a) {
      const CurveEnd& e0 = j.ends[a];
      const CurveEnd& e1 = j.ends[(a + 1) % j.ends.size()];
      if (compare_directions(net.outgoing_tangent(e0), net.outgoing_tangent(e1)) == 0)
        throw InputError(src + ": " + net.describe(e0.curve) + " and " + net.describe(e1.curve) +
                         " form a zero angle at the joint " + approx(j.point));
    }
  }

  // Pairs, pruned by the bounding boxes of the control polygons (sweep on x).
  std::vector<BoundingBox> boxes;
  boxes.reserve(n);
  for (const NetworkCurve& c : net.curves) boxes.push_back(bounding_box(c.curve.poles));
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return boxes[a].lo.x < boxes[b].lo.x || (boxes[a].lo.x == boxes[b].lo.x && a < b);
  });
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const std::size_t i = order[a], j = order[b];
      if (boxes[j].lo.x > boxes[i].hi.x) break;
      if (boxes_disjoint(boxes[i], boxes[j])) continue;
      check_pair(net, std::min(i, j), std::max(i, j), src);
    }
  }
}

}  // namespace certmesh::pipeline
