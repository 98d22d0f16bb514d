// Implementation of src/pipeline/split_parameter.hpp.
#include "split_parameter.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/geom/point.hpp"

#include <array>
#include <optional>

namespace certmesh::pipeline {

namespace {

// 12 bits: the proxy only ranks candidates, and a coarse bracket keeps the square roots cheap.
constexpr int kTurningBits = 12;

Rational turning_proxy(const Point2& a, const Point2& b) {
  const Rational c = cross(a, b), d = dot(a, b);
  const Rational sine = sqrt_lower(c * c / (squared_length(a) * squared_length(b)), kTurningBits);
  return d >= 0 ? sine : Rational(2) - sine;
}

}  // namespace

Rational control_polygon_turning(const BezierCurve& c) {
  Rational total;
  std::optional<Point2> previous;  // the last non-zero edge: coincident poles turn nothing
  for (std::size_t i = 0; i + 1 < c.poles.size(); ++i) {
    const Point2 e = c.poles[i + 1] - c.poles[i];
    if (squared_length(e) == 0) continue;
    if (previous) total += turning_proxy(*previous, e);
    previous = e;
  }
  return total;
}

Rational split_parameter(const BezierCurve& c, SplitRule rule) {
  const Rational half(1, 2);
  if (rule == SplitRule::Midpoint || control_polygon_turning(c) == 0) return half;
  static const std::array<Rational, 5> candidates{Rational(1, 2), Rational(3, 8), Rational(5, 8), Rational(1, 4),
                                                  Rational(3, 4)};
  Rational best = half;
  std::optional<Rational> best_imbalance;
  for (const Rational& t : candidates) {
    const auto [left, right] = split(c, t);
    const Rational imbalance = abs(control_polygon_turning(left) - control_polygon_turning(right));
    if (!best_imbalance || imbalance < *best_imbalance) {
      best = t;
      best_imbalance = imbalance;
    }
  }
  return best;
}

}  // namespace certmesh::pipeline
