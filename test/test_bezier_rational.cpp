// Rational Bézier curves and triangles (homogeneous form): known answers on exact circles
// (every point at rational t on x^2 + y^2 = r^2), subdivision, elevation and Möbius
// reweighting keeping the curve, the derivative numerator of degree 2n - 2, regularity, the
// convex-hull property, and the rational det J / quality quotients.
#include "certmesh/bezier/bernstein.hpp"
#include "certmesh/bezier/control_hull.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/rational_curve.hpp"
#include "certmesh/bezier/rational_jacobian.hpp"
#include "certmesh/bezier/tangent_joint.hpp"
#include "certmesh/bezier/triangle_subdivision.hpp"
#include "certmesh/bezier/curve_intersection.hpp"
#include "certmesh/bezier/weighted_curve.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/quality/rational_certificate.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/predicates.hpp"
#include "test_util.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <vector>

using namespace certmesh;

namespace {

RationalBezierCurve quarter_circle() {
  return RationalBezierCurve({{1, 0}, {1, 1}, {0, 1}}, {Rational(1), Rational(1), Rational(2)});
}

bool on_unit_circle(const Point2& p) { return p.x * p.x + p.y * p.y == 1; }

std::vector<Rational> sample_parameters() {
  std::vector<Rational> ts;
  for (int q : {7, 16, 17})
    for (int k = 0; k <= q; ++k) ts.emplace_back(k, q);
  return ts;
}

Rational random_rational(std::mt19937& rng, int lo, int hi, int max_den = 8) {
  std::uniform_int_distribution<int> num(lo, hi), den(1, max_den);
  return Rational(num(rng), den(rng));
}

// Degree n, poles in [-9, 9]^2 and weights in [1/8, 9], both with denominators up to 8.
RationalBezierTriangle random_rational_triangle(std::mt19937& rng, int n) {
  RationalBezierTriangle t{{n, {}}, {n, {}}};
  for (std::size_t g = 0; g < triangle_net_size(n); ++g) {
    t.poles.net.emplace_back(random_rational(rng, -9, 9), random_rational(rng, -9, 9));
    t.weights.net.push_back(random_rational(rng, 1, 9));
  }
  return t;
}

RationalBezierCurve random_rational_curve(std::mt19937& rng, int degree) {
  RationalBezierCurve c;
  for (int i = 0; i <= degree; ++i) {
    c.poles.emplace_back(random_rational(rng, -20, 20), random_rational(rng, -20, 20));
    c.weights.push_back(random_rational(rng, 1, 12));
  }
  return c;
}

Rational random_parameter(std::mt19937& rng) {
  std::uniform_int_distribution<int> den(2, 17);
  const int q = den(rng);
  std::uniform_int_distribution<int> num(1, q - 1);
  return Rational(num(rng), q);
}

// p lies in the closed convex polygon `hull` (counter-clockwise, as convex_hull returns it).
bool in_hull(const Point2& p, const std::vector<Point2>& hull) {
  if (hull.size() == 1) return p == hull[0];
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Point2& a = hull[i];
    const Point2& b = hull[(i + 1) % hull.size()];
    if (orient2d(a, b, p) < 0) return false;
    if (hull.size() == 2 && orient2d(a, b, p) != 0) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("rational curve: the quarter circle (1,0),(1,1),(0,1) with weights (1,1,2) is exact") {
  const RationalBezierCurve c = quarter_circle();
  CHECK(evaluate(c, Rational(0)) == Point2(1, 0));
  CHECK(evaluate(c, Rational(1)) == Point2(0, 1));
  CHECK(evaluate(c, Rational(1, 2)) == Point2(Rational(3, 5), Rational(4, 5)));
  for (const Rational& t : sample_parameters()) {
    const Point2 p = evaluate(c, t);
    CHECK(on_unit_circle(p));
    CHECK(sign_of(p.x) >= 0);
    CHECK(sign_of(p.y) >= 0);
    // The tangent of a circle is perpendicular to the radius.
    CHECK(dot(derivative_at(c, t), p) == 0);
  }
  // The conic invariant w1^2 / (w0 w2) = cos^2(45 deg) = 1/2.
  CHECK(c.weights[1] * c.weights[1] / (c.weights[0] * c.weights[2]) == Rational(1, 2));
}

TEST_CASE("rational curve: subdivided halves stay on the circle and evaluate like the whole") {
  const RationalBezierCurve c = quarter_circle();
  for (const Rational& t : {Rational(1, 2), Rational(1, 3), Rational(5, 7)}) {
    const auto [left, right] = split(c, t);
    CHECK(left.poles.front() == c.poles.front());
    CHECK(left.poles.back() == evaluate(c, t));
    CHECK(right.poles.front() == evaluate(c, t));
    CHECK(right.poles.back() == c.poles.back());
    for (const Rational& s : sample_parameters()) {
      CHECK(on_unit_circle(evaluate(left, s)));
      CHECK(on_unit_circle(evaluate(right, s)));
      CHECK(evaluate(left, s) == evaluate(c, s * t));
      CHECK(evaluate(right, s) == evaluate(c, t + s * (Rational(1) - t)));
    }
    // Still a circular arc: the conic invariant of each half is cos^2 of half its angle,
    // and both halves' invariants are consistent with the whole (not 0, not >= 1).
    for (const auto* half : {&left, &right}) {
      const Rational k = half->weights[1] * half->weights[1] / (half->weights[0] * half->weights[2]);
      CHECK(k > Rational(1, 2));
      CHECK(k < 1);
    }
  }
  CHECK_THROWS_AS(split(c, Rational(0)), InputError);
  CHECK_THROWS_AS(split(c, Rational(1)), InputError);
}

TEST_CASE("rational curve: Möbius reweighting keeps the point set, the end points and the invariant") {
  const RationalBezierCurve c = quarter_circle();
  for (const Rational& rho : {Rational(3), Rational(1, 5), Rational(7, 2)}) {
    const RationalBezierCurve r = reweighted(c, rho);
    CHECK(r.poles == c.poles);
    CHECK(r.weights[1] * r.weights[1] / (r.weights[0] * r.weights[2]) == Rational(1, 2));
    for (const Rational& s : sample_parameters()) {
      const Rational t = rho * s / ((Rational(1) - s) + rho * s);
      CHECK(evaluate(r, s) == evaluate(c, t));
      CHECK(on_unit_circle(evaluate(r, s)));
    }
  }
  // (1, 1/sqrt2, 1) is the symmetric form; rho = 1/sqrt2 is irrational, but rho = 1/2 gives
  // weights (1, 1/2, 1/2): the same circle.
  const RationalBezierCurve half = reweighted(c, Rational(1, 2));
  CHECK(half.weights == std::vector<Rational>{Rational(1), Rational(1, 2), Rational(1, 2)});
  CHECK_THROWS_AS(reweighted(c, Rational(0)), InputError);
}

TEST_CASE("rational curve: degree elevation keeps every point") {
  std::mt19937 rng(1601);
  for (int degree = 1; degree <= 5; ++degree)
    for (int trial = 0; trial < 4; ++trial) {
      const RationalBezierCurve c = random_rational_curve(rng, degree);
      const RationalBezierCurve e = elevate(c, degree + 2);
      CHECK(e.degree() == degree + 2);
      for (int k = 0; k < 5; ++k) {
        const Rational t = random_parameter(rng);
        CHECK(evaluate(e, t) == evaluate(c, t));
      }
    }
  const RationalBezierCurve e = elevate(quarter_circle(), 5);
  for (const Rational& t : sample_parameters()) CHECK(on_unit_circle(evaluate(e, t)));
  CHECK_THROWS_AS(elevate(quarter_circle(), 1), InputError);
}

TEST_CASE("rational curve: the derivative numerator has degree 2n-2 and is the quotient rule's") {
  // Hand-derived for the quarter circle: N = (0,2), (-2,2), (-4,0).
  CHECK(derivative_numerator(quarter_circle()) == std::vector<Point2>{{0, 2}, {-2, 2}, {-4, 0}});
  CHECK(derivative_at(quarter_circle(), Rational(1)) == Point2(-1, 0));
  // n = 1: N_0 = w0 w1 (p1 - p0).
  const RationalBezierCurve line({{0, 0}, {4, 2}}, {Rational(1, 2), Rational(3)});
  CHECK(derivative_numerator(line) == std::vector<Point2>{Point2(6, 3)});
  std::mt19937 rng(1602);
  for (int degree = 1; degree <= 6; ++degree)
    for (int trial = 0; trial < 4; ++trial) {
      const RationalBezierCurve c = random_rational_curve(rng, degree);
      CHECK(derivative_numerator(c).size() == static_cast<std::size_t>(2 * degree - 1));
      const std::vector<HomogeneousPoint> h = homogeneous_poles(c);
      const std::vector<HomogeneousPoint> dh = bernstein_derivative(h);
      for (int k = 0; k < 4; ++k) {
        const Rational t = random_parameter(rng);
        const HomogeneousPoint p = bernstein_evaluate(h, t);
        const HomogeneousPoint d = bernstein_evaluate(dh, t);
        const Point2 quotient_rule((d.x * p.w - p.x * d.w) / (p.w * p.w), (d.y * p.w - p.y * d.w) / (p.w * p.w));
        CHECK(derivative_at(c, t) == quotient_rule);
      }
    }
}

TEST_CASE("rational curve: regularity") {
  CHECK(regularity(quarter_circle()).status == Certainty::Holds);
  CHECK_NOTHROW(require_regular(quarter_circle(), "quarter"));
  // All poles equal: the numerator is zero.
  const RationalBezierCurve point({{2, 3}, {2, 3}, {2, 3}}, {Rational(1), Rational(5), Rational(2)});
  CHECK(regularity(point).status == Certainty::Fails);
  // Out and back along a line, symmetric weights: c'(1/2) = 0 exactly.
  const RationalBezierCurve back({{0, 0}, {1, 0}, {0, 0}}, {Rational(1), Rational(2), Rational(1)});
  const RegularityResult r = regularity(back);
  CHECK(r.status == Certainty::Fails);
  CHECK(r.t0 == Rational(1, 2));
  CHECK(r.t1 == Rational(1, 2));
  CHECK_THROWS_WITH_AS(require_regular(back, "curve 4"), doctest::Contains("curve 4 is not regular"), InputError);
  // Unsymmetric weights move the turning point off the dyadics: decided exactly anyway.
  const RationalBezierCurve back3({{0, 0}, {1, 0}, {0, 0}}, {Rational(1), Rational(2), Rational(3)});
  CHECK(regularity(back3).status == Certainty::Fails);
  // The polynomial curves are the rational ones with weights 1.
  const BezierCurve cubic({{0, 0}, {1, 2}, {3, 2}, {4, 0}});
  CHECK(regularity(with_unit_weights(cubic)).status == regularity(cubic).status);
}

TEST_CASE("rational curve: convex-hull property on random curves") {
  std::mt19937 rng(1603);
  for (int degree = 1; degree <= 5; ++degree)
    for (int trial = 0; trial < 5; ++trial) {
      const RationalBezierCurve c = random_rational_curve(rng, degree);
      const std::vector<Point2> hull = convex_hull(c.poles);
      for (int k = 0; k < 6; ++k) CHECK(in_hull(evaluate(c, random_parameter(rng)), hull));
      const auto [left, right] = split(c, random_parameter(rng));
      // The halves' poles are projections of convex combinations of homogeneous poles with
      // positive weights: convex combinations of the poles.
      for (const Point2& p : left.poles) CHECK(in_hull(p, hull));
      for (const Point2& p : right.poles) CHECK(in_hull(p, hull));
    }
}

// same_rational_curve: one point curve up to a Möbius reparametrisation, any degrees.
TEST_CASE("rational curve: the same curve up to Möbius maps, elevation and scale, nothing else") {
  const RationalBezierCurve q = quarter_circle();
  CHECK(same_rational_curve(q, q));
  CHECK(same_rational_curve(q, elevate(q, 4)));
  CHECK(same_rational_curve(elevate(reweighted(q, Rational(3)), 3), q));
  RationalBezierCurve scaled = q;
  for (Rational& w : scaled.weights) w *= 7;
  CHECK(same_rational_curve(q, scaled));
  // another conic through the same poles (w1^2 / (w0 w2) = 1/3), the reversed arc, a piece
  CHECK_FALSE(same_rational_curve(q, RationalBezierCurve(q.poles, {Rational(1), Rational(1), Rational(3)})));
  CHECK_FALSE(same_rational_curve(q, restrict_to(q, Rational(1), Rational(0))));
  CHECK_FALSE(same_rational_curve(q, restrict_to(q, Rational(0), Rational(1, 2))));
  // A straight side from (0,1) (weight 2) to (0,0) (weight 1): the projective line of those
  // end weights (its middle homogeneous point the average: (0, 2/3), weight 3/2) is the
  // segment's linear parametrisation reparametrised (rho = 1/2); the same points with the
  // middle pole at (0, 1/2) trace the segment too, but not by a Möbius map.
  const RationalBezierCurve line = with_unit_weights(BezierCurve({{0, 1}, {0, 0}}));
  const RationalBezierCurve projective({{0, 1}, {0, Rational(2, 3)}, {0, 0}}, {Rational(2), Rational(3, 2), Rational(1)});
  const RationalBezierCurve other({{0, 1}, {0, Rational(1, 2)}, {0, 0}}, {Rational(2), Rational(3, 2), Rational(1)});
  CHECK(same_rational_curve(line, projective));
  CHECK(same_rational_curve(projective, elevate(line, 3)));
  CHECK_FALSE(same_rational_curve(line, other));
  // a polynomial cubic and its elevation (all weights 1)
  const RationalBezierCurve cubic = with_unit_weights(BezierCurve({{0, 0}, {1, 2}, {3, -1}, {4, 0}}));
  CHECK(same_rational_curve(cubic, elevate(cubic, 5)));
  CHECK_FALSE(same_rational_curve(cubic, with_unit_weights(BezierCurve({{0, 0}, {1, 2}, {3, -2}, {4, 0}}))));
}

TEST_CASE("rational curve: bad weights are refused by name") {
  CHECK_THROWS_WITH_AS(require_rational_curve(RationalBezierCurve({{0, 0}, {1, 1}}, {Rational(1), Rational(0)}), "curve 2"),
                       doctest::Contains("curve 2: weight 1 is 0"), InputError);
  CHECK_THROWS_WITH_AS(require_rational_curve(RationalBezierCurve({{0, 0}, {1, 1}}, {Rational(1)}), "curve 2"),
                       doctest::Contains("2 poles but 1 weights"), InputError);
  CHECK_THROWS_AS(evaluate(RationalBezierCurve({{0, 0}, {1, 1}}, {Rational(1), Rational(-1)}), Rational(1, 2)),
                  InputError);
}

namespace {

Rational pow(const Rational& x, int e) {
  Rational r(1);
  for (int i = 0; i < e; ++i) r *= x;
  return r;
}

// The quarter disc: v0 = (1,0), v1 = (0,1), v2 = (0,0); edge 0 the quarter circle (weights
// 1, 1, 2), edges 1 and 2 straight (middle weights 1).
RationalBezierTriangle quarter_disc() {
  RationalBezierTriangle t;
  t.poles = {2, {{1, 0}, {1, 1}, {Rational(1, 2), 0}, {0, 1}, {0, Rational(1, 2)}, {0, 0}}};
  t.weights = {2, {Rational(1), Rational(1), Rational(1), Rational(2), Rational(1), Rational(1)}};
  return t;
}

using certmesh::test::sample_barycentrics;

// det J and Q of F = X / w at u, by the quotient rule on the homogeneous derivatives
// (independent of rational_jacobian's Euler form): reference map of bezier/jacobian.hpp,
// d/du = d/du0 - d/du2, d/dv = d/du1 - d/du2.
struct PointJacobian {
  Rational det, q;
};
PointJacobian jacobian_at(const RationalBezierTriangle& t, const Bary& u) {
  const BernsteinTriangle<HomogeneousPoint> h = homogeneous_net(t);
  const int n = t.degree();
  // The partial derivatives along u_l at u: n times the degree-(n-1) net h_(ijk+e_l) at u.
  std::array<HomogeneousPoint, 3> d;
  BernsteinTriangle<HomogeneousPoint> top = h;
  for (int s = 0; s + 1 < n; ++s) top = de_casteljau_step(top, u);  // degree 1: the last level
  for (int l = 0; l < 3; ++l) d[static_cast<std::size_t>(l)] = Rational(n) * top.net[triangle_corner_index(1, l)];
  const HomogeneousPoint p = evaluate(h, u);
  const HomogeneousPoint pu = d[0] - d[2], pv = d[1] - d[2];
  const Rational w2 = p.w * p.w;
  const Point2 fu((pu.x * p.w - p.x * pu.w) / w2, (pu.y * p.w - p.y * pu.w) / w2);
  const Point2 fv((pv.x * p.w - p.x * pv.w) / w2, (pv.y * p.w - p.y * pv.w) / w2);
  return {cross(fu, fv), dot(fu, fu) - dot(fu, fv) + dot(fv, fv)};
}

}  // namespace

TEST_CASE("rational triangle: evaluation, elevation, sub-triangles and edges") {
  const RationalBezierTriangle t = quarter_disc();
  const RationalBezierCurve arc = edge_curve(t, 0);
  CHECK(arc == quarter_circle());
  for (const Bary& u : sample_barycentrics(6)) {
    const Point2 p = evaluate(t, u);
    CHECK(p.x * p.x + p.y * p.y <= 1);
    CHECK(sign_of(p.x) >= 0);
    CHECK(sign_of(p.y) >= 0);
    if (sign_of(u[2]) == 0) CHECK(p.x * p.x + p.y * p.y == 1);  // edge 0: on the circle
    CHECK(evaluate(elevate_to(t, 4), u) == p);
  }
  const std::array<Bary, 3> corners{Bary{Rational(1, 2), Rational(1, 2), Rational(0)},
                                    Bary{Rational(0), Rational(1), Rational(0)},
                                    Bary{Rational(1, 4), Rational(1, 4), Rational(1, 2)}};
  const RationalBezierTriangle sub = subtriangle(t, corners);
  for (const Bary& s : sample_barycentrics(4)) {
    Bary u{Rational(0), Rational(0), Rational(0)};
    for (int l = 0; l < 3; ++l)
      for (int c = 0; c < 3; ++c) u[static_cast<std::size_t>(c)] += s[static_cast<std::size_t>(l)] * corners[static_cast<std::size_t>(l)][static_cast<std::size_t>(c)];
    CHECK(evaluate(sub, s) == evaluate(t, u));
  }
  // The sub-triangle's edge 0 is part of the quarter circle.
  for (const Rational& r : sample_parameters()) {
    const Point2 p = evaluate(edge_curve(sub, 0), r);
    CHECK(p.x * p.x + p.y * p.y == 1);
  }
}

TEST_CASE("rational det J: D = n^2 det[H0, H1, H2] has degree 3n-3; a Möbius-reweighted linear triangle") {
  // Linear triangle p0, p1, p2 elevated to degree n with weights a^i b^j c^k: the map is the
  // projective map (a u0 p0 + b u1 p1 + c u2 p2) / L, L = a u0 + b u1 + c u2, so
  // det J = a b c 2A / L^3 and, with w = L^n, D = a b c 2A L^(3n-3): coefficients
  // a b c 2A a^i b^j c^k in degree 3n - 3.
  const Point2 p0(0, 0), p1(3, 1), p2(1, 2);
  const Rational area2 = cross(p1 - p0, p2 - p0);
  const Rational a(2), b(1, 3), c(5, 4);
  for (int n = 1; n <= 4; ++n) {
    RationalBezierTriangle t{linear_triangle(p0, p1, p2, n), {n, {}}};
    for (int i = n; i >= 0; --i)
      for (int j = n - i; j >= 0; --j) t.weights.net.push_back(pow(a, i) * pow(b, j) * pow(c, n - i - j));
    const RationalJacobianPolynomials jp = rational_jacobian_polynomials(t);
    REQUIRE(jp.det.degree == 3 * n - 3);
    const int d = 3 * n - 3;
    for (int i = d; i >= 0; --i)
      for (int j = d - i; j >= 0; --j) CHECK(jp.det.at(i, j, d - i - j) == a * b * c * area2 * pow(a, i) * pow(b, j) * pow(c, d - i - j));
    CHECK(jp.weight_cube.degree == 3 * n);
    CHECK(jp.q.degree == 4 * n - 2);
    CHECK(jp.weight_det.degree == 4 * n - 3);
    for (const Bary& u : sample_barycentrics(3)) {
      const Rational L = a * u[0] + b * u[1] + c * u[2];
      CHECK(jacobian_at(t, u).det == a * b * c * area2 / (L * L * L));
      CHECK(evaluate(t, u) == (a * u[0] * p0 + b * u[1] * p1 + c * u[2] * p2) / L);
    }
  }
}

TEST_CASE("rational det J: the quarter-disc triangle against its hand-derived polynomial") {
  // det[[X,Y,w],[X_u,Y_u,w_u],[X_v,Y_v,w_v]] expanded by hand (u = u0, v = u1):
  //   D = 1 + u + 3v + v^2 + u v^2 - v^3   (total degree 3 = 3n - 3, not 3n - 2 = 4),
  // in the degree-3 Bernstein basis (storage order of triangle.hpp):
  const std::vector<Rational> expected{Rational(2), Rational(8, 3), Rational(5, 3), Rational(4), Rational(7, 3),
                                       Rational(4, 3), Rational(4), Rational(10, 3), Rational(2), Rational(1)};
  const RationalBezierTriangle t = quarter_disc();
  const RationalJacobianPolynomials jp = rational_jacobian_polynomials(t);
  REQUIRE(jp.det.degree == 3);
  CHECK(jp.det.net == expected);
  for (const Bary& u : sample_barycentrics(5)) {
    const Rational uu = u[0], vv = u[1];
    CHECK(evaluate(jp.det, u) == 1 + uu + 3 * vv + vv * vv + uu * vv * vv - vv * vv * vv);
    const Rational w = evaluate(t.weights, u);
    const PointJacobian pj = jacobian_at(t, u);
    CHECK(pj.det == evaluate(jp.det, u) / (w * w * w));
    CHECK(evaluate(jp.weight_cube, u) == w * w * w);
    CHECK(evaluate(jp.weight_det, u) == w * evaluate(jp.det, u));
    CHECK(pj.q == evaluate(jp.q, u) / (w * w * w * w));
  }
}

TEST_CASE("rational det J: random rational triangles agree with the quotient rule pointwise") {
  std::mt19937 rng(1604);
  for (int n = 1; n <= 4; ++n)
    for (int trial = 0; trial < 3; ++trial) {
      const RationalBezierTriangle t = random_rational_triangle(rng, n);
      const RationalJacobianPolynomials jp = rational_jacobian_polynomials(t);
      for (const Bary& u : sample_barycentrics(3)) {
        const Rational w = evaluate(t.weights, u);
        const PointJacobian pj = jacobian_at(t, u);
        CHECK(pj.det * w * w * w == evaluate(jp.det, u));
        CHECK(pj.q * w * w * w * w == evaluate(jp.q, u));
      }
    }
}

namespace {

bool same_nets(const IntegerJacobianNets& x, const IntegerJacobianNets& y) {
  return x.det.degree == y.det.degree && x.det.net == y.det.net && x.q.degree == y.q.degree && x.q.net == y.q.net &&
         x.scale == y.scale;
}

Rational integer_net_value(const BernsteinTriangle<Integer>& n, const Bary& u) {
  BernsteinTriangle<Rational> r{n.degree, {}};
  for (const Integer& v : n.net) r.net.emplace_back(v);
  return evaluate(r, u);
}

Rational net_ratio(const IntegerJacobianNets& x, const Bary& u) {
  return integer_net_value(x.q, u) / integer_net_value(x.det, u);
}

// rational_quotient_nets builds on integers end to end (fixed width where the bit bounds
// allow, GMP beyond); the nets and scales must be the ones integer_polynomial_net /
// integer_quotient_nets make of the Rational polynomials of the integer homogeneous net.
void check_integer_path(const RationalBezierTriangle& t) {
  const RationalJacobianPolynomials jp = rational_jacobian_polynomials(with_integer_homogeneous_net(t));
  const RationalJacobianFactors f = rational_jacobian_factors(t);
  const RationalQuotientNets nets = rational_quotient_nets(f);
  CHECK(same_nets(nets.det, integer_polynomial_net(jp.det)));
  CHECK(same_nets(rational_det_net(f), integer_polynomial_net(jp.det)));
  CHECK(same_nets(rational_quotient_nets(f, false).cube_over_det, nets.cube_over_det));
  CHECK(same_nets(nets.mips, integer_quotient_nets(jp.q, jp.weight_det)));
  CHECK(same_nets(nets.det_over_cube, integer_quotient_nets(jp.det, jp.weight_cube)));
  CHECK(same_nets(rational_det_over_cube_nets(f), nets.det_over_cube));
  CHECK(same_nets(nets.cube_over_det, integer_quotient_nets(jp.weight_cube, jp.det)));
  const Rational half(1, 2);
  CHECK(same_nets(rational_metric_quotient_nets(f, 1, half, 1, 1), nets.mips));
  // linear in the metric, inversely proportional to the det factor
  const IntegerJacobianNets m1 = rational_metric_quotient_nets(f, 3, Rational(-1, 3), Rational(2, 7), 1);
  const IntegerJacobianNets m2 = rational_metric_quotient_nets(f, 2, Rational(-5, 6), Rational(-5, 7), 1);
  const IntegerJacobianNets m3 = rational_metric_quotient_nets(f, 1, half, 1, Rational(5, 3));
  for (const Bary& u : sample_barycentrics(2)) {
    if (evaluate(jp.weight_det, u) == 0) continue;
    CHECK(net_ratio(m1, u) - net_ratio(m2, u) == net_ratio(nets.mips, u));
    CHECK(net_ratio(m3, u) * Rational(5, 3) == net_ratio(nets.mips, u));
  }
}

// A random integer of about `bits` bits (either sign).
Integer random_wide_integer(std::mt19937& rng, int bits) {
  Integer v = 1;
  for (int b = 0; b < bits; b += 31) v = (v << 31) + Integer(rng() & 0x7fffffffu);
  return rng() % 2 == 0 ? v : Integer(-v);
}

}  // namespace

TEST_CASE("rational quotient nets: the integer path equals the Rational polynomials' nets exactly") {
  // short entries: every net in the fixed-width tier
  std::mt19937 rng(2718);
  for (int n = 1; n <= 4; ++n)
    for (int trial = 0; trial < 3; ++trial) check_integer_path(random_rational_triangle(rng, n));
}

TEST_CASE("rational quotient nets: entries too wide for the fixed tier give the same nets on GMP") {
  // Entries of 70-200 bits: Qn (about 4 b + 40 bits) leaves the 383-bit tier at about 90-bit
  // entries and D (3 b + 10) at about 120, so the computations switch to GMP part way (some
  // nets of one triangle fixed, some GMP) or from the start; the answers must not change.
  std::mt19937 rng(3141);
  for (int bits : {70, 100, 130, 200})
    for (int n = 1; n <= 3; ++n) {
      RationalBezierTriangle t = random_rational_triangle(rng, n);
      for (Point2& p : t.poles.net) p = Point2{Rational(random_wide_integer(rng, bits), 7), p.y + 1};
      for (Rational& w : t.weights.net) w = Rational(abs(random_wide_integer(rng, bits / 2)) + 1, 3);
      CAPTURE(bits);
      CAPTURE(n);
      check_integer_path(t);
    }
}

TEST_CASE("rational factors: exact corner values and the coefficient ranges of D and w") {
  std::mt19937 rng(1729);
  for (int n = 1; n <= 4; ++n)
    for (int trial = 0; trial < 3; ++trial) {
      const RationalBezierTriangle t = random_rational_triangle(rng, n);
      const RationalBezierTriangle ti = with_integer_homogeneous_net(t);
      const RationalJacobianPolynomials jp = rational_jacobian_polynomials(ti);
      const RationalJacobianFactors f = rational_jacobian_factors(t);
      // the factors' net is ti's homogeneous net, entry for entry
      const BernsteinTriangle<HomogeneousPoint> h = homogeneous_net(ti);
      for (std::size_t g = 0; g < h.net.size(); ++g) {
        CHECK(Rational(f.homogeneous[0].net[g]) == h.net[g].x);
        CHECK(Rational(f.homogeneous[1].net[g]) == h.net[g].y);
        CHECK(Rational(f.homogeneous[2].net[g]) == h.net[g].w);
      }
      for (int l = 0; l < 3; ++l) {
        Bary corner{Rational(0), Rational(0), Rational(0)};
        corner[static_cast<std::size_t>(l)] = 1;
        const RationalJacobianAt v = rational_jacobian_at_corner(f, l);
        CHECK(Rational(v.weight) == evaluate(ti.weights, corner));
        CHECK(Rational(v.det) == evaluate(jp.det, corner));
        CHECK(metric_at(v, 1, Rational(1, 2), 1) == evaluate(jp.q, corner));
        // another metric against its quotient net's value at the corner
        const IntegerJacobianNets m = rational_metric_quotient_nets(f, 3, Rational(-1, 3), Rational(2, 7), 1);
        CHECK(metric_at(v, 3, Rational(-1, 3), Rational(2, 7)) / (Rational(v.weight) * v.det) ==
              net_ratio(m, corner));
        // and the exact scaled Jacobian's quotient of t itself: D / w^3 = det J
        CHECK(Rational(v.det) / (Rational(v.weight) * v.weight * v.weight) == jacobian_at(t, corner).det);
      }
      CHECK_THROWS_AS(rational_jacobian_at_corner(f, 3), InputError);
      // the ranges are the least and largest Bernstein coefficients
      const RationalFactorRanges r = rational_factor_ranges(f);
      const auto [dlow, dhigh] = std::minmax_element(jp.det.net.begin(), jp.det.net.end());
      CHECK(r.det.low == *dlow);
      CHECK(r.det.high == *dhigh);
      const auto [wlow, whigh] = std::minmax_element(ti.weights.net.begin(), ti.weights.net.end());
      CHECK(r.weight.low == *wlow);
      CHECK(r.weight.high == *whigh);
    }
}

TEST_CASE("rational quality: unit weights give the polynomial certificates") {
  const BezierTriangle map{2, {{0, 0}, {1, Rational(-1, 5)}, {Rational(1, 4), Rational(1, 2)}, {2, 0},
                               {Rational(3, 2), Rational(1, 2)}, {1, 2}}};
  const ElementCertificate poly = certify_element(map);
  const ElementCertificate rat = certify_element(with_unit_weights(map));
  CHECK(rat.valid == poly.valid);
  CHECK(rat.valid == Certainty::Holds);
  REQUIRE(rat.mips_upper);
  REQUIRE(poly.mips_upper);
  CHECK(*rat.mips_upper == *poly.mips_upper);
  REQUIRE(rat.sj_lower);
  CHECK(*rat.sj_lower > 0);
  CHECK(rat.scaled_jacobian.lower <= poly.scaled_jacobian.upper);
  CHECK(poly.scaled_jacobian.lower <= rat.scaled_jacobian.upper);
  CHECK(mips_at_most(with_unit_weights(map), *poly.mips_upper).answer == mips_at_most(map, *poly.mips_upper).answer);
}

TEST_CASE("rational quality: the quarter disc is certified, and the bounds hold pointwise") {
  const RationalBezierTriangle t = quarter_disc();
  CHECK(validity(t).answer == Certainty::Holds);
  const ElementCertificate c = certify_element(t);
  CHECK(c.valid == Certainty::Holds);
  REQUIRE(c.sj_lower);
  REQUIRE(c.mips_upper);
  // Every exact point value respects the certificate: det ratios >= sj_lower, and
  // MIPS^2 = (4/3) (Q / det)^2 <= mips_upper^2.
  std::vector<Rational> dets;
  for (const Bary& u : sample_barycentrics(8)) {
    const PointJacobian pj = jacobian_at(t, u);
    REQUIRE(sign_of(pj.det) > 0);
    dets.push_back(pj.det);
    CHECK(Rational(4, 3) * pj.q * pj.q <= *c.mips_upper * *c.mips_upper * pj.det * pj.det);
  }
  const Rational lo = *std::min_element(dets.begin(), dets.end());
  const Rational hi = *std::max_element(dets.begin(), dets.end());
  CHECK(lo >= *c.sj_lower * hi);
  CHECK(lo / hi >= c.scaled_jacobian.lower);
  CHECK(c.scaled_jacobian.upper >= c.scaled_jacobian.lower);
  // Decisions on both sides of the enclosure.
  CHECK(scaled_jacobian_at_least(t, *c.sj_lower).answer == Certainty::Holds);
  CHECK(scaled_jacobian_at_least(t, lo / hi + Rational(1, 100)).answer == Certainty::Fails);
  CHECK(mips_at_most(t, *c.mips_upper).answer == Certainty::Holds);
  CHECK(mips_at_most(t, Rational(2)).answer == Certainty::Fails);
  // A folded net (the middle pole of edge 0 pulled across the opposite corner) is not valid.
  RationalBezierTriangle folded = t;
  folded.poles.at(1, 1, 0) = Point2(-2, -2);
  CHECK(validity(folded).answer == Certainty::Fails);
  CHECK(scaled_jacobian_at_least(folded, Rational(1, 10)).answer == Certainty::Fails);
}

TEST_CASE("rational quality: the scaled Jacobian decision agrees with the enclosure and with exact values") {
  // Valid rational triangles: the lattice points of (0,0), (4,0), (1,3) moved by up to 1/4,
  // weights in [1, 3]. The decision (one subdivision of D and w^3) must never contradict the
  // certified enclosure, must fail just above an exactly attained ratio, and its failure
  // witnesses must be exact points whose det J ratio is below rho.
  std::mt19937 rng(4242);
  std::size_t checked = 0;
  for (int n = 1; n <= 4; ++n)
    for (int trial = 0; trial < 4; ++trial) {
      RationalBezierTriangle t{{n, std::vector<Point2>(triangle_net_size(n))},
                               {n, std::vector<Rational>(triangle_net_size(n))}};
      for (int i = n; i >= 0; --i)
        for (int j = n - i; j >= 0; --j) {
          const Rational u(i, n), v(j, n);
          t.poles.at(i, j, n - i - j) = Point2(4 * u + v + random_rational(rng, -1, 1) / 4,
                                               3 * v + random_rational(rng, -1, 1) / 4);
          t.weights.at(i, j, n - i - j) = 1 + random_rational(rng, 0, 2);
        }
      const ElementCertificate c = certify_element(t);
      if (c.valid != Certainty::Holds) continue;
      ++checked;
      CAPTURE(n);
      std::vector<Rational> dets;
      for (const Bary& u : sample_barycentrics(6)) dets.push_back(jacobian_at(t, u).det);
      const Rational lo = *std::min_element(dets.begin(), dets.end());
      const Rational hi = *std::max_element(dets.begin(), dets.end());
      CHECK(scaled_jacobian_at_least(t, c.scaled_jacobian.lower).answer != Certainty::Fails);
      CHECK(scaled_jacobian_at_least(t, c.scaled_jacobian.lower * Rational(9, 10)).answer == Certainty::Holds);
      const Rational above = lo / hi + Rational(1, 100);
      const CertifiedAnswer fails = scaled_jacobian_at_least(t, above);
      REQUIRE(fails.answer == Certainty::Fails);
      REQUIRE(fails.witness);
      REQUIRE(fails.witness_other);
      CHECK(jacobian_at(t, *fails.witness).det < above * jacobian_at(t, *fails.witness_other).det);
    }
  CHECK(checked >= 12);
}

// --- curves as poles + weights (bezier/weighted_curve.hpp)

TEST_CASE("weighted curve: end-weight normalisation keeps every point at its parameter, end weights 1") {
  std::mt19937 rng(2026);
  for (int trial = 0; trial < 30; ++trial) {
    const RationalBezierCurve c = random_rational_curve(rng, 1 + trial % 4);
    const WeightedCurve n = with_unit_end_weights(c);
    CHECK(n.curve.degree() == c.degree() + 1);
    CHECK(n.weights.front() == 1);
    CHECK(n.weights.back() == 1);
    for (const Rational& w : n.weights) CHECK(w > 0);
    for (const Rational& t : sample_parameters()) CHECK(evaluate(n.curve, n.weights, t) == evaluate(c, t));
    // independent of a common scale of the homogeneous net, and commutes with reversal
    RationalBezierCurve scaled = c;
    for (Rational& w : scaled.weights) w *= Rational(7, 3);
    const WeightedCurve ns = with_unit_end_weights(scaled);
    CHECK(ns.curve.poles == n.curve.poles);
    CHECK(ns.weights == n.weights);
    RationalBezierCurve back = c;
    std::reverse(back.poles.begin(), back.poles.end());
    std::reverse(back.weights.begin(), back.weights.end());
    const WeightedCurve nb = with_unit_end_weights(back), nr = reversed(n.curve, n.weights);
    CHECK(nb.curve.poles == nr.curve.poles);
    CHECK(nb.weights == nr.weights);
  }
  // the quarter circle's pieces: on the circle at every sample
  const WeightedCurve piece = with_unit_end_weights(restrict_to(quarter_circle(), Rational(1, 3), Rational(5, 7)));
  for (const Rational& t : sample_parameters()) CHECK(on_unit_circle(evaluate(piece.curve, piece.weights, t)));
}

TEST_CASE("weighted curve: point weights near 1 keep the degree and the points (Möbius), smooth along a circle") {
  const Rational tol = power_of_two(-8);
  // q(w) is 1 inside the tolerance, else W = w q^m lands inside it, for weights of any size
  for (int m = 1; m <= 4; ++m)
    for (const Rational& w : {Rational(1), Rational(257, 256), Rational(2), Rational(1, 2), Rational(10, 9),
                              Rational(3, 1000), Rational(1000000007, 3), power_of_two(41)}) {
      CAPTURE(m);
      CAPTURE(w);
      const Rational q = near_unit_factor(w, m), big_w = near_unit_weight(w, m);
      Rational power(1);
      for (int i = 0; i < m; ++i) power *= q;
      CHECK(big_w == w * power);
      CHECK(big_w >= 1 - tol);
      CHECK(big_w <= 1 + tol);
      if (w >= 1 - tol && w <= 1 + tol) CHECK(q == 1);
    }
  CHECK(near_unit_factor(Rational(2), 2) == Rational(12, 17));  // the simplest: W = 288/289
  CHECK(exact_root(Rational(8, 27), 3) == Rational(2, 3));
  CHECK(!exact_root(Rational(2), 2));
  const SqrtBounds cube_root_2 = root_bounds(Rational(2), 3, 20);
  CHECK(cube_root_2.lower * cube_root_2.lower * cube_root_2.lower <= 2);
  CHECK(cube_root_2.upper * cube_root_2.upper * cube_root_2.upper >= 2);
  CHECK(cube_root_2.upper - cube_root_2.lower == power_of_two(-20));
  CHECK(root_bounds(Rational(27, 8), 3, 4).lower == Rational(3, 2));
  CHECK(root_bounds(Rational(27, 8), 3, 4).upper == Rational(3, 2));
  std::mt19937 rng(2027);
  for (int trial = 0; trial < 30; ++trial) {
    const RationalBezierCurve c = random_rational_curve(rng, 1 + trial % 4);
    const int m = c.degree();
    CHECK(point_weight_factor(c.weights, Rational(0)) == 1);
    CHECK(point_weight_factor(c.weights, Rational(1)) == 1);
    const Rational t0(1, 3 + trial % 5), t1(7, 8);
    const WeightedCurve n = piece_with_point_weights(c, t0, t1);
    CHECK(n.curve.degree() == m);
    const Rational q0 = point_weight_factor(c.weights, t0), q1 = point_weight_factor(c.weights, t1);
    Rational p0(1), p1(1);
    for (int i = 0; i < m; ++i) {
      p0 *= q0;
      p1 *= q1;
    }
    CHECK(n.weights.front() == weight_at(c.weights, t0) * p0);
    CHECK(n.weights.back() == weight_at(c.weights, t1) * p1);
    const Rational rho = q1 / q0;
    for (const Rational& t : sample_parameters())
      CHECK(evaluate(n.curve, n.weights, t) == evaluate(c, t0 + (t1 - t0) * (rho * t / ((1 - t) + rho * t))));
    // read from the other end: the same weight at the same point, the reversed net
    RationalBezierCurve back = c;
    std::reverse(back.poles.begin(), back.poles.end());
    std::reverse(back.weights.begin(), back.weights.end());
    CHECK(point_weight_factor(back.weights, 1 - t0) == q0);
    const WeightedCurve nb = piece_with_point_weights(back, 1 - t0, 1 - t1);
    CHECK(nb.curve.poles == n.curve.poles);
    CHECK(nb.weights == n.weights);
    CHECK(weight_at(c.weights, Rational(1, 3)) == restrict_to(c, Rational(1, 3), Rational(1)).weights.front());
  }
  // The balanced quarter circle (weights 1, 5/7, 50/49, domain/network.hpp): W within 1/16 of
  // 1 everywhere, q smooth, so the Möbius factor of a small piece tends to 1 (what lets the
  // bisection converge at a tight mu).
  const std::vector<Rational> arc{Rational(1), Rational(5, 7), Rational(50, 49)};
  for (int k = 1; k < 16; ++k) {
    const Rational t(k, 16);
    const Rational q = point_weight_factor(arc, t);
    const Rational big_w = weight_at(arc, t) * q * q;
    CHECK(big_w >= Rational(15, 16));
    CHECK(big_w <= Rational(17, 16));
    const Rational q_near = point_weight_factor(arc, t + power_of_two(-20));
    CHECK(q_near / q >= 1 - power_of_two(-16));
    CHECK(q_near / q <= 1 + power_of_two(-16));
  }
}

TEST_CASE("weighted curve: seen from p, a rational curve is p + w(t) (c(t) - p)") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const RationalBezierCurve c = random_rational_curve(rng, 2 + trial % 3);
    const Point2 p(random_rational(rng, -5, 5), random_rational(rng, -5, 5));
    const BezierCurve s = seen_from(BezierCurve(c.poles), c.weights, p);
    for (const Rational& t : sample_parameters())
      CHECK(evaluate(s, t) - p == bernstein_evaluate(c.weights, t) * (evaluate(c, t) - p));
  }
  const BezierCurve poly({{0, 0}, {1, 2}, {3, 1}});
  CHECK(seen_from(poly, {}, Point2(5, 5)) == poly);
}

TEST_CASE("weighted curve: x dy bounds of the quarter circle hold pi/4 and tighten") {
  const RationalBezierCurve q = quarter_circle();
  Rational last_width = -1;
  for (int halvings : {0, 2, 4, 6}) {
    const XdyBounds b = x_dy_bounds(BezierCurve(q.poles), q.weights, halvings);
    CHECK(b.lo <= Rational(333, 106) / 4);  // 333/106 < pi < 355/113
    CHECK(b.hi >= Rational(355, 113) / 4);
    if (last_width >= 0) CHECK(b.hi - b.lo < last_width / 2);
    last_width = b.hi - b.lo;
  }
  const BezierCurve poly({{0, 0}, {1, 2}, {3, 1}});
  const XdyBounds exact = x_dy_bounds(poly, {}, 3);
  CHECK(exact.lo == exact.hi);
}

TEST_CASE("weighted curve: intersections of rational curves") {
  const RationalBezierCurve q = quarter_circle();
  const BezierCurve arc(q.poles);
  // sides of the quarter disc meet it at the joints only
  const CurveIntersection side = intersect(BezierCurve({{0, 0}, {1, 0}}), arc, 24, {}, q.weights);
  CHECK(side.kind == IntersectionKind::MeetAtSharedEndpoints);
  // the diagonal crosses it at (1/sqrt2, 1/sqrt2): found, not at a joint
  const CurveIntersection diagonal = intersect(BezierCurve({{0, 0}, {2, 2}}), arc, 24, {}, q.weights);
  CHECK(diagonal.kind == IntersectionKind::Intersect);
  // a segment ending on the arc at the rational point (3/5, 4/5): the exact T-contact test
  const CurveIntersection contact = intersect(elevate(BezierCurve({{0, 0}, {Rational(3, 5), Rational(4, 5)}}), 2), arc,
                                              24, {}, q.weights);
  REQUIRE(contact.kind == IntersectionKind::Intersect);
  REQUIRE(contact.point.has_value());
  CHECK(*contact.point == Point2(Rational(3, 5), Rational(4, 5)));
  // two arcs of one circle meeting end to end; a quarter circle is simple
  const RationalBezierCurve next({{0, 1}, {-1, 1}, {-1, 0}}, {Rational(1), Rational(1), Rational(2)});
  CHECK(intersect(arc, BezierCurve(next.poles), 24, q.weights, next.weights).kind ==
        IntersectionKind::MeetAtSharedEndpoints);
  CHECK(self_intersection(arc, 16, q.weights).kind == SelfIntersectionKind::Simple);
}

TEST_CASE("tangent joint: rational arcs leaving a point in one direction are ordered by curvature and separated") {
  // the quarter of the circle of radius r centred at (0, r), from (0, 0) along +x: curvature
  // 1 / r, so in the frame u = (1, 0) (Y = K X^2 near the joint) K = 1 / (2 r)
  auto arc = [](const Rational& r) {
    return RationalBezierCurve({{0, 0}, {r, 0}, {r, r}}, {Rational(1), Rational(1), Rational(2)});
  };
  const Point2 u(1, 0);
  for (const Rational& r : {Rational(1), Rational(2), Rational(3, 7)}) {
    const RationalBezierCurve c = arc(r);
    CHECK(bending_at_start(BezierCurve(c.poles), u, c.weights) == 1 / (2 * r));
    // a Möbius map, a scale of the weights and elevation change the parameter, not K
    const RationalBezierCurve m = elevate(reweighted(c, Rational(5, 3)), 4);
    std::vector<Rational> scaled = m.weights;
    for (Rational& w : scaled) w *= 7;
    CHECK(bending_at_start(BezierCurve(m.poles), u, scaled) == 1 / (2 * r));
  }
  // the osculating parabola y = x^2 / 2 of the unit circle: same K, so no certificate
  const BezierCurve parabola({{0, 0}, {1, 0}, {2, 2}});
  CHECK(bending_at_start(parabola, u) == Rational(1, 2));
  const RationalBezierCurve unit = arc(1);
  CHECK_FALSE(separate_at_tangent_start(BezierCurve(unit.poles), parabola, unit.weights, {}).has_value());
  // the straight segment (K = 0) and circles of radius 1 and 2: pieces that share only the
  // joint, where Y / X^2 keeps apart (a common point would have equal values)
  const BezierCurve segment({{0, 0}, {1, 0}, {2, 0}});
  const RationalBezierCurve big = arc(2);
  const auto sep = separate_at_tangent_start(BezierCurve(unit.poles), BezierCurve(big.poles), unit.weights, big.weights);
  REQUIRE(sep.has_value());
  CHECK(sep->ha <= Rational(1, 4));
  auto g = [](const Point2& p) { return p.y / (p.x * p.x); };
  for (int i = 1; i <= 8; ++i)
    for (int k = 1; k <= 8; ++k)
      CHECK(g(evaluate(unit, sep->ha * Rational(i, 8))) > g(evaluate(big, sep->hb * Rational(k, 8))));
  CHECK(separate_at_tangent_start(segment, BezierCurve(big.poles), {}, big.weights).has_value());
}
