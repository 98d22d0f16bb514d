// Bézier curves: Bernstein algorithms, curve operations, shape measures, regularity and
// intersection tests, on seeded random exact curves of degree 1..6 and constructed cases
// whose answers follow from their construction.
#include "certmesh/bezier/bernstein.hpp"
#include "certmesh/bezier/curve_box.hpp"
#include "certmesh/bezier/control_hull.hpp"
#include "certmesh/bezier/curve_intersection.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_ray.hpp"
#include "certmesh/bezier/curve_regularity.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/bezier/direction_cone.hpp"
#include "certmesh/bezier/polynomial.hpp"
#include "certmesh/bezier/tangent_joint.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/predicates.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <vector>

using namespace certmesh;

namespace {

Rational random_rational(std::mt19937& rng, int range = 20, int max_den = 8) {
  std::uniform_int_distribution<int> num(-range, range), den(1, max_den);
  return Rational(num(rng), den(rng));
}

// A parameter strictly inside (0, 1) with a small denominator (often not dyadic).
Rational random_parameter(std::mt19937& rng) {
  std::uniform_int_distribution<int> den(2, 17);
  const int q = den(rng);
  std::uniform_int_distribution<int> num(1, q - 1);
  return Rational(num(rng), q);
}

BezierCurve random_curve(std::mt19937& rng, int degree) {
  std::vector<Point2> poles;
  for (int i = 0; i <= degree; ++i) poles.emplace_back(random_rational(rng), random_rational(rng));
  if (poles.front() == poles.back()) poles.back().x += 1;
  return BezierCurve(poles);
}

Point2 P(long x, long y) { return Point2(Rational(x), Rational(y)); }
Point2 P(const Rational& x, const Rational& y) { return Point2(x, y); }

// C(n, k) by the multiplicative formula, independent of the cached Pascal triangle.
Rational choose(int n, int k) {
  Rational r(1);
  for (int i = 1; i <= k; ++i) r = r * Rational(n - k + i) / Rational(i);
  return r;
}

Rational power(const Rational& x, int e) {
  Rational r(1);
  for (int i = 0; i < e; ++i) r *= x;
  return r;
}

// Bernstein coefficients of sum_k a_k t^k (degree n = a.size() - 1):
//   b_i = sum_{k <= i} C(i, k) / C(n, k) a_k.
std::vector<Point2> power_to_bernstein(const std::vector<Point2>& a) {
  const int n = static_cast<int>(a.size()) - 1;
  std::vector<Point2> b(a.size(), P(0, 0));
  for (int i = 0; i <= n; ++i)
    for (int k = 0; k <= i; ++k) b[i] += (choose(i, k) / choose(n, k)) * a[k];
  return b;
}

Point2 power_evaluate(const std::vector<Point2>& a, const Rational& t) {
  Point2 r = P(0, 0);
  for (std::size_t k = 0; k < a.size(); ++k) r += power(t, static_cast<int>(k)) * a[k];
  return r;
}

Point2 power_derivative(const std::vector<Point2>& a, const Rational& t) {
  Point2 r = P(0, 0);
  for (std::size_t k = 1; k < a.size(); ++k)
    r += (Rational(static_cast<long>(k)) * power(t, static_cast<int>(k) - 1)) * a[k];
  return r;
}

bool contains(const Rational& lo, const Rational& hi, const Rational& t) { return lo <= t && t <= hi; }

}  // namespace

TEST_CASE("binomial coefficients match the multiplicative formula") {
  for (int n = 0; n <= 30; ++n)
    for (int k = -1; k <= n + 1; ++k) {
      const Rational expected = (k < 0 || k > n) ? Rational(0) : choose(n, k);
      CHECK(Rational(binomial(n, k)) == expected);
    }
  CHECK_THROWS_AS(binomial(-1, 0), InputError);
}

TEST_CASE("scalar Bernstein evaluation equals the explicit basis sum") {
  std::mt19937 rng(11);
  for (int n = 0; n <= 6; ++n)
    for (int rep = 0; rep < 10; ++rep) {
      std::vector<Rational> b;
      for (int i = 0; i <= n; ++i) b.push_back(random_rational(rng));
      const Rational t = random_rational(rng, 3, 5);  // also outside [0, 1]
      Rational sum(0);
      for (int i = 0; i <= n; ++i) sum += choose(n, i) * power(1 - t, n - i) * power(t, i) * b[i];
      CHECK(bernstein_evaluate(b, t) == sum);
      // Split halves evaluate to the same polynomial on their sub-intervals.
      const Rational s = random_parameter(rng);
      const auto halves = bernstein_split(b, s);
      CHECK(bernstein_evaluate(halves.first, t) == bernstein_evaluate(b, s * t));
      CHECK(bernstein_evaluate(halves.second, t) == bernstein_evaluate(b, s + (1 - s) * t));
      // One-step elevation equals repeated elevation by one, and keeps the values.
      std::vector<Rational> stepwise = b;
      for (int m = n + 1; m <= n + 3; ++m) stepwise = bernstein_elevate(stepwise);
      CHECK(bernstein_elevate_to(b, n + 3) == stepwise);
      CHECK(bernstein_evaluate(stepwise, t) == bernstein_evaluate(b, t));
    }
  CHECK_THROWS_AS(bernstein_elevate_to(std::vector<Rational>{1, 2, 3}, 1), InputError);
  CHECK_THROWS_AS(bernstein_evaluate(std::vector<Rational>{}, Rational(0)), InputError);
}

TEST_CASE("evaluate, split and restrict agree on random curves of degree 1..6") {
  std::mt19937 rng(2026);
  for (int n = 1; n <= 6; ++n)
    for (int rep = 0; rep < 8; ++rep) {
      const BezierCurve c = random_curve(rng, n);
      CHECK(evaluate(c, Rational(0)) == c.front());
      CHECK(evaluate(c, Rational(1)) == c.back());
      const Rational t = random_parameter(rng);
      const auto [left, right] = split(c, t);
      CHECK(left.degree() == n);
      CHECK(left.back() == evaluate(c, t));
      CHECK(right.front() == evaluate(c, t));
      for (int k = 0; k < 5; ++k) {
        const Rational u = random_parameter(rng);
        CHECK(evaluate(left, u) == evaluate(c, t * u));
        CHECK(evaluate(right, u) == evaluate(c, t + (1 - t) * u));
      }
      Rational t0 = random_parameter(rng), t1 = random_parameter(rng);
      if (t0 == t1) t1 = 1;
      const BezierCurve piece = restrict_to(c, t0, t1);
      const BezierCurve back = restrict_to(c, t1, t0);
      CHECK(piece.front() == evaluate(c, t0));
      CHECK(back.front() == evaluate(c, t1));
      CHECK(back == reversed(piece));
      for (int k = 0; k < 5; ++k) {
        const Rational u = random_parameter(rng);
        CHECK(evaluate(piece, u) == evaluate(c, t0 + (t1 - t0) * u));
        CHECK(evaluate(back, u) == evaluate(c, t1 + (t0 - t1) * u));
      }
      CHECK(restrict_to(c, Rational(0), Rational(1)) == c);
      CHECK(restrict_to(c, Rational(1), Rational(0)) == reversed(c));
      CHECK(restrict_to(c, Rational(0), t) == left);
      CHECK(restrict_to(c, t, Rational(1)) == right);
    }
}

TEST_CASE("evaluate and derivative_at on integers equal the Rational de Casteljau") {
  // curve_ops evaluates over a common denominator; bernstein.hpp's recurrence on Point2 is
  // the reference (any t, also outside [0, 1] and with a non-dyadic denominator)
  std::mt19937 rng(4242);
  for (int n = 1; n <= 6; ++n)
    for (int rep = 0; rep < 8; ++rep) {
      const BezierCurve c = random_curve(rng, n);
      for (int k = 0; k < 6; ++k) {
        const Rational t = k == 0 ? Rational(1, 3) : random_rational(rng, 4, 9);
        CHECK(evaluate(c, t) == bernstein_evaluate(c.poles, t));
        CHECK(derivative_at(c, t) == bernstein_evaluate(bernstein_derivative(c.poles), t));
      }
    }
  const BezierCurve point({P(2, 3)});
  CHECK(evaluate(point, Rational(5, 7)) == P(2, 3));
}

TEST_CASE("parameter errors are InputErrors") {
  const BezierCurve c({P(0, 0), P(1, 2), P(3, 0)});
  CHECK_THROWS_AS(split(c, Rational(0)), InputError);
  CHECK_THROWS_AS(split(c, Rational(1)), InputError);
  CHECK_THROWS_AS(restrict_to(c, Rational(1, 2), Rational(1, 2)), InputError);
  CHECK_THROWS_AS(restrict_to(c, Rational(-1, 2), Rational(1, 2)), InputError);
  CHECK_THROWS_AS(restrict_to(c, Rational(0), Rational(3, 2)), InputError);
  CHECK_THROWS_AS(elevate(c, 1), InputError);
  CHECK_THROWS_AS(hodograph(BezierCurve({P(1, 1)})), InputError);
  CHECK_THROWS_AS(evaluate(BezierCurve(), Rational(0)), InputError);
  const BezierCurve point({P(2, 3), P(2, 3), P(2, 3)});
  CHECK_THROWS_AS(intersect(point, c), InputError);
  CHECK_THROWS_AS(self_intersection(point), InputError);
  CHECK_THROWS_AS(control_angle(point), InputError);
  CHECK_THROWS_AS(start_tangent(point), InputError);
}

TEST_CASE("degree elevation keeps the curve") {
  std::mt19937 rng(7);
  for (int n = 1; n <= 6; ++n)
    for (int rep = 0; rep < 5; ++rep) {
      const BezierCurve c = random_curve(rng, n);
      const BezierCurve e = elevate(c, n + 1 + rep);
      CHECK(e.degree() == n + 1 + rep);
      CHECK(e.front() == c.front());
      CHECK(e.back() == c.back());
      for (int k = 0; k < 8; ++k) {
        const Rational t = random_rational(rng, 4, 7);
        CHECK(evaluate(e, t) == evaluate(c, t));
      }
      CHECK(elevate(c, n) == c);
    }
}

TEST_CASE("hodograph: exact derivative of power-basis curves; commutes with elevation") {
  std::mt19937 rng(99);
  for (int n = 1; n <= 6; ++n)
    for (int rep = 0; rep < 6; ++rep) {
      std::vector<Point2> a;
      for (int k = 0; k <= n; ++k) a.emplace_back(random_rational(rng), random_rational(rng));
      const BezierCurve c(power_to_bernstein(a));
      for (int k = 0; k < 6; ++k) {
        const Rational t = random_rational(rng, 3, 7);
        CHECK(evaluate(c, t) == power_evaluate(a, t));
        CHECK(derivative_at(c, t) == power_derivative(a, t));
        CHECK(evaluate(hodograph(c), t) == power_derivative(a, t));
      }
      CHECK(hodograph(c).degree() == n - 1);
      CHECK(hodograph(elevate(c, n + 2)) == elevate(hodograph(c), n + 1));
    }
}

TEST_CASE("control width and control angle against constructed end angles") {
  std::mt19937 rng(5);
  for (int n = 2; n <= 6; ++n)
    for (int rep = 0; rep < 6; ++rep) {
      // Base line p_0 -> p_n along (L, 0), rotated by a random rational direction (u, v)
      // (a similarity: angles unchanged). Start tangent at tan = 3/4, end at tan = 1.
      std::uniform_int_distribution<int> len(1, 9), coord(-5, 5);
      const Rational L(len(rng));
      int u = coord(rng), v = coord(rng);
      if (u == 0 && v == 0) u = 1;
      auto map = [&](const Rational& x, const Rational& y) {
        return P(Rational(u) * x - Rational(v) * y, Rational(v) * x + Rational(u) * y);
      };
      std::vector<Point2> poles(static_cast<std::size_t>(n) + 1);
      poles.front() = map(Rational(0), Rational(0));
      poles.back() = map(L, Rational(0));
      const Rational s0(len(rng), 10), s1(len(rng), 10);
      poles[1] = map(4 * s0, 3 * s0);             // angle atan(3/4) = 36.87°
      poles[n - 1] = map(L - s1, s1);             // angle 45°
      if (n == 2) poles[1] = map(L / 2, L / 2);  // quadratic: both 45°
      for (int i = 2; i < n - 1; ++i) poles[i] = map(random_rational(rng), random_rational(rng));
      const BezierCurve c(poles);
      CHECK(width_squared(c) == L * L * Rational(u * u + v * v));
      CHECK(compare_angles(end_angle(c), angle_from_tan(Rational(1))) == 0);
      if (n > 2) CHECK(compare_angles(start_angle(c), angle_from_tan(Rational(3, 4))) == 0);
      CHECK(compare_angles(control_angle(c), angle_from_tan(Rational(1))) == 0);
      CHECK(control_angle_at_most(c, Rational(1)));
      CHECK_FALSE(control_angle_at_most(c, Rational(99, 100)));
      // Reversal swaps the end angles, the control angle stays.
      CHECK(compare_angles(start_angle(reversed(c)), end_angle(c)) == 0);
      CHECK(compare_angles(control_angle(reversed(c)), control_angle(c)) == 0);
    }
  // p_1 == p_0: the tangent is p_2 - p_0 (here 90°, beyond any tan bound).
  const BezierCurve flat({P(0, 0), P(0, 0), P(0, 5), P(4, 0)});
  CHECK(start_tangent(flat) == P(0, 5));
  CHECK(compare_angles(start_angle(flat), right_angle()) == 0);
  CHECK_FALSE(control_angle_at_most(flat, Rational(1000)));
  CHECK(end_tangent(BezierCurve({P(0, 0), P(1, 1), P(2, 0), P(2, 0)})) == P(-1, 1));
  // Obtuse end angle (135°): larger than any angle below 90°.
  const BezierCurve hook({P(0, 0), P(-1, 1), P(2, 0)});
  CHECK(compare_angles(start_angle(hook), supplement(angle_from_tan(Rational(1)))) == 0);
  CHECK_FALSE(control_angle_at_most(hook, Rational(1000)));
  // Closed curve: no base line.
  const BezierCurve loop({P(0, 0), P(3, 1), P(1, 3), P(0, 0)});
  CHECK(width_squared(loop) == 0);
  CHECK_THROWS_AS(control_angle(loop), InputError);
  CHECK_THROWS_AS(control_angle_at_most(loop, Rational(1)), InputError);
  CHECK_THROWS_AS(control_angle_at_most(hook, Rational(-1)), InputError);
}

TEST_CASE("pointed direction cones") {
  CHECK(pointed_cone({P(1, 0), P(1, 1), P(0, 1)}));
  CHECK_FALSE(pointed_cone({P(1, 0), P(-1, 0)}));           // opposite
  CHECK_FALSE(pointed_cone({P(1, 0), P(-1, 1), P(-1, -1)}));  // 0 inside the hull
  CHECK_FALSE(pointed_cone({P(1, 0), P(0, 0)}));            // zero vector
  CHECK_FALSE(pointed_cone({}));
  const auto c = pointed_cone({P(1, 1), P(1, 0), P(2, 3), P(-1, 5), P(3, 1)});
  REQUIRE(c);
  CHECK(c->lo == P(1, 0));
  CHECK(c->hi == P(-1, 5));
  CHECK(cone_contains(*c, P(0, 1)));
  CHECK_FALSE(cone_contains(*c, P(1, -1)));
  CHECK_FALSE(cone_contains(*c, P(-1, 0)));
  // Random vectors: a cone exists iff 0 is not in their convex hull (brute force: an
  // opposite pair or a counter-clockwise triangle around 0), and then holds all of them.
  std::mt19937 rng(3);
  for (int rep = 0; rep < 300; ++rep) {
    std::vector<Point2> v;
    std::uniform_int_distribution<int> count(1, 5), coord(-3, 3);
    const int m = count(rng);
    for (int i = 0; i < m; ++i) {
      Point2 p = P(coord(rng), coord(rng));
      if (p == P(0, 0)) p = P(1, 2);
      v.push_back(p);
    }
    const auto cone = pointed_cone(v);
    bool zero_in_hull = false;
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t j = 0; j < v.size(); ++j) {
        if (sign_of(cross(v[i], v[j])) == 0 && sign_of(dot(v[i], v[j])) < 0) zero_in_hull = true;
        for (std::size_t k = 0; k < v.size(); ++k) {
          const int s1 = sign_of(cross(v[i], v[j])), s2 = sign_of(cross(v[j], v[k])),
                    s3 = sign_of(cross(v[k], v[i]));
          if (s1 > 0 && s2 > 0 && s3 > 0) zero_in_hull = true;
        }
      }
    CHECK(static_cast<bool>(cone) == !zero_in_hull);
    if (cone)
      for (const Point2& p : v) CHECK(cone_contains(*cone, p));
  }
}

TEST_CASE("convex hulls and their separation") {
  const std::vector<Point2> square = convex_hull({P(0, 0), P(2, 0), P(2, 2), P(0, 2), P(1, 1), P(1, 0)});
  CHECK(square == std::vector<Point2>{P(0, 0), P(2, 0), P(2, 2), P(0, 2)});
  CHECK(convex_hull({P(0, 0), P(1, 1), P(2, 2), P(1, 1)}) == std::vector<Point2>{P(0, 0), P(2, 2)});
  CHECK(convex_hull({P(3, 3), P(3, 3)}) == std::vector<Point2>{P(3, 3)});
  CHECK(hulls_disjoint(square, convex_hull({P(3, 0), P(4, 5), P(5, 0)})));
  CHECK_FALSE(hulls_disjoint(square, convex_hull({P(2, 2), P(4, 5), P(5, 0)})));  // touch
  CHECK(hulls_disjoint(square, convex_hull({P(5, 0), P(0, 5), P(5, 5)})));      // diagonal gap
  CHECK(hulls_disjoint({P(0, 0), P(1, 1)}, {P(2, 2), P(3, 3)}));                // collinear
  CHECK_FALSE(hulls_disjoint({P(0, 0), P(2, 2)}, {P(1, 1), P(3, 3)}));
  CHECK(hulls_disjoint({P(0, 0), P(2, 2)}, {P(3, 3)}));
  CHECK_FALSE(hulls_disjoint(square, {P(1, 1)}));
}

namespace {

// x on the closed segment [a, b] (a == b allowed).
bool on_segment(const Point2& a, const Point2& b, const Point2& x) {
  return orient2d(a, b, x) == 0 && std::min(a.x, b.x) <= x.x && x.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= x.y && x.y <= std::max(a.y, b.y);
}

bool closed_segments_meet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d), o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b);
}

// Oracle: closed convex hulls (CCW, from convex_hull) meet when edges meet or one holds a
// vertex of the other.
bool closed_hulls_meet(const std::vector<Point2>& a, const std::vector<Point2>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (closed_segments_meet(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
  const auto holds = [](const std::vector<Point2>& h, const Point2& x) {
    if (h.size() < 3) return false;
    for (std::size_t i = 0; i < h.size(); ++i)
      if (orient2d(h[i], h[(i + 1) % h.size()], x) < 0) return false;
    return true;
  };
  return holds(a, b.front()) || holds(b, a.front());
}

}  // namespace

TEST_CASE("hulls_disjoint agrees with an edge and containment oracle on random fractional hulls") {
  // Coordinates on a coarse grid of thirds and sevenths: many touching and collinear cases.
  std::mt19937 rng(5150);
  std::uniform_int_distribution<int> coord(-6, 6), count(1, 5);
  int disjoint = 0, meeting = 0;
  for (int rep = 0; rep < 400; ++rep) {
    const auto random_hull = [&](int den) {
      std::vector<Point2> pts;
      for (int k = count(rng); k > 0; --k) pts.push_back(P(Rational(coord(rng), den), Rational(coord(rng), den)));
      return convex_hull(pts);
    };
    const std::vector<Point2> a = random_hull(3), b = random_hull(rep % 2 == 0 ? 3 : 7);
    const bool apart = hulls_disjoint(a, b);
    CAPTURE(rep);
    CHECK(apart == !closed_hulls_meet(a, b));
    CHECK(hulls_disjoint(b, a) == apart);
    (apart ? disjoint : meeting)++;
  }
  CHECK(disjoint > 50);
  CHECK(meeting > 50);
}

namespace {

BezierCurve from_power(const std::vector<Point2>& a) { return BezierCurve(power_to_bernstein(a)); }

// x'(t) of the backtracking line 0, 3, -1, 2: 9 - 42 t + 42 t^2 (irrational roots).
Rational backtrack_speed(const Rational& t) { return 9 - 42 * t + 42 * t * t; }

}  // namespace

TEST_CASE("power-basis polynomials: conversion, gcd, root counts and brackets") {
  std::mt19937 rng(13);
  for (int n = 0; n <= 6; ++n) {
    std::vector<Rational> b;
    for (int i = 0; i <= n; ++i) b.push_back(random_rational(rng));
    const PowerPolynomial a = power_from_bernstein(b);
    for (int k = 0; k < 5; ++k) {
      const Rational t = random_rational(rng, 3, 5);
      CHECK(evaluate_power(a, t) == bernstein_evaluate(b, t));
    }
  }
  // (t - 1/3)(t - 1/2)^2 (t - 3) and (t - 1/2)(t + 1): gcd t - 1/2.
  auto times = [](const PowerPolynomial& p, const Rational& root) {
    PowerPolynomial r(p.size() + 1, Rational(0));
    for (std::size_t k = 0; k < p.size(); ++k) {
      r[k + 1] += p[k];
      r[k] -= root * p[k];
    }
    return r;
  };
  const PowerPolynomial p = times(times(times(times({Rational(2)}, Rational(1, 3)), Rational(1, 2)), Rational(1, 2)), Rational(3));
  const PowerPolynomial q = times(times({Rational(-5)}, Rational(1, 2)), Rational(-1));
  CHECK(polynomial_gcd(p, q) == PowerPolynomial{Rational(-1, 2), Rational(1)});
  CHECK(polynomial_gcd(p, {}) == divide(p, {Rational(2)}).first);
  const auto [quot, rem] = divide(p, q);
  CHECK(rem.size() <= 2);
  for (int k = -3; k <= 3; ++k) {
    const Rational t(k, 2);
    CHECK(evaluate_power(p, t) == evaluate_power(q, t) * evaluate_power(quot, t) + evaluate_power(rem, t));
  }
  CHECK(count_roots(p, Rational(0), Rational(1)) == 2);  // distinct: 1/3, 1/2
  CHECK(count_roots(p, Rational(1, 3), Rational(1, 2)) == 1);
  CHECK(count_roots(p, Rational(-10), Rational(10)) == 3);
  const auto first = first_root(p, Rational(0), Rational(1), Rational(1, 1000));
  REQUIRE(first);
  CHECK(first->lo <= Rational(1, 3));
  CHECK(first->hi >= Rational(1, 3));
  CHECK(first->hi - first->lo <= Rational(1, 1000));
  const auto half = first_root(p, Rational(2, 5), Rational(3, 5), Rational(1, 1000));  // hits 1/2
  REQUIRE(half);
  CHECK(half->lo == Rational(1, 2));
  CHECK(half->hi == Rational(1, 2));
  CHECK_FALSE(first_root(p, Rational(3, 5), Rational(2), Rational(1, 1000)));
  // Isolation: 1/3 and 1/2 in [0, 1] (1/2 found exactly by bisection, 1/3 by the
  // simplest-rational guess after refinement); sign of other polynomials there.
  const auto roots = isolate_roots(p, Rational(0), Rational(1));
  REQUIRE(roots.size() == 2);
  CHECK(contains(roots[0].lo, roots[0].hi, Rational(1, 3)));
  CHECK(roots[1].lo == Rational(1, 2));
  CHECK(refine_root(p, roots[0], Rational(1, 64)).lo == Rational(1, 3));
  CHECK(sign_at_root(p, roots[0], {Rational(-1, 3), Rational(1)}) == 0);
  CHECK(sign_at_root(p, roots[0], {Rational(-3, 10), Rational(1)}) == 1);
  CHECK(sign_at_root(p, roots[0], {Rational(-34, 100), Rational(1)}) == -1);
  CHECK(isolate_roots(p, Rational(-5), Rational(5)).size() == 3);
  CHECK(simplest_rational_between(Rational(3, 10), Rational(4, 10)) == Rational(1, 3));
  CHECK(simplest_rational_between(Rational(-7, 5), Rational(-6, 5)) == Rational(-4, 3));
  CHECK(simplest_rational_between(Rational(1, 2), Rational(1, 2)) == Rational(1, 2));
  CHECK(simplest_rational_between(Rational(-1, 2), Rational(1, 7)) == 0);
  CHECK(simplest_rational_between(Rational(2), Rational(7, 2)) == 2);
  // t^2 - 2: the root sqrt 2 bracketed.
  const auto sqrt2 = first_root({Rational(-2), Rational(0), Rational(1)}, Rational(0), Rational(2), Rational(1, 1 << 20));
  REQUIRE(sqrt2);
  CHECK(sqrt2->lo * sqrt2->lo < 2);
  CHECK(sqrt2->hi * sqrt2->hi > 2);
  const auto both = isolate_roots({Rational(-2), Rational(0), Rational(1)}, Rational(-2), Rational(2));
  REQUIRE(both.size() == 2);
  const RootBracket fine = refine_root({Rational(-2), Rational(0), Rational(1)}, both[1], Rational(1, 1 << 30));
  CHECK(fine.hi - fine.lo <= Rational(1, 1 << 30));
  CHECK(fine.lo * fine.lo < 2);
  CHECK(fine.hi * fine.hi > 2);
  CHECK(sign_at_root({Rational(-2), Rational(0), Rational(1)}, both[1], {Rational(-141, 100), Rational(1)}) == 1);
  CHECK(sign_at_root({Rational(-2), Rational(0), Rational(1)}, both[1], {Rational(-142, 100), Rational(1)}) == -1);
}

TEST_CASE("regularity: lines, backtracking lines, cusps, loops") {
  CHECK(regularity(BezierCurve({P(0, 0), P(3, 1)})).status == Certainty::Holds);
  CHECK(regularity(elevate(BezierCurve({P(0, 0), P(3, 1)}), 5)).status == Certainty::Holds);
  // Collinear and backtracking poles, yet x' = 3 (2 - 6t + 6t^2) > 0: regular.
  CHECK(regularity(BezierCurve({P(0, 0), P(2, 0), P(1, 0), P(3, 0)})).status == Certainty::Holds);
  // x' = 9 (1 - 2t)^2: stops at t = 1/2.
  const RegularityResult stop = regularity(BezierCurve({P(0, 0), P(3, 0), P(0, 0), P(3, 0)}));
  CHECK(stop.status == Certainty::Fails);
  CHECK(stop.t0 == Rational(1, 2));
  CHECK(stop.t1 == Rational(1, 2));
  // Real reversal of direction at irrational t = 1/2 - sqrt(7)/14: Fails, with a bracket
  // of that root of x'.
  const RegularityResult back = regularity(BezierCurve({P(0, 0), P(3, 0), P(-1, 0), P(2, 0)}));
  REQUIRE(back.status == Certainty::Fails);
  CHECK(sign_of(backtrack_speed(back.t0)) * sign_of(backtrack_speed(back.t1)) < 0);
  CHECK(back.t1 - back.t0 <= Rational(1, 65536));
  CHECK(back.t1 < Rational(1, 2));
  // (1/2 - t)^2 = 7/196 at the root: bracket it.
  CHECK((Rational(1, 2) - back.t0) * (Rational(1, 2) - back.t0) > Rational(7, 196));
  CHECK((Rational(1, 2) - back.t1) * (Rational(1, 2) - back.t1) < Rational(7, 196));
  // Cusp at t = 1/2: c' = (2t - 1) (1, t).
  const BezierCurve cusp = from_power({P(0, 0), P(-1, 0), P(Rational(1), Rational(-1, 2)), P(Rational(0), Rational(2, 3))});
  CHECK(derivative_at(cusp, Rational(1, 2)) == P(0, 0));
  const RegularityResult at_half = regularity(cusp);
  CHECK(at_half.status == Certainty::Fails);
  CHECK(at_half.t0 == Rational(1, 2));
  // Cusp at t = 1/3: c' = (3t - 1) (1, t); subdivision cannot hit 1/3, the gcd finds it.
  const BezierCurve cusp3 = from_power({P(0, 0), P(-1, 0), P(Rational(3, 2), Rational(-1, 2)), P(0, 1)});
  CHECK(derivative_at(cusp3, Rational(1, 3)) == P(0, 0));
  for (int depth : {0, 3, 12}) {
    const RegularityResult at_third = regularity(cusp3, depth);
    REQUIRE(at_third.status == Certainty::Fails);
    CHECK(at_third.t0 == Rational(1, 3));
    CHECK(at_third.t1 == Rational(1, 3));
  }
  // Depth 0 skips subdivision: the gcd alone decides regular curves too.
  CHECK(regularity(BezierCurve({P(-1, 0), P(3, 3), P(-3, 3), P(1, 0)}), 0).status == Certainty::Holds);
  // A loop is regular.
  CHECK(regularity(BezierCurve({P(-1, 0), P(3, 3), P(-3, 3), P(1, 0)})).status == Certainty::Holds);
  // A constant curve stops everywhere.
  CHECK(regularity(BezierCurve({P(1, 1), P(1, 1)})).status == Certainty::Fails);
  // Random curves: the answer is consistent with exact derivative values.
  std::mt19937 rng(31);
  int holds = 0;
  for (int n = 1; n <= 6; ++n)
    for (int rep = 0; rep < 10; ++rep) {
      const BezierCurve c = random_curve(rng, n);
      const RegularityResult r = regularity(c);
      CHECK(r.status != Certainty::Undecided);
      if (r.status == Certainty::Fails && r.t0 == r.t1) CHECK(derivative_at(c, r.t0) == P(0, 0));
      if (r.status == Certainty::Holds) {
        ++holds;
        for (int k = 0; k < 5; ++k) CHECK(derivative_at(c, random_parameter(rng)) != P(0, 0));
      }
    }
  CHECK(holds > 30);
}

TEST_CASE("regularity: out-and-back curves of degree 2..5 stop at t = 1/2, also after splitting") {
  // Poles symmetric (P_i = P_{n-i}): c(t) = c(1 - t), hence c'(1/2) = 0. The quadratics
  // [[0,0],[1,0],[0,0]] and [[0,0],[1,1],[0,0]] once reached the joint order of the
  // pipeline (halves at t = 1/2, bending_at_start) before any regularity check.
  std::mt19937 rng(47);
  std::vector<BezierCurve> curves = {BezierCurve({P(0, 0), P(1, 0), P(0, 0)}),
                                     BezierCurve({P(0, 0), P(1, 1), P(0, 0)})};
  for (int n = 2; n <= 5; ++n)
    for (int rep = 0; rep < 6; ++rep) {
      std::vector<Point2> poles(static_cast<std::size_t>(n + 1));
      for (int i = 0; i <= n / 2; ++i) poles[static_cast<std::size_t>(i)] = poles[static_cast<std::size_t>(n - i)] =
                                           P(random_rational(rng), random_rational(rng));
      if (is_constant(BezierCurve(poles))) continue;
      curves.emplace_back(poles);
    }
  for (const BezierCurve& c : curves) {
    CAPTURE(c.degree());
    CHECK(derivative_at(c, Rational(1, 2)) == P(0, 0));
    const RegularityResult r = regularity(c);
    REQUIRE(r.status == Certainty::Fails);
    CHECK(r.t0 <= Rational(1, 2));  // the first zero of c' (there may be earlier ones)
    CHECK(derivative_at(c, r.t0) == P(0, 0));
    bool thrown = false;
    try {
      require_regular(c, "in.json: curve 0 (curve_id 7)", ErrorSite{"in.json", 3, {0}, {}, {}});
    } catch (const InputError& e) {
      thrown = true;
      const std::string m = e.what();
      CHECK(m.find("in.json: curve 0 (curve_id 7) is not regular") != std::string::npos);
      CHECK(e.site().line == 3);
      CHECK(e.site().curves == std::vector<std::size_t>{0});
      REQUIRE(e.site().point);
      const Point2 at = evaluate(c, r.t0);
      CHECK((*e.site().point)[0] == at.x);
      CHECK((*e.site().point)[1] == at.y);
    }
    CHECK(thrown);
    // each half starts (or ends) with a zero derivative where the tangent is taken from
    // the next pole: the state the joint order must never see
    const auto halves = split(c, Rational(1, 2));
    CHECK(derivative_at(halves.first, Rational(1)) == P(0, 0));
    CHECK(derivative_at(halves.second, Rational(0)) == P(0, 0));
  }
  // a regular curve passes require_regular silently
  CHECK_NOTHROW(require_regular(BezierCurve({P(0, 0), P(3, 3), P(-3, 3), P(0, 0)}), "teardrop"));
}

TEST_CASE("intersection: far apart, shared end points, zero-angle joints") {
  std::mt19937 rng(41);
  for (int n = 1; n <= 5; ++n) {
    const BezierCurve a = random_curve(rng, n);
    std::vector<Point2> moved = random_curve(rng, 6 - n).poles;
    for (Point2& p : moved) p.x += 1000;
    const CurveIntersection r = intersect(a, BezierCurve(moved));
    CHECK(r.kind == IntersectionKind::Disjoint);
    CHECK(r.joints.empty());
  }
  const BezierCurve a({P(0, 0), P(1, 2), P(3, 2), P(4, 0)});
  const BezierCurve b({P(4, 0), P(5, -2), P(7, -1), P(8, 0)});
  for (const BezierCurve& x : {a, reversed(a)})
    for (const BezierCurve& y : {b, reversed(b), elevate(b, 5)}) {
      const CurveIntersection r = intersect(x, y);
      CHECK(r.kind == IntersectionKind::MeetAtSharedEndpoints);
      CHECK(r.joints == std::vector<Point2>{P(4, 0)});
    }
  // Sharp joint (small angle, 1/20 rad-ish) still separates.
  CHECK(intersect(a, BezierCurve({P(4, 0), P(5, -1), P(8, -21)})).kind ==
        IntersectionKind::MeetAtSharedEndpoints);
  // Two arcs between the same end points (a lens).
  const CurveIntersection lens = intersect(BezierCurve({P(0, 0), P(1, 1), P(2, 0)}), BezierCurve({P(0, 0), P(1, -1), P(2, 0)}));
  CHECK(lens.kind == IntersectionKind::MeetAtSharedEndpoints);
  CHECK(lens.joints.size() == 2);
  // Joint where b comes back across a: not only the joint.
  CHECK(intersect(a, BezierCurve({P(4, 0), P(0, 6), P(2, -3)})).kind == IntersectionKind::Intersect);
  // Zero angle at the joint: both leave (0, 0) along +x.
  const CurveIntersection tangent = intersect(BezierCurve({P(0, 0), P(1, 0), P(2, 1)}), BezierCurve({P(0, 0), P(1, 0), P(2, -1)}));
  CHECK(tangent.kind == IntersectionKind::Undecided);
  CHECK(tangent.tangent_at_joint);
  // A segment and a curve meeting at their ends.
  CHECK(intersect(BezierCurve({P(4, 0), P(4, -5)}), a).kind == IntersectionKind::MeetAtSharedEndpoints);
}

TEST_CASE("intersection: T-contacts") {
  std::mt19937 rng(43);
  for (int n = 2; n <= 6; ++n) {
    const BezierCurve b = random_curve(rng, n);
    const Point2 d = derivative_at(b, Rational(1, 2));
    if (d == P(0, 0)) continue;
    const Point2 x = evaluate(b, Rational(1, 2));
    // A segment from b(1/2) along the normal: touches b exactly there.
    const CurveIntersection r = intersect(BezierCurve({x, x + P(-d.y, d.x)}), b);
    REQUIRE(r.kind == IntersectionKind::Intersect);
    if (r.point) {
      CHECK(evaluate(BezierCurve({x, x + P(-d.y, d.x)}), r.where.a0) == *r.point);
      CHECK(evaluate(b, r.where.b0) == *r.point);
    }
    // At t = 1/3 halving never hits the contact; the exact end-point test finds it.
    const Point2 y = evaluate(b, Rational(1, 3));
    const Point2 e = derivative_at(b, Rational(1, 3));
    const CurveIntersection s = intersect(b, BezierCurve({y + P(-e.y, e.x), y}), 12);
    REQUIRE(s.kind == IntersectionKind::Intersect);
    if (s.point) CHECK(evaluate(b, s.where.a0) == *s.point);
  }
  // On a convex arc, the outward normal segment at b(1/3) meets b only there.
  const BezierCurve arc({P(0, 0), P(1, 2), P(2, 0)});
  const Point2 y = evaluate(arc, Rational(1, 3));
  for (const BezierCurve& stick : {BezierCurve({y + P(1, 2), y}), BezierCurve({y, y + P(1, 2)})}) {
    const CurveIntersection s = intersect(arc, stick, 12);
    REQUIRE(s.kind == IntersectionKind::Intersect);
    REQUIRE(s.point);
    CHECK(*s.point == y);
    CHECK(s.where.a0 == Rational(1, 3));
    CHECK(s.where.a1 == Rational(1, 3));
    CHECK(s.where.b0 == (stick.front() == y ? Rational(0) : Rational(1)));
  }
}

TEST_CASE("intersection: crossings at a known exact point") {
  std::mt19937 rng(47);
  std::uniform_int_distribution<int> small(1, 4);
  for (int rep = 0; rep < 12; ++rep) {
    const Rational ts = random_parameter(rng);
    // b(t) = (x(t), (t - ts)(1 + t^2)) with x increasing: crosses y = 0 exactly once.
    const Rational alpha(-small(rng)), beta(small(rng)), gamma(small(rng));
    const BezierCurve b = from_power({P(alpha, -ts), P(beta, Rational(1)), P(Rational(0), -ts), P(gamma, Rational(1))});
    CHECK(evaluate(b, ts).y == 0);
    const Rational xs = evaluate(b, ts).x;
    const BezierCurve line({P(-10, 0), P(10, 0)});
    const CurveIntersection r = intersect(line, b);
    REQUIRE(r.kind == IntersectionKind::Intersect);
    CHECK(contains(r.where.a0, r.where.a1, (xs + 10) / 20));
    CHECK(contains(r.where.b0, r.where.b1, ts));
    if (r.point) CHECK(*r.point == P(xs, Rational(0)));
    // Crossing at the middle of the line (a dyadic parameter of one curve only).
    const BezierCurve centred({P(xs - 5, Rational(0)), P(xs + 5, Rational(0))});
    const CurveIntersection m = intersect(b, centred);
    REQUIRE(m.kind == IntersectionKind::Intersect);
    CHECK(contains(m.where.a0, m.where.a1, ts));
    CHECK(contains(m.where.b0, m.where.b1, Rational(1, 2)));

    // Two cubics a(s) = (4s - 2, p(s)), b(t) = (4t - 2, p(t) - (t - ts)(1 + t^2)): they meet
    // only at s = t = ts.
    std::vector<Point2> pa{P(Rational(-2), random_rational(rng)), P(Rational(4), random_rational(rng)),
                           P(Rational(0), random_rational(rng)), P(Rational(0), random_rational(rng))};
    std::vector<Point2> pb = pa;
    pb[0].y += ts;
    pb[1].y -= 1;
    pb[2].y += ts;
    pb[3].y -= 1;
    const BezierCurve ca = from_power(pa), cb = from_power(pb);
    const CurveIntersection k = intersect(ca, cb);
    REQUIRE(k.kind == IntersectionKind::Intersect);
    CHECK(contains(k.where.a0, k.where.a1, ts));
    CHECK(contains(k.where.b0, k.where.b1, ts));
    if (k.point) CHECK(*k.point == evaluate(ca, ts));
  }
}

TEST_CASE("intersection: tangency, overlap, identical curves") {
  const BezierCurve bowl({P(0, 1), P(1, -1), P(2, 1)});  // y = (1 - 2t)^2 >= 0, touches at (1, 0)
  const CurveIntersection dyadic = intersect(bowl, BezierCurve({P(-1, 0), P(3, 0)}));
  CHECK(dyadic.kind == IntersectionKind::Intersect);
  REQUIRE(dyadic.point);
  CHECK(*dyadic.point == P(1, 0));
  // Line parameter 3/5 at the contact: the exact segment/curve test still finds it.
  const CurveIntersection other = intersect(bowl, BezierCurve({P(-2, 0), P(3, 0)}), 16);
  REQUIRE(other.kind == IntersectionKind::Intersect);
  REQUIRE(other.point);
  CHECK(*other.point == P(1, 0));
  CHECK(other.where.a0 == Rational(1, 2));
  CHECK(other.where.b0 == Rational(3, 5));
  // Tangent to the bowl at c(1/3) = (2/3, 1/9), slope 2 (x - 1) = -2/3: touches only there.
  const BezierCurve touching({P(Rational(-1, 3), Rational(1, 9) + Rational(2, 3)), P(Rational(5, 3), Rational(1, 9) - Rational(2, 3))});
  const CurveIntersection kiss = intersect(touching, bowl);
  REQUIRE(kiss.kind == IntersectionKind::Intersect);
  REQUIRE(kiss.point);
  CHECK(*kiss.point == P(Rational(2, 3), Rational(1, 9)));
  CHECK(kiss.where.a0 == Rational(1, 2));
  CHECK(kiss.where.b0 == Rational(1, 3));
  // The same tangent moved up by 1/100 misses; moved down it crosses twice.
  const BezierCurve above({touching.front() - P(Rational(0), Rational(1, 100)), touching.back() - P(Rational(0), Rational(1, 100))});
  CHECK(intersect(above, bowl).kind == IntersectionKind::Disjoint);
  const BezierCurve below({touching.front() + P(Rational(0), Rational(1, 100)), touching.back() + P(Rational(0), Rational(1, 100))});
  CHECK(intersect(below, bowl).kind == IntersectionKind::Intersect);
  // A segment leaving the bowl's start along its tangent: a zero-angle joint, decided.
  const CurveIntersection joint = intersect(BezierCurve({P(0, 1), P(Rational(1, 2), Rational(0))}), bowl);
  CHECK(joint.kind == IntersectionKind::MeetAtSharedEndpoints);
  CHECK(joint.joints == std::vector<Point2>{P(0, 1)});
  CHECK(intersect(bowl, BezierCurve({P(Rational(-2), Rational(-1, 100)), P(Rational(3), Rational(-1, 100))})).kind == IntersectionKind::Disjoint);

  std::mt19937 rng(53);
  for (int n = 2; n <= 5; ++n) {
    const BezierCurve c = random_curve(rng, n);
    for (const BezierCurve& d : {c, reversed(c), elevate(c, n + 1)}) {
      const CurveIntersection r = intersect(c, d);
      CHECK(r.kind == IntersectionKind::Intersect);
      CHECK(r.overlap);
    }
    const CurveIntersection part = intersect(c, restrict_to(c, Rational(1, 3), Rational(1, 2)), 12);
    CHECK((part.kind == IntersectionKind::Intersect || part.kind == IntersectionKind::Undecided));
  }
}

TEST_CASE("intersection of straight segments is exact") {
  const BezierCurve s({P(0, 0), P(4, 2)});
  const CurveIntersection cross = intersect(s, BezierCurve({P(0, 3), P(3, 0)}));
  REQUIRE(cross.kind == IntersectionKind::Intersect);
  REQUIRE(cross.point);
  CHECK(*cross.point == P(2, 1));
  CHECK(cross.where.a0 == Rational(1, 2));
  CHECK(cross.where.b0 == Rational(2, 3));
  CHECK(intersect(s, BezierCurve({P(4, 2), P(5, 0)})).kind == IntersectionKind::MeetAtSharedEndpoints);
  CHECK(intersect(s, BezierCurve({P(2, 1), P(5, 0)})).kind == IntersectionKind::Intersect);  // T
  CHECK(intersect(s, BezierCurve({P(2, 1), P(6, 3)})).overlap);
  CHECK(intersect(s, BezierCurve({P(1, 3), P(5, 5)})).kind == IntersectionKind::Disjoint);
}

TEST_CASE("intersection answers are consistent on random curve pairs") {
  std::mt19937 rng(59);
  std::uniform_int_distribution<int> deg(1, 4);
  int decided = 0;
  for (int rep = 0; rep < 40; ++rep) {
    const BezierCurve a = random_curve(rng, deg(rng)), b = random_curve(rng, deg(rng));
    const CurveIntersection rs[3] = {intersect(a, b, 14), intersect(b, a, 14), intersect(reversed(a), b, 14)};
    for (const CurveIntersection& r : rs) {
      if (r.kind != IntersectionKind::Undecided) ++decided;
      if (r.kind == IntersectionKind::Undecided) continue;
      for (const CurveIntersection& q : rs)
        if (q.kind != IntersectionKind::Undecided) CHECK(q.kind == r.kind);
    }
    const CurveIntersection& r = rs[0];
    if (r.kind == IntersectionKind::Intersect && r.point) {
      CHECK(evaluate(a, r.where.a0) == *r.point);
      CHECK(evaluate(b, r.where.b0) == *r.point);
    } else if (r.kind == IntersectionKind::Intersect) {
      CHECK_FALSE(boxes_disjoint(bounding_box(restrict_to(a, r.where.a0, r.where.a1).poles),
                                 bounding_box(restrict_to(b, r.where.b0, r.where.b1).poles)));
    }
    // A second curve starting where the first ends: all orders agree, and Intersect
    // results carry a valid witness.
    BezierCurve d = random_curve(rng, deg(rng) + 1);
    d.poles.front() = a.back();
    if (is_constant(d)) d.poles.back().x += 1;
    const CurveIntersection js[3] = {intersect(a, d, 14), intersect(d, a, 14), intersect(reversed(a), reversed(d), 14)};
    for (const CurveIntersection& j : js) {
      CHECK(j.kind != IntersectionKind::Disjoint);
      if (j.kind == IntersectionKind::MeetAtSharedEndpoints) CHECK(j.joints == std::vector<Point2>{a.back()});
      for (const CurveIntersection& q : js)
        if (j.kind != IntersectionKind::Undecided && q.kind != IntersectionKind::Undecided) CHECK(q.kind == j.kind);
    }
    if (js[0].kind == IntersectionKind::Intersect && js[0].point) {
      CHECK(evaluate(a, js[0].where.a0) == *js[0].point);
      CHECK(evaluate(d, js[0].where.b0) == *js[0].point);
    }
    // The two halves of a curve always meet at the split point.
    const auto [l, rr] = split(a, random_parameter(rng));
    CHECK(intersect(l, rr, 10).kind != IntersectionKind::Disjoint);
  }
  CHECK(decided > 100);
}

TEST_CASE("self-intersection: loops, simple arcs, closed curves, retracing") {
  // x = 8 (t - 1/2)(t - 1/4)(t - 3/4), y = 4 t (1 - t): double point (0, 3/4) at t = 1/4, 3/4.
  const BezierCurve loop4 = from_power({P(Rational(-3, 4), Rational(0)), P(Rational(11, 2), Rational(4)),
                                        P(-12, -4), P(8, 0)});
  CHECK(evaluate(loop4, Rational(1, 4)) == evaluate(loop4, Rational(3, 4)));
  const SelfIntersection s4 = self_intersection(loop4);
  REQUIRE(s4.kind == SelfIntersectionKind::Intersect);
  REQUIRE(s4.point);
  CHECK(*s4.point == P(Rational(0), Rational(3, 4)));
  CHECK(s4.where.a0 == Rational(1, 4));
  CHECK(s4.where.b0 == Rational(3, 4));
  // x = 9 (t - 1/2)(t - 1/3)(t - 2/3), y = t (1 - t): double point at t = 1/3, 2/3.
  const BezierCurve loop3 = from_power({P(-1, 0), P(Rational(13, 2), Rational(1)), P(Rational(-27, 2), Rational(-1)),
                                        P(9, 0)});
  CHECK(evaluate(loop3, Rational(1, 3)) == evaluate(loop3, Rational(2, 3)));
  const SelfIntersection s3 = self_intersection(loop3);
  REQUIRE(s3.kind == SelfIntersectionKind::Intersect);
  CHECK(contains(s3.where.a0, s3.where.a1, Rational(1, 3)));
  CHECK(contains(s3.where.b0, s3.where.b1, Rational(2, 3)));
  CHECK(self_intersection(BezierCurve({P(-1, 0), P(3, 3), P(-3, 3), P(1, 0)})).kind == SelfIntersectionKind::Intersect);

  CHECK(self_intersection(BezierCurve({P(0, 0), P(1, 0), P(1, 1)})).kind == SelfIntersectionKind::Simple);
  CHECK(self_intersection(BezierCurve({P(0, 0), P(4, 0), P(4, 2), P(0, 2)})).kind == SelfIntersectionKind::Simple);
  CHECK(self_intersection(BezierCurve({P(0, 0), P(2, 0)})).kind == SelfIntersectionKind::Simple);
  const SelfIntersection closed = self_intersection(BezierCurve({P(0, 0), P(4, 0), P(4, 4), P(0, 4), P(0, 0)}));
  CHECK(closed.kind == SelfIntersectionKind::Simple);
  CHECK(closed.closed);
  // Runs out and back along a line.
  const SelfIntersection retrace = self_intersection(BezierCurve({P(0, 0), P(2, 0), P(0, 0)}));
  CHECK(retrace.kind == SelfIntersectionKind::Intersect);
  CHECK(retrace.overlap);
  CHECK(self_intersection(BezierCurve({P(0, 0), P(3, 0), P(1, 0)}), 10).kind != SelfIntersectionKind::Simple);
}

TEST_CASE("exact segment/curve intersection agrees with the subdivision method") {
  std::mt19937 rng(61);
  std::uniform_int_distribution<int> deg(2, 5);
  int intersecting = 0, compared = 0;
  for (int rep = 0; rep < 60; ++rep) {
    const BezierCurve c = random_curve(rng, deg(rng));
    const Point2 p(random_rational(rng), random_rational(rng));
    Point2 q(random_rational(rng), random_rational(rng));
    if (q == p) q.x += 1;
    const auto exact = intersect_segment_curve(p, q, c);
    REQUIRE(exact);
    CHECK(exact->kind != IntersectionKind::Undecided);
    if (exact->kind == IntersectionKind::Intersect) {
      ++intersecting;
      if (exact->point) {
        CHECK(evaluate(c, exact->where.b0) == *exact->point);
        CHECK(p + exact->where.a0 * (q - p) == *exact->point);
      } else {  // an irrational root: the curve crosses the line inside its bracket
        const Rational f0 = cross(q - p, evaluate(c, exact->where.b0) - p);
        const Rational f1 = cross(q - p, evaluate(c, exact->where.b1) - p);
        CHECK(sign_of(f0) * sign_of(f1) <= 0);
      }
    }
    // The same point set with a non-linear parameterisation goes through subdivision.
    const BezierCurve bent({p, p + (q - p) / Rational(4), q});
    const CurveIntersection general = intersect(bent, c, 20);
    if (general.kind != IntersectionKind::Undecided) {
      ++compared;
      CHECK(general.kind == exact->kind);
    }
  }
  CHECK(intersecting > 10);
  CHECK(compared > 40);
  // A curve on the segment's line is left to the general method.
  CHECK_FALSE(intersect_segment_curve(P(0, 0), P(1, 0), BezierCurve({P(2, 0), P(5, 0), P(3, 0)})));
}

TEST_CASE("ray crossings: transversal ones counted, end points, tangents and overlaps degenerate") {
  const Point2 right(1, 0);
  const BezierCurve vertical(std::vector<Point2>{Point2(0, -1), Point2(0, 1)});
  CHECK(ray_crossings(Point2(-1, 0), right, vertical) == 1);
  CHECK(ray_crossings(Point2(-1, 0), Point2(-1, 0), vertical) == 0);  // behind
  CHECK(ray_crossings(Point2(1, 0), right, vertical) == 0);
  CHECK(ray_crossings(Point2(-1, 1), right, vertical) == std::nullopt);    // through the end (0, 1)
  CHECK(ray_crossings(Point2(0, 0), right, vertical) == std::nullopt);     // p on the curve
  const BezierCurve horizontal(std::vector<Point2>{Point2(2, 0), Point2(3, 0)});
  CHECK(ray_crossings(Point2(0, 0), right, horizontal) == std::nullopt);   // along the ray
  CHECK(ray_crossings(Point2(0, 1), right, horizontal) == 0);
  // the parabola y = (1 - 2t)^2, x = 2t - 1 touches y = 0 at (0, 0)
  const BezierCurve parabola(std::vector<Point2>{Point2(-1, 1), Point2(0, -1), Point2(1, 1)});
  CHECK(ray_crossings(Point2(-2, 0), right, parabola) == std::nullopt);
  CHECK(ray_crossings(Point2(-2, Rational(1, 10)), right, parabola) == 2);  // irrational crossings
  CHECK(ray_crossings(Point2(0, Rational(1, 10)), right, parabola) == 1);
  CHECK(ray_crossings(Point2(0, Rational(1, 10)), Point2(0, 1), parabola) == 0);  // inside, up: misses
  // elevation changes nothing
  CHECK(ray_crossings(Point2(-2, Rational(1, 10)), right, elevate(parabola, 5)) == 2);
  // a cubic inflection tangent (y = x^3 shape): a triple root is degenerate too
  const BezierCurve cubic(std::vector<Point2>{Point2(-3, -1), Point2(-1, 1), Point2(1, -1), Point2(3, 1)});
  CHECK(ray_crossings(Point2(-5, 0), right, cubic) == std::nullopt);
  CHECK(ray_crossings(Point2(-5, Rational(1, 100)), right, cubic) == 1);
}

TEST_CASE("x dy integral: Green's theorem gives the exact enclosed area") {
  auto seg = [](int x0, int y0, int x1, int y1) {
    return BezierCurve(std::vector<Point2>{Point2(x0, y0), Point2(x1, y1)});
  };
  Rational square = 0;
  for (const BezierCurve& c : {seg(0, 0, 1, 0), seg(1, 0, 1, 1), seg(1, 1, 0, 1), seg(0, 1, 0, 0)})
    square += x_dy_integral(c);
  CHECK(square == 1);
  // between y = x^2 (as x = 2t - 1, y = (1 - 2t)^2) and y = 1: 4/3, CCW
  const BezierCurve parabola(std::vector<Point2>{Point2(-1, 1), Point2(0, -1), Point2(1, 1)});
  CHECK(x_dy_integral(parabola) + x_dy_integral(seg(1, 1, -1, 1)) == Rational(4, 3));
  CHECK(x_dy_integral(elevate(parabola, 6)) == x_dy_integral(parabola));
  CHECK(x_dy_integral(reversed(parabola)) == -x_dy_integral(parabola));
  std::mt19937 rng(7);
  for (int k = 0; k < 20; ++k) {  // additive under splitting
    std::vector<Point2> poles;
    for (int i = 0; i <= 1 + k % 5; ++i) poles.emplace_back(random_rational(rng), random_rational(rng));
    const BezierCurve c(poles);
    const Rational t = random_parameter(rng);
    auto [a, b] = split(c, t);
    CHECK(x_dy_integral(a) + x_dy_integral(b) == x_dy_integral(c));
  }
}

TEST_CASE("tangent joints: bending order and a certified neighbourhood where the curves meet only there") {
  // y = k x^2 as the quadratic with poles (0,0), (1,0), (2, 4k): x = 2t, y = 4k t^2, so in
  // the frame u = (1, 0) K = 4k / 2^2 = k
  auto parabola = [](const Rational& k) {
    return BezierCurve(std::vector<Point2>{Point2(0, 0), Point2(1, 0), Point2(2, 4 * k)});
  };
  const Point2 u(1, 0);
  CHECK(bending_at_start(parabola(Rational(3, 2)), u) == Rational(3, 2));
  CHECK(bending_at_start(elevate(parabola(Rational(-1, 3)), 5), u) == Rational(-1, 3));
  CHECK(bending_at_start(parabola(Rational(1)), Point2(7, 0)) == Rational(1, 7));  // K scales with 1/|u|
  CHECK_THROWS(bending_at_start(parabola(1), Point2(0, 1)));                   // not along u
  std::mt19937 rng(11);
  int separated = 0;
  for (int trial = 0; trial < 30; ++trial) {
    // two random cubics leaving (0, 0) along +x
    auto random_tangent_cubic = [&]() {
      std::uniform_int_distribution<int> len(1, 6);
      return BezierCurve(std::vector<Point2>{Point2(0, 0), Point2(Rational(len(rng), 3), 0),
                                             Point2(random_rational(rng, 6), random_rational(rng, 6)),
                                             Point2(random_rational(rng, 6), random_rational(rng, 6))});
    };
    const BezierCurve a = random_tangent_cubic(), b = random_tangent_cubic();
    const auto sep = separate_at_tangent_start(a, b);
    if (bending_at_start(a, u) == bending_at_start(b, u)) {
      CHECK_FALSE(sep.has_value());
      continue;
    }
    REQUIRE(sep.has_value());
    ++separated;
    CHECK(sep->ha <= Rational(1, 4));
    // what the certificate rests on: Y / X^2 over a's piece and over b's piece keep apart,
    // in the order of K (a common point (X, Y) would give equal values)
    const int order = bending_at_start(a, u).compare(bending_at_start(b, u));
    auto g = [](const BezierCurve& c, const Rational& t) {
      const Point2 p = evaluate(c, t);
      return p.y / (p.x * p.x);
    };
    for (int i = 1; i <= 8; ++i)
      for (int k = 1; k <= 8; ++k) {
        const Rational ga = g(a, sep->ha * Rational(i, 8)), gb = g(b, sep->hb * Rational(k, 8));
        CHECK(ga.compare(gb) == order);
      }
  }
  CHECK(separated > 20);
  // equal bending: no certificate
  CHECK_FALSE(separate_at_tangent_start(parabola(1), elevate(parabola(1), 3)).has_value());
}

TEST_CASE("point on curve: exact, also at end points and non-dyadic parameters") {
  const BezierCurve parabola(std::vector<Point2>{Point2(-1, 1), Point2(0, -1), Point2(1, 1)});
  CHECK(point_on_curve(Point2(0, 0), parabola));
  CHECK(point_on_curve(Point2(-1, 1), parabola));                       // an end point
  CHECK(point_on_curve(Point2(Rational(1, 3), Rational(1, 9)), parabola));  // t = 2/3
  CHECK_FALSE(point_on_curve(Point2(Rational(1, 3), Rational(1, 8)), parabola));
  CHECK_FALSE(point_on_curve(Point2(2, 4), parabola));                  // on y = x^2, beyond t = 1
  CHECK(point_on_curve(Point2(Rational(1, 3), Rational(1, 9)), elevate(parabola, 5)));
}

TEST_CASE("curve_in_box: enclosures of the parameters inside a box, proven, tight, or undecided") {
  const Rational e = Rational(1, 1024) * Rational(1, 1024) * Rational(1, 1024) * Rational(1, 1024);  // 2^-40
  const auto around = [&](const Point2& p) { return BoundingBox{{p.x - e, p.y - e}, {p.x + e, p.y + e}}; };
  // A cubic (elevated segment) through a box around c(1/3), a non-dyadic parameter.
  const BezierCurve line = elevate(BezierCurve({P(0, 0), P(3, 1)}), 3);
  CurveInBox r = curve_in_box(line, around(evaluate(line, Rational(1, 3))), 80);
  REQUIRE(r.answer == Certainty::Holds);
  REQUIRE(r.parameters.size() == 1);
  CHECK(r.parameters[0].contains(Rational(1, 3)));
  CHECK(r.parameters[0].hi - r.parameters[0].lo < 16 * e);  // tight, not all of [0, 1]
  // Every parameter mapping into the box lies in the enclosure: the box's preimage on this
  // line is [1/3 - e/3, 1/3 + e/3] (x is the binding coordinate).
  CHECK(r.parameters[0].lo <= Rational(1, 3) - e / 3);
  CHECK(r.parameters[0].hi >= Rational(1, 3) + e / 3);
  // At an end point the enclosure is tight too.
  r = curve_in_box(line, around(P(0, 0)), 80);
  REQUIRE(r.answer == Certainty::Holds);
  CHECK(r.parameters[0].lo == 0);
  CHECK(r.parameters[0].hi < 16 * e);
  // Off the curve by 2e: proven empty.
  CHECK(curve_in_box(line, around(evaluate(line, Rational(1, 3)) + Point2(0, 3 * e)), 80).answer ==
        Certainty::Fails);
  // A U-shaped cubic with both ends in one box: two components, sorted.
  const BezierCurve u({P(0, 0), P(0, 4), P(1, 4), P(1, 0)});
  r = curve_in_box(u, BoundingBox{P(0, 0), P(1, Rational(1, 100))}, 80);
  REQUIRE(r.answer == Certainty::Holds);
  REQUIRE(r.parameters.size() == 2);
  CHECK(r.parameters[0].lo == 0);
  CHECK(r.parameters[1].hi == 1);
  CHECK(r.parameters[0].hi < r.parameters[1].lo);
  // A box touching the line x + y = 1 only at its corner (1/3, 2/3): no dyadic parameter
  // maps into it and no piece crosses it, so the depth limit decides nothing.
  const BezierCurve diag({P(0, 1), P(1, 0)});
  CHECK(curve_in_box(diag, BoundingBox{P(Rational(1, 3), Rational(2, 3)), P(1, 1)}, 30).answer == Certainty::Undecided);
}
