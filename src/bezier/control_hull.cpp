// Exact boxes, hulls and separating-axis tests (see header).
#include "certmesh/bezier/control_hull.hpp"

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

// Projections of both sets on `axis` are strictly apart.
bool separated_along(const Point2& axis, const std::vector<Point2>& a, const std::vector<Point2>& b) {
  Rational a_min = dot(axis, a.front()), a_max = a_min;
  for (const Point2& p : a) {
    Rational v = dot(axis, p);
    if (v < a_min) a_min = v;
    if (v > a_max) a_max = std::move(v);
  }
  Rational b_min = dot(axis, b.front()), b_max = b_min;
  for (const Point2& p : b) {
    Rational v = dot(axis, p);
    if (v < b_min) b_min = v;
    if (v > b_max) b_max = std::move(v);
  }
  return a_max < b_min || b_max < a_min;
}

bool some_edge_separates(const std::vector<Point2>& edges_of, const std::vector<Point2>& a,
                         const std::vector<Point2>& b) {
  const std::size_t m = edges_of.size();
  if (m < 2) return false;
  const std::size_t edge_count = m == 2 ? 1 : m;
  for (std::size_t i = 0; i < edge_count; ++i) {
    const Point2 e = edges_of[(i + 1) % m] - edges_of[i];
    if (separated_along(Point2(-e.y, e.x), a, b)) return true;
    // A segment hull also needs its own direction (collinear segments, points beyond it).
    if (m == 2 && separated_along(e, a, b)) return true;
  }
  return false;
}

}  // namespace

bool hulls_disjoint(const std::vector<Point2>& hull_a, const std::vector<Point2>& hull_b) {
  if (hull_a.empty() || hull_b.empty()) return true;
  if (hull_a.size() == 1 && hull_b.size() == 1) return hull_a.front() != hull_b.front();
  return some_edge_separates(hull_a, hull_a, hull_b) || some_edge_separates(hull_b, hull_a, hull_b);
}

}  // namespace certmesh
