// Input validation (domain/validate.hpp).
#include "certmesh/domain/validate.hpp"

#include "certmesh/bezier/control_hull.hpp"
#include "certmesh/bezier/curve_intersection.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_regularity.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/bezier/tangent_joint.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/geom/direction_order.hpp"

#include <algorithm>
#include <numeric>

namespace certmesh::domain {

namespace {

std::string approx(const Point2& p) { return "(" + to_decimal(p.x, 8) + ", " + to_decimal(p.y, 8) + ")"; }

void check_curve(const CurveNetwork& net, std::size_t i, const std::string& src) {
  const BezierCurve& c = net.curves[i].curve;
  const std::vector<Rational>& w = net.curves[i].weights;
  const RegularityResult reg = w.empty() ? regularity(c, 20) : regularity(as_rational(c, w), 20);
  if (reg.status == Certainty::Fails)
    throw InputError(src + ": " + net.describe(i) + " is not regular: its derivative vanishes at t = " +
                         to_decimal(reg.t0, 8) + ", point " + approx(evaluate(c, w, reg.t0)),
                     net.site(src, {i}, evaluate(c, w, reg.t0)));
  if (reg.status == Certainty::Undecided)
    throw InputError(src + ": " + net.describe(i) + ": regularity could not be certified near t in [" +
                         to_decimal(reg.t0, 8) + ", " + to_decimal(reg.t1, 8) + "] (derivative nearly vanishes)",
                     net.site(src, {i}, evaluate(c, w, reg.t0)));
  const SelfIntersection self = self_intersection(c, 20, w);
  if (self.kind == SelfIntersectionKind::Intersect)
    throw InputError(src + ": " + net.describe(i) + " intersects itself" +
                         (self.point ? " at " + approx(*self.point) : std::string()),
                     net.site(src, {i}, self.point));
  if (self.kind == SelfIntersectionKind::Undecided)
    throw InputError(src + ": " + net.describe(i) + ": self-intersection undecided at the depth limit", net.site(src, {i}));
}

// A common point at exact parameters where both curves have parallel tangents: an end of
// one lying on the other with the same direction, as where partly coincident curves part
// (one drawn along a stretch of the other).
bool tangent_contact(const CurveNetwork& net, std::size_t i, std::size_t j, const CurveIntersection& x) {
  if (!x.point || x.where.a0 != x.where.a1 || x.where.b0 != x.where.b1) return false;
  return cross(derivative_at(net.curves[i].curve, net.curves[i].weights, x.where.a0),
               derivative_at(net.curves[j].curve, net.curves[j].weights, x.where.b0)) == 0;
}

// The end of either curve nearest to a crossing at x, for the message: a contour that
// overshoots its own start by a rounding error crosses a short way from that end, and the
// distance says by how much (", 0.005 from the end of curve 2 (curve_id 2) at (0.005, -0.005)").
std::string nearest_end(const CurveNetwork& net, std::size_t i, std::size_t j, const Point2& x) {
  std::optional<Rational> best;
  std::string text;
  for (std::size_t c : {i, j})
    for (bool start : {true, false}) {
      const Point2& e = start ? net.curves[c].curve.front() : net.curves[c].curve.back();
      const Rational d2 = squared_distance(e, x);
      if (d2 == 0 || (best && *best <= d2)) continue;
      best = d2;
      Rational scale = 1;  // sqrt bracket relative to the distance (sqrt_bounds.hpp is absolute below 1)
      while (d2 * scale * scale < 1) scale *= 1024;
      text = ", " + to_decimal(sqrt_upper(d2 * scale * scale, 8) / scale, 3) + " from the " + (start ? "start" : "end") +
             " of " + net.describe(c) + " at " + approx(e);
    }
  return text;
}

void report(const CurveNetwork& net, std::size_t i, std::size_t j, const CurveIntersection& x,
            const WeightedCurve& piece_i, const std::string& src) {
  const std::string both = net.describe(i) + " and " + net.describe(j);
  const Point2 near = x.point ? *x.point : evaluate(piece_i.curve, piece_i.weights, x.where.a0);
  switch (x.kind) {
    case IntersectionKind::Disjoint:
    case IntersectionKind::MeetAtSharedEndpoints:
      return;
    case IntersectionKind::Intersect:
      if (x.overlap)
        throw InputError(src + ": " + both + " overlap (duplicate or coincident curves)", net.site(src, {i, j}, near));
      if (tangent_contact(net, i, j, x))
        throw InputError(src + ": " + both + " meet at " + approx(near) +
                             " with the same tangent, an end of one on the other: they touch there or coincide along "
                             "a stretch (partly coincident curves); split them where they part so that the common "
                             "part is one curve, or remove the duplicate",
                         net.site(src, {i, j}, near));
      if (net.curves[i].is_rational() || net.curves[j].is_rational())
        throw InputError(src + ": " + both + " intersect other than at shared end points" +
                             (x.point ? " at " : " at about ") + approx(near) + nearest_end(net, i, j, near) +
                             ": crossings of rational curves are not split yet; cut the curves there in the input",
                         net.site(src, {i, j}, near));
      throw InputError(src + ": " + both + " intersect other than at shared end points" +
                           (x.point ? " at " : " at about ") + approx(near) + nearest_end(net, i, j, near) +
                           ": curved crossings are not at rational points, so they cannot be split exactly; if these "
                           "are overlapping contours (a font glyph, layered shapes), remove the overlap in the "
                           "editor or with a path union first",
                       net.site(src, {i, j}, near));
    case IntersectionKind::Undecided:
      throw InputError(src + ": " + both +
                           (x.tangent_at_joint ? " meet at a zero angle at a joint"
                                               : " come too close to decide whether they intersect") +
                           " near " + approx(near),
                       net.site(src, {i, j}, near));
  }
}

// Curves meeting at a zero angle: near each such joint J the pieces a[J, ha] and b[J, hb]
// are proven to share only J (tangent_joint.hpp); every other pair of pieces goes through
// the general test again.
void check_tangent_pair(const CurveNetwork& net, std::size_t i, std::size_t j, const CurveIntersection& first,
                        const std::string& src) {
  const NetworkCurve& a = net.curves[i];
  const NetworkCurve& b = net.curves[j];
  struct Cut {
    bool a_start, b_start;
    Rational ha, hb;
  };
  auto from = [](const NetworkCurve& c, bool start) {
    return start ? WeightedCurve{c.curve, c.weights} : reversed(c.curve, c.weights);
  };
  std::vector<Cut> cuts;
  for (bool a_start : {true, false})
    for (bool b_start : {true, false}) {
      const Point2& p = a_start ? a.curve.front() : a.curve.back();
      if (p != (b_start ? b.curve.front() : b.curve.back())) continue;
      const WeightedCurve fa = from(a, a_start), fb = from(b, b_start);
      if (compare_directions(start_tangent(fa.curve), start_tangent(fb.curve)) != 0) continue;
      const auto sep = separate_at_tangent_start(fa.curve, fb.curve, fa.weights, fb.weights);
      if (!sep)
        throw InputError(src + ": " + net.describe(i) + " and " + net.describe(j) + " meet at a zero angle at " +
                             approx(p) + " with the same curvature there: not supported",
                         net.site(src, {i, j}, p));
      cuts.push_back({a_start, b_start, sep->ha, sep->hb});
    }
  if (cuts.empty()) report(net, i, j, first, {a.curve, a.weights}, src);
  // pieces: [0] the middle, then one per cut
  auto pieces = [&](const NetworkCurve& c, bool of_a) {
    Rational lo = 0, hi = 1;
    std::vector<WeightedCurve> out(1);
    for (const Cut& cut : cuts) {
      const bool at_start = of_a ? cut.a_start : cut.b_start;
      const Rational& h = of_a ? cut.ha : cut.hb;
      (at_start ? lo : hi) = at_start ? h : Rational(1) - h;
      out.push_back(at_start ? restrict_to(c.curve, c.weights, Rational(0), h)
                             : restrict_to(c.curve, c.weights, Rational(1) - h, Rational(1)));
    }
    out[0] = restrict_to(c.curve, c.weights, lo, hi);
    return out;
  };
  const std::vector<WeightedCurve> pa = pieces(a, true), pb = pieces(b, false);
  for (std::size_t x = 0; x < pa.size(); ++x)
    for (std::size_t y = 0; y < pb.size(); ++y)
      if (x == 0 || x != y)
        report(net, i, j, intersect(pa[x].curve, pb[y].curve, 28, pa[x].weights, pb[y].weights), pa[x], src);
}

void check_pair(const CurveNetwork& net, std::size_t i, std::size_t j, const std::string& src) {
  const NetworkCurve &a = net.curves[i], &b = net.curves[j];
  const CurveIntersection x = intersect(a.curve, b.curve, 28, a.weights, b.weights);
  if (x.kind == IntersectionKind::Undecided && x.tangent_at_joint) check_tangent_pair(net, i, j, x, src);
  else report(net, i, j, x, {a.curve, a.weights}, src);
}

}  // namespace

std::vector<ZeroAngle> validate_network(const CurveNetwork& net, const std::string& src) {
  const std::size_t n = net.curves.size();
  for (std::size_t i = 0; i < n; ++i) check_curve(net, i, src);
  std::vector<ZeroAngle> zero;
  for (std::size_t ji = 0; ji < net.joints.size(); ++ji)
    for (std::size_t k = 0; k < net.joints[ji].ends.size(); ++k)
      if (net.sector_is_zero(net.joints[ji], k)) zero.push_back({ji, k});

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
  return zero;
}

void refuse_zero_angles_in_domain(const CurveNetwork& net, const std::vector<ZeroAngle>& zero_angles,
                                  const DomainSides& sides, const std::string& src) {
  for (const ZeroAngle& z : zero_angles) {
    const Joint& j = net.joints[z.joint];
    const CurveEnd& e0 = j.ends[z.sector];
    const CurveEnd& e1 = j.ends[(z.sector + 1) % j.ends.size()];
    // the sector lies Left of end e0's outgoing direction
    if (sides.borders_domain(e0.curve, e0.at_start ? 0 : 1))
      throw InputError(src + ": " + net.describe(e0.curve) + " and " + net.describe(e1.curve) +
                           " form a zero angle at the joint " + approx(j.point) + " inside the domain (allowed only outside it)",
                       net.site(src, {e0.curve, e1.curve}, j.point));
  }
}

}  // namespace certmesh::domain
