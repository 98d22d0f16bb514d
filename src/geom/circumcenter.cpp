#include "certmesh/geom/circumcenter.hpp"

#include "certmesh/exact/bits.hpp"

#include <stdexcept>

namespace certmesh {

Point2 circumcenter(const Point2& a, const Point2& b, const Point2& c) {
  const Point2 u = b - a, v = c - a;
  const Rational d = 2 * cross(u, v);
  if (d.is_zero()) throw std::invalid_argument("circumcenter: collinear points");
  const Rational lu = squared_length(u), lv = squared_length(v);
  return a + Point2{(lu * v.y - lv * u.y) / d, (lv * u.x - lu * v.x) / d};
}

Rational circumradius_squared(const Point2& a, const Point2& b, const Point2& c) {
  return squared_distance(circumcenter(a, b, c), a);
}

Point2 round_to_dyadic_grid(const Point2& p, long m) {
  return {round_to_dyadic(p.x, m), round_to_dyadic(p.y, m)};
}

long grid_exponent_for(const Rational& r_squared, int k) {
  if (r_squared.sign() <= 0) throw std::invalid_argument("grid_exponent_for: r^2 must be > 0");
  const long n = 2L * k - 1 - floor_log2(r_squared);
  return n >= 0 ? (n + 1) / 2 : -((-n) / 2);  // ceil(n / 2)
}

RoundedPoint rounded_circumcenter(const Point2& a, const Point2& b, const Point2& c, int k) {
  const Point2 center = circumcenter(a, b, c);
  const long m = grid_exponent_for(squared_distance(center, a), k);
  return {round_to_dyadic_grid(center, m), m};
}

}  // namespace certmesh
