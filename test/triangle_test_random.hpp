// test/triangle_test_random.hpp — seeded random exact data for the Bézier triangle and
// quality suites: small rationals, barycentrics, control nets, curved maps.
#pragma once

#include "certmesh/bezier/triangle_ops.hpp"

#include <random>

namespace certmesh::testing {

struct TriangleRng {
  std::mt19937 gen;
  explicit TriangleRng(unsigned seed) : gen(seed) {}

  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen); }
  Rational rational(int range = 20) { return Rational(integer(-range, range), integer(1, 9)); }
  Point2 point() { return {rational(), rational()}; }

  // Barycentrics with small denominators; inside the domain (or on its boundary) when
  // `inside`, otherwise anywhere (extrapolation).
  Bary bary(bool inside = true) {
    if (!inside) {
      const Rational a = rational(3), b = rational(3);
      return {a, b, Rational(1) - a - b};
    }
    const int q = integer(3, 12);
    const int a = integer(0, q), b = integer(0, q - a);
    return {Rational(a, q), Rational(b, q), Rational(q - a - b, q)};
  }
  Bary interior_bary() {
    const int q = integer(3, 12);
    const int a = integer(1, q - 2), b = integer(1, q - a - 1);
    return {Rational(a, q), Rational(b, q), Rational(q - a - b, q)};
  }

  BezierTriangle map(int n) {
    BezierTriangle t{n, {}};
    for (std::size_t m = 0; m < triangle_net_size(n); ++m) t.net.push_back(point());
    return t;
  }
  BernsteinTriangle<Rational> scalar(int n) {
    BernsteinTriangle<Rational> t{n, {}};
    for (std::size_t m = 0; m < triangle_net_size(n); ++m) t.net.push_back(rational());
    return t;
  }

  // A counter-clockwise triangle with doubled area > 4 and coordinates in [-10, 10].
  std::array<Point2, 3> ccw_triangle() {
    for (;;) {
      std::array<Point2, 3> t{Point2(rational(10), rational(10)), Point2(rational(10), rational(10)),
                              Point2(rational(10), rational(10))};
      const Rational d = cross(t[1] - t[0], t[2] - t[0]);
      if (d > 4) return t;
      if (d < -4) return {t[0], t[2], t[1]};
    }
  }
  // A random linear map elevated to degree n, every control point moved by up to `amount`.
  BezierTriangle perturbed(int n, const Rational& amount) {
    const auto t = ccw_triangle();
    BezierTriangle p = linear_triangle(t[0], t[1], t[2], n);
    for (Point2& c : p.net) c += amount * Point2(Rational(integer(-8, 8), 8), Rational(integer(-8, 8), 8));
    return p;
  }
};

}  // namespace certmesh::testing
