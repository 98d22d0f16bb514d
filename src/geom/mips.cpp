#include "certmesh/geom/mips.hpp"

#include <stdexcept>

namespace certmesh {

namespace {

struct SumAndArea {
  Rational s;  // sum of squared edge lengths
  Rational d;  // doubled signed area
};

SumAndArea sum_and_area(const Point2& a, const Point2& b, const Point2& c) {
  return {squared_distance(a, b) + squared_distance(b, c) + squared_distance(c, a),
          cross(b - a, c - a)};
}

}  // namespace

std::optional<Rational> linear_mips_squared(const Point2& a, const Point2& b, const Point2& c) {
  const SumAndArea t = sum_and_area(a, b, c);
  if (t.d.sign() <= 0) return std::nullopt;
  return t.s * t.s / (3 * t.d * t.d);
}

bool linear_mips_at_most(const Point2& a, const Point2& b, const Point2& c, const Rational& mu) {
  if (mu.sign() < 0) return false;
  const SumAndArea t = sum_and_area(a, b, c);
  if (t.d.sign() <= 0) return false;
  return t.s * t.s <= 3 * mu * mu * t.d * t.d;
}

Rational worst_mips_squared_for_min_angle(const Rational& tan_phi) {
  if (tan_phi.sign() <= 0) throw std::invalid_argument("worst_mips_squared_for_min_angle: tan(phi) must be > 0");
  const Rational num = 3 + tan_phi * tan_phi;
  return num * num / (3 * tan_phi * tan_phi);
}

}  // namespace certmesh
