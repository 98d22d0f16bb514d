// Exact boxes, hulls and separating-axis tests (see header).
#include "certmesh/bezier/control_hull.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/predicates.hpp"

#include <algorithm>

namespace certmesh {

std::vector<Point2> convex_hull(std::vector<Point2> points) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Point2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Point2& p : points) {  // lower chain
    while (k >= 2 && orient2d(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = points.size() - 1; i-- > 0;) {  // upper chain
    while (k >= lower && orient2d(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

namespace {

// Points over one common denominator (an exact similarity with a positive factor: every
// separation test below answers alike on the numerators, with integer products only).
struct IntegerPoint {
  Integer x, y;
};

// Projections of both sets on `axis` are strictly apart.
bool separated_along(const IntegerPoint& axis, const std::vector<IntegerPoint>& a, const std::vector<IntegerPoint>& b) {
  Integer v;
  const auto project = [&](const IntegerPoint& p) -> const Integer& {
    mpz_mul(v.backend().data(), axis.x.backend().data(), p.x.backend().data());
    mpz_addmul(v.backend().data(), axis.y.backend().data(), p.y.backend().data());
    return v;
  };
  const auto range = [&](const std::vector<IntegerPoint>& pts, Integer& lo, Integer& hi) {
    lo = hi = project(pts.front());
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const Integer& x = project(pts[i]);
      if (x < lo) lo = x;
      else if (x > hi) hi = x;
    }
  };
  Integer a_min, a_max, b_min, b_max;
  range(a, a_min, a_max);
  range(b, b_min, b_max);
  return a_max < b_min || b_max < a_min;
}

bool some_edge_separates(const std::vector<IntegerPoint>& edges_of, const std::vector<IntegerPoint>& a,
                         const std::vector<IntegerPoint>& b) {
  const std::size_t m = edges_of.size();
  if (m < 2) return false;
  const std::size_t edge_count = m == 2 ? 1 : m;
  for (std::size_t i = 0; i < edge_count; ++i) {
    const IntegerPoint& p = edges_of[i];
    const IntegerPoint& q = edges_of[(i + 1) % m];
    const IntegerPoint e{q.x - p.x, q.y - p.y};
    if (separated_along(IntegerPoint{-e.y, e.x}, a, b)) return true;
    // A segment hull also needs its own direction (collinear segments, points beyond it).
    if (m == 2 && separated_along(e, a, b)) return true;
  }
  return false;
}

}  // namespace

bool hulls_disjoint(const std::vector<Point2>& hull_a, const std::vector<Point2>& hull_b) {
  if (hull_a.empty() || hull_b.empty()) return true;
  if (hull_a.size() == 1 && hull_b.size() == 1) return hull_a.front() != hull_b.front();
  std::vector<const Rational*> coordinates;
  coordinates.reserve(2 * (hull_a.size() + hull_b.size()));
  for (const std::vector<Point2>* hull : {&hull_a, &hull_b})
    for (const Point2& p : *hull) {
      coordinates.push_back(&p.x);
      coordinates.push_back(&p.y);
    }
  CommonDenominator cd = common_denominator_of(coordinates);
  std::vector<IntegerPoint> a(hull_a.size()), b(hull_b.size());
  std::size_t k = 0;
  for (std::vector<IntegerPoint>* pts : {&a, &b})
    for (IntegerPoint& p : *pts) {
      p.x = std::move(cd.num[k++]);
      p.y = std::move(cd.num[k++]);
    }
  return some_edge_separates(a, a, b) || some_edge_separates(b, a, b);
}

}  // namespace certmesh
