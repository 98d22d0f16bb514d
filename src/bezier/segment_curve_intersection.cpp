// Exact segment/curve intersection through root isolation (see curve_intersection.hpp).
#include "certmesh/bezier/curve_intersection.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/polynomial.hpp"
#include "certmesh/exact/error.hpp"

#include <algorithm>

namespace certmesh {

namespace {

Rational power_of_two_inverse(int e) { return Rational(1) / Rational(Integer(1) << (e > 0 ? e : 1)); }

// Bounds of s(t) = g(t) / D over the bracket when g is monotone on it, else [0, 1].
std::pair<Rational, Rational> segment_parameter_bounds(const PowerPolynomial& g, const Rational& d,
                                                       const RootBracket& r) {
  const PowerPolynomial dg = derivative(g);
  const bool monotone = dg.empty() || count_roots(dg, r.lo, r.hi) == 0 ||
                        (count_roots(dg, r.lo, r.hi) == 1 && sign_of(evaluate_power(dg, r.hi)) == 0);
  if (!monotone) return {Rational(0), Rational(1)};
  Rational s0 = evaluate_power(g, r.lo) / d, s1 = evaluate_power(g, r.hi) / d;
  if (s1 < s0) std::swap(s0, s1);
  return {std::max(s0, Rational(0)), std::min(s1, Rational(1))};
}

}  // namespace

std::optional<CurveIntersection> intersect_segment_curve(const Point2& p, const Point2& q, const BezierCurve& c,
                                                         int max_depth) {
  require_nondegenerate(c, "intersect_segment_curve");
  if (p == q) throw InputError("intersect_segment_curve: zero-length segment");
  const Point2 d = q - p;
  const Rational length2 = squared_length(d);
  std::vector<Rational> fb, gb;
  for (const Point2& x : c.poles) {
    fb.push_back(cross(d, x - p));
    gb.push_back(dot(d, x - p));
  }
  const PowerPolynomial f = power_from_bernstein(fb);
  if (f.empty()) return std::nullopt;  // c lies on the line
  const PowerPolynomial g = power_from_bernstein(gb);
  PowerPolynomial g_minus = g;  // g - |d|^2: s(t) - 1 up to the factor |d|^2
  if (g_minus.empty()) g_minus.push_back(Rational(0));
  g_minus[0] -= length2;
  trim(g_minus);

  CurveIntersection result;
  const Rational width = power_of_two_inverse(max_depth);
  for (RootBracket r : isolate_roots(f, Rational(0), Rational(1))) {
    const int below = sign_at_root(f, r, g);        // sign of s(t)
    const int above = sign_at_root(f, r, g_minus);  // sign of s(t) - 1
    if (below < 0 || above > 0) continue;           // on the line, outside the segment
    const bool segment_end = below == 0 || above == 0;
    const bool curve_end = r.lo == r.hi && (sign_of(r.lo) == 0 || r.lo == 1);
    if (segment_end && curve_end) {
      const Point2 joint = evaluate(c, r.lo);
      if (std::find(result.joints.begin(), result.joints.end(), joint) == result.joints.end())
        result.joints.push_back(joint);
      continue;
    }
    result.kind = IntersectionKind::Intersect;
    r = refine_root(f, r, width);
    if (r.lo == r.hi) {
      const Rational s = evaluate_power(g, r.lo) / length2;
      result.where = {s, s, r.lo, r.hi};
      result.point = evaluate(c, r.lo);
    } else {
      const auto [s0, s1] = segment_parameter_bounds(g, length2, r);
      result.where = {s0, s1, r.lo, r.hi};
    }
    return result;
  }
  result.kind = result.joints.empty() ? IntersectionKind::Disjoint : IntersectionKind::MeetAtSharedEndpoints;
  return result;
}

}  // namespace certmesh
