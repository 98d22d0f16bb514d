// Exact ray/curve crossings by root isolation (bezier/curve_ray.hpp).
#include "certmesh/bezier/curve_ray.hpp"

#include "certmesh/bezier/polynomial.hpp"

#include <algorithm>

namespace certmesh {

std::optional<int> ray_crossings(const Point2& p, const Point2& dir, const BezierCurve& c) {
  std::vector<Rational> fb, sb;
  for (const Point2& x : c.poles) {
    fb.push_back(cross(dir, x - p));
    sb.push_back(dot(dir, x - p));
  }
  // The curve lies in the convex hull of its poles: all on one side of the line, or all
  // behind p, means no crossing (and no degeneracy) without any root finding.
  auto positive = [](const Rational& v) { return v > 0; };
  auto negative = [](const Rational& v) { return v < 0; };
  if (std::all_of(fb.begin(), fb.end(), positive) || std::all_of(fb.begin(), fb.end(), negative) ||
      std::all_of(sb.begin(), sb.end(), negative))
    return 0;
  const PowerPolynomial f = power_from_bernstein(fb);
  if (f.empty()) return std::nullopt;  // c runs along the line of the ray
  const PowerPolynomial s = power_from_bernstein(sb);
  const PowerPolynomial df = derivative(f);
  int count = 0;
  for (const RootBracket& r : isolate_roots(f, Rational(0), Rational(1))) {
    const int ahead = sign_at_root(f, r, s);
    if (ahead < 0) continue;
    if (ahead == 0) return std::nullopt;  // p lies on c
    if (r.lo == r.hi && (r.lo == 0 || r.lo == 1)) return std::nullopt;  // through an end point
    if (sign_at_root(f, r, df) == 0) return std::nullopt;               // tangent to c
    ++count;
  }
  return count;
}

bool point_on_curve(const Point2& p, const BezierCurve& c) {
  std::vector<Rational> xb, yb;
  for (const Point2& q : c.poles) {
    xb.push_back(q.x - p.x);
    yb.push_back(q.y - p.y);
  }
  const PowerPolynomial x = power_from_bernstein(xb), y = power_from_bernstein(yb);
  if (x.empty() && y.empty()) return true;  // a constant curve at p
  const PowerPolynomial g = polynomial_gcd(x, y);  // monic; {} only when both are zero
  if (g.size() == 1) return false;                  // no common root
  return count_roots(g, Rational(0), Rational(1)) > 0 || sign_of(evaluate_power(g, Rational(0))) == 0;
}

}  // namespace certmesh
