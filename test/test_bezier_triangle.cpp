// Bézier triangles: evaluation, elevation, subdivision, sub-triangles, edges, products,
// Jacobian polynomials and barycentric extension, on seeded random exact data.
#include <doctest/doctest.h>

#include "certmesh/bezier/corner_angles.hpp"
#include "certmesh/bezier/barycentric_extension.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/jacobian.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/bezier/triangle_product.hpp"
#include "certmesh/bezier/triangle_subdivision.hpp"
#include "certmesh/geom/predicates.hpp"

#include "triangle_test_random.hpp"

using namespace certmesh;

namespace {

using Rng = testing::TriangleRng;

// d/dh x(u + h e) at h = 0 from the n+1 samples h = 0, s, .., n s by forward differences:
// f'(0) = (1/s) sum_{m=1..n} (-1)^(m+1) Delta^m f(0) / m, exact for degree <= n. Uses only
// evaluation, so it is independent of the derivative nets and the product tables.
Point2 directional_derivative(const BezierTriangle& p, const Bary& u, const Bary& e) {
  const int n = p.degree;
  const Rational s(1, 7);
  std::vector<Point2> f;
  for (int m = 0; m <= n; ++m) {
    const Rational h = Rational(m) * s;
    f.push_back(evaluate(p, {u[0] + h * e[0], u[1] + h * e[1], u[2] + h * e[2]}));
  }
  Point2 result;
  for (int m = 1; m <= n; ++m) {
    for (int r = 0; r + m <= n; ++r) f[static_cast<std::size_t>(r)] = f[static_cast<std::size_t>(r) + 1] - f[static_cast<std::size_t>(r)];
    const Rational c = Rational(m % 2 == 1 ? 1 : -1, m);
    result += c * f[0];
  }
  return result / s;
}

}  // namespace

TEST_CASE("net indexing and multinomials") {
  for (int n = 0; n <= 8; ++n) {
    std::size_t expect = 0;
    Integer sum = 0;
    for (int i = n; i >= 0; --i)
      for (int j = n - i; j >= 0; --j) {
        CHECK(triangle_net_index(n, i, j) == expect++);
        sum += triangle_multinomial(n, i, j);
      }
    CHECK(expect == triangle_net_size(n));
    CHECK(sum == pow(Integer(3), static_cast<unsigned>(n)));
    CHECK(triangle_corner_index(n, 0) == triangle_net_index(n, n, 0));
    CHECK(triangle_corner_index(n, 1) == triangle_net_index(n, 0, n));
    CHECK(triangle_corner_index(n, 2) == triangle_net_index(n, 0, 0));
  }
}

TEST_CASE("evaluation: corners, linear maps, elevation preserves values") {
  Rng rng(101);
  for (int n = 1; n <= 6; ++n) {
    const BezierTriangle p = rng.map(n);
    for (int l = 0; l < 3; ++l) CHECK(evaluate(p, bary_corner(l)) == p.net[triangle_corner_index(n, l)]);
    const Point2 a = rng.point(), b = rng.point(), c = rng.point();
    const BezierTriangle lin = linear_triangle(a, b, c, n);
    const BezierTriangle e1 = elevate(p), e3 = elevate_to(p, n + 3);
    CHECK(e3.degree == n + 3);
    for (int s = 0; s < 8; ++s) {
      const Bary u = rng.bary(s % 2 == 0);
      CHECK(evaluate(lin, u) == point_of(u, {a, b, c}));
      const Point2 x = evaluate(p, u);
      CHECK(evaluate(e1, u) == x);
      CHECK(evaluate(e3, u) == x);
    }
    CHECK_THROWS_AS(elevate_to(p, n - 1), InputError);
  }
  BezierTriangle bad{2, std::vector<Point2>(5)};
  CHECK_THROWS_AS(evaluate(bad, bary_corner(0)), InputError);
}

TEST_CASE("1-to-3 split: each sub-triangle evaluates like the parent") {
  Rng rng(202);
  for (int n = 1; n <= 6; ++n) {
    const BernsteinTriangle<Rational> f = rng.scalar(n);
    const BezierTriangle p = rng.map(n);
    const Bary P = rng.interior_bary();
    const auto fs = split_at_point(f, P);
    const auto ps = split_at_point(p, P);
    for (int l = 0; l < 3; ++l) {
      std::array<Bary, 3> corners{bary_corner(0), bary_corner(1), bary_corner(2)};
      corners[static_cast<std::size_t>(l)] = P;
      CHECK(sign_of(bary_area_ratio(corners)) > 0);
      for (int s = 0; s < 5; ++s) {
        const Bary u = rng.bary(s != 0);
        const Bary x = bary_compose(corners, u);
        CHECK(evaluate(fs[static_cast<std::size_t>(l)], u) == evaluate(f, x));
        CHECK(evaluate(ps[static_cast<std::size_t>(l)], u) == evaluate(p, x));
      }
    }
  }
  CHECK_THROWS_AS(split_at_point(rng.map(2), Bary{Rational(1, 2), Rational(1, 2), Rational(0)}), InputError);
}

TEST_CASE("1-to-4 midpoint split: children evaluate like the parent, scaled version is 2^n times") {
  Rng rng(303);
  for (int n = 0; n <= 8; ++n) {
    const BernsteinTriangle<Rational> f = rng.scalar(n);
    const auto kids = midpoint_split(f);
    const auto scaled = midpoint_split_scaled(f);
    const std::array<Bary, 3> root{bary_corner(0), bary_corner(1), bary_corner(2)};
    for (int c = 0; c < 4; ++c) {
      const auto corners = midpoint_child_corners(root, c);
      CHECK(bary_area_ratio(corners) == Rational(1, 4));  // every child is counter-clockwise
      for (int s = 0; s < 6; ++s) {
        const Bary u = rng.bary(s != 0);
        const Rational value = evaluate(f, bary_compose(corners, u));
        CHECK(evaluate(kids[static_cast<std::size_t>(c)], u) == value);
        CHECK(evaluate(scaled[static_cast<std::size_t>(c)], u) == Rational(Integer(1) << n) * value);
      }
    }
  }
  // Integer nets stay integer and agree with the rational split.
  for (int n = 1; n <= 6; ++n) {
    BernsteinTriangle<Integer> fi{n, {}};
    BernsteinTriangle<Rational> fr{n, {}};
    for (std::size_t m = 0; m < triangle_net_size(n); ++m) {
      fi.net.push_back(Integer(rng.integer(-50, 50)));
      fr.net.push_back(Rational(fi.net.back()));
    }
    const auto ki = midpoint_split_scaled(fi);
    const auto kr = midpoint_split(fr);
    for (int c = 0; c < 4; ++c)
      for (std::size_t m = 0; m < fi.net.size(); ++m)
        CHECK(Rational(ki[static_cast<std::size_t>(c)].net[m]) ==
              Rational(Integer(1) << n) * kr[static_cast<std::size_t>(c)].net[m]);
  }
}

TEST_CASE("sub-triangle extraction: over any sub-domain, by barycentrics or by points") {
  Rng rng(404);
  for (int n = 1; n <= 6; ++n) {
    const BezierTriangle p = rng.map(n);
    for (int trial = 0; trial < 4; ++trial) {
      std::array<Bary, 3> corners{rng.bary(trial != 3), rng.bary(), rng.bary()};
      if (trial == 1) corners[0] = bary_corner(1);  // a domain corner
      if (trial == 2) corners[1] = Bary{Rational(2, 5), Rational(0), Rational(3, 5)};  // on an edge
      if (sign_of(bary_area_ratio(corners)) == 0) continue;
      const BezierTriangle q = subtriangle(p, corners);
      for (int l = 0; l < 3; ++l)
        CHECK(q.net[triangle_corner_index(n, l)] == evaluate(p, corners[static_cast<std::size_t>(l)]));
      for (int s = 0; s < 5; ++s) {
        const Bary u = rng.bary(s != 0);
        CHECK(evaluate(q, u) == evaluate(p, bary_compose(corners, u)));
      }
    }
    // the whole domain gives the same net; a reversed corner order is a reparameterisation
    CHECK(subtriangle(p, {bary_corner(0), bary_corner(1), bary_corner(2)}).net == p.net);
    const std::array<Bary, 3> line{bary_corner(0), bary_corner(1), bary_midpoint(bary_corner(0), bary_corner(1))};
    CHECK_THROWS_AS(subtriangle(p, line), InputError);
    CHECK_THROWS_AS(subtriangle(p, {bary_corner(0), bary_corner(1), Bary{Rational(1), Rational(1), Rational(1)}}),
                    InputError);

    // by points relative to a linear domain triangle (Sec. 5.2 step 4)
    const std::array<Point2, 3> domain{Point2(0, 0), Point2(4, 1), Point2(1, 3)};
    const std::array<Point2, 3> pts{Point2(1, 1), Point2(2, 1), Point2(Rational(3, 2), 2)};
    const BezierTriangle r = subtriangle_by_points(p, domain, pts);
    for (int s = 0; s < 4; ++s) {
      const Bary u = rng.bary();
      const Point2 x = point_of(u, pts);
      CHECK(evaluate(r, u) == evaluate(p, barycentric_of(x, domain)));
    }
    CHECK_THROWS_AS(subtriangle_by_points(p, {Point2(0, 0), Point2(1, 1), Point2(2, 2)}, pts), InputError);
  }
}

TEST_CASE("edges: control points of local edge l are the restriction to v_l -> v_(l+1)") {
  Rng rng(505);
  for (int n = 1; n <= 6; ++n) {
    const BezierTriangle p = rng.map(n);
    for (int l = 0; l < 3; ++l) {
      const BezierCurve e = edge_curve(p, l);
      REQUIRE(e.degree() == n);
      CHECK(e.front() == p.net[triangle_corner_index(n, l)]);
      CHECK(e.back() == p.net[triangle_corner_index(n, (l + 1) % 3)]);
      for (int s = 0; s < 4; ++s) {
        const Rational t(rng.integer(0, 9), 9);
        Bary u{Rational(0), Rational(0), Rational(0)};
        u[static_cast<std::size_t>(l)] = Rational(1) - t;
        u[static_cast<std::size_t>((l + 1) % 3)] = t;
        CHECK(evaluate(e, t) == evaluate(p, u));
      }
    }
    CHECK_THROWS_AS(edge_net(p, 3), InputError);
  }
}

TEST_CASE("Bernstein product: values multiply") {
  Rng rng(606);
  for (int m1 = 0; m1 <= 5; ++m1)
    for (int m2 = 0; m2 <= 4; ++m2) {
      const auto a = rng.scalar(m1), b = rng.scalar(m2);
      const auto c = bernstein_product(a, b);
      REQUIRE(c.degree == m1 + m2);
      for (int s = 0; s < 4; ++s) {
        const Bary u = rng.bary(s != 0);
        CHECK(evaluate(c, u) == evaluate(a, u) * evaluate(b, u));
      }
    }
}

TEST_CASE("Bernstein product: a square's symmetric terms give the full product; other tables refused") {
  Rng rng(607);
  for (int m = 0; m <= 6; ++m) {
    const auto a = rng.scalar(m);
    const ProductTable& table = product_table(m, m);
    const auto term = [&](std::size_t r, std::size_t s) { return a.net[r] * a.net[s]; };
    std::vector<Rational> full(triangle_net_size(2 * m)), symmetric(full.size());
    for (const ProductTerm& t : table.terms) full[t.g] += term(t.r, t.s);
    add_symmetric_products(table, symmetric, [&](Rational& g, std::size_t r, std::size_t s) { g += term(r, s); });
    CHECK(symmetric == full);
    CHECK(table.upper.size() + table.diagonal.size() == (table.terms.size() + triangle_net_size(m)) / 2);
  }
  std::vector<Rational> out(triangle_net_size(5));
  CHECK_THROWS_AS(add_symmetric_products(product_table(2, 3), out, [](Rational&, std::size_t, std::size_t) {}),
                  InputError);
}

TEST_CASE("det J and Q coefficients equal the pointwise values of the map's derivatives") {
  Rng rng(707);
  const Bary du{Rational(1), Rational(0), Rational(-1)};  // d/du: towards v0, away from v2
  const Bary dv{Rational(0), Rational(1), Rational(-1)};
  for (int n = 1; n <= 6; ++n)
    for (int trial = 0; trial < 2; ++trial) {
      const BezierTriangle p = rng.map(n);
      const JacobianPolynomials jp = jacobian_polynomials(p);
      const IntegerJacobianNets in = integer_jacobian_nets(p);
      REQUIRE(jp.det.degree == 2 * (n - 1));
      REQUIRE(sign_of(in.scale) > 0);
      for (std::size_t g = 0; g < jp.det.net.size(); ++g) {
        CHECK(Rational(in.det.net[g]) / in.scale == jp.det.net[g]);
        CHECK(Rational(in.q.net[g]) / in.scale == jp.q.net[g]);
      }
      const BezierTriangle xu = derivative_u(p), xv = derivative_v(p);
      for (int s = 0; s < 6; ++s) {
        const Bary u = rng.bary(s != 0);
        const Point2 a = directional_derivative(p, u, du), b = directional_derivative(p, u, dv);
        CHECK(evaluate(xu, u) == a);
        CHECK(evaluate(xv, u) == b);
        CHECK(evaluate(jp.det, u) == cross(a, b));
        CHECK(evaluate(jp.q, u) == squared_length(a) - dot(a, b) + squared_length(b));
      }
    }
  // large coordinates (beyond the __int128 fast path) give the same pointwise agreement
  for (int n = 1; n <= 4; ++n) {
    BezierTriangle p = rng.map(n);
    const Rational big = Rational(pow(Integer(10), 25), pow(Integer(3), 40));
    for (Point2& c : p.net) c = big * c + Point2(Rational(1, 7), Rational(0));
    const JacobianPolynomials jp = jacobian_polynomials(p);
    for (int s = 0; s < 4; ++s) {
      const Bary u = rng.bary(s != 0);
      const Point2 a = directional_derivative(p, u, du), b = directional_derivative(p, u, dv);
      CHECK(evaluate(jp.det, u) == cross(a, b));
      CHECK(evaluate(jp.q, u) == squared_length(a) - dot(a, b) + squared_length(b));
    }
  }
  // linear map: det J is the doubled area, 2 Q the sum of squared edge lengths
  const Point2 a(1, 2), b(Rational(7, 2), 1), c(2, 5);
  const JacobianPolynomials lin = jacobian_polynomials(linear_triangle(a, b, c, 3));
  for (const Rational& v : lin.det.net) CHECK(v == cross(b - a, c - a));
  for (const Rational& v : lin.q.net)
    CHECK(2 * v == squared_distance(a, b) + squared_distance(b, c) + squared_distance(c, a));
  CHECK_THROWS_AS(jacobian_polynomials(BezierTriangle{0, {Point2()}}), InputError);
}

TEST_CASE("the identity restricted to a sub-triangle is its linear triangle (step 4's shortcut)") {
  // is_identity_on warps: subdividing at the barycentrics of p gives exactly the net
  // linear_triangle(p) gives, point for point in storage order
  Rng rng(1717);
  for (int n = 1; n <= 5; ++n) {
    const Point2 a = rng.point();
    Point2 b = rng.point(), c = rng.point();
    if (orient2d(a, b, c) < 0) std::swap(b, c);
    REQUIRE(orient2d(a, b, c) > 0);
    const std::array<Point2, 3> domain{a, b, c};
    const BezierTriangle id = linear_triangle(a, b, c, n);
    REQUIRE(is_identity_on(id, domain));
    // three points inside: convex combinations with positive weights
    const auto inside = [&](long i, long j, long k) { return (Rational(i) * a + Rational(j) * b + Rational(k) * c) / Rational(i + j + k); };
    const std::array<Point2, 3> p{inside(3, 1, 1), inside(1, 4, 2), inside(2, 1, 5)};
    const std::array<Bary, 3> corners{barycentric_of(p[0], domain), barycentric_of(p[1], domain), barycentric_of(p[2], domain)};
    CHECK(subtriangle(id, corners).net == linear_triangle(p[0], p[1], p[2], n).net);
  }
}

TEST_CASE("cotan weights: known degree-3 answer, rational, sum 1, reproduce affine maps, symmetric") {
  const auto& w3 = cotan_weights(3, 1, 1);
  REQUIRE(w3.size() == 9);
  for (int t = 0; t < 9; ++t) CHECK(w3[static_cast<std::size_t>(t)] == (t % 3 == 0 ? Rational(-1, 9) : Rational(2, 9)));
  for (int n = 3; n <= 7; ++n)
    for (int i = 1; i < n; ++i)
      for (int j = 1; i + j < n; ++j) {
        const int k = n - i - j;
        const auto& w = cotan_weights(n, i, j);
        Rational sum = 0, sj = 0, sk = 0;
        for (int t = 0; t < 3 * n; ++t) {
          const auto idx = outer_multi_index(n, t);
          sum += w[static_cast<std::size_t>(t)];
          sj += w[static_cast<std::size_t>(t)] * idx[1];
          sk += w[static_cast<std::size_t>(t)] * idx[2];
        }
        CHECK(sum == 1);
        CHECK(sj == j);  // affine reproduction of the grid point (i, j, k)
        CHECK(sk == k);
        // rotating the grid (i,j,k) -> (k,i,j) shifts the outer positions by one edge
        const auto& wr = cotan_weights(n, k, i);
        for (int t = 0; t < 3 * n; ++t)
          CHECK(wr[static_cast<std::size_t>((t + n) % (3 * n))] == w[static_cast<std::size_t>(t)]);
      }
  CHECK_THROWS_AS(cotan_weights(3, 0, 1), InputError);
}

TEST_CASE("barycentric extension: linear reproduction, from_edges, corner average rule") {
  Rng rng(808);
  for (int n = 1; n <= 6; ++n) {
    const Point2 a = rng.point(), b = rng.point(), c = rng.point();
    const BezierTriangle lin = linear_triangle(a, b, c, n);
    CHECK(barycentric_extension(n, outer_control_points(lin)).net == lin.net);
    CHECK(corner_average_extension(n, outer_control_points(lin)).net == lin.net);
    // straight edges given as degree 1 are elevated
    const BezierTriangle fe = from_edges(BezierCurve({a, b}), BezierCurve({b, c}), BezierCurve({c, a}));
    CHECK(fe.degree == 1);
    CHECK(elevate_to(fe, n).net == lin.net);
    // outer points are kept, inner points are the cotan combinations
    const BezierTriangle p = rng.map(n);
    const std::vector<Point2> outer = outer_control_points(p);
    const BezierTriangle ext = barycentric_extension(n, outer);
    CHECK(outer_control_points(ext) == outer);
    // every inner point (formed on integers) is the Rational cotan combination
    for (int i = 1; i < n; ++i)
      for (int j = 1; i + j < n; ++j) {
        const auto& w = cotan_weights(n, i, j);
        Point2 expect;
        for (std::size_t t = 0; t < outer.size(); ++t) expect += w[t] * outer[t];
        CHECK(ext.at(i, j, n - i - j) == expect);
      }
  }
  // one cubic curved edge and two straight edges (degree 1 and degree 2) are joined
  const BezierCurve arc({Point2(0, 0), Point2(1, -1), Point2(2, -1), Point2(3, 0)});
  const BezierCurve right({Point2(3, 0), Point2(Rational(3, 2), 3)});
  const BezierCurve left({Point2(Rational(3, 2), 3), Point2(Rational(3, 4), Rational(3, 2)), Point2(0, 0)});
  const BezierTriangle t = from_edges(arc, right, left);
  REQUIRE(t.degree == 3);
  CHECK(edge_curve(t, 0) == arc);
  CHECK(edge_curve(t, 1) == elevate(right, 3));
  CHECK(edge_curve(t, 2) == elevate(left, 3));
  CHECK(t.at(1, 1, 1) == Rational(-1, 9) * (Point2(0, 0) + Point2(3, 0) + Point2(Rational(3, 2), 3)) +
                             Rational(2, 9) * (Point2(1, -1) + Point2(2, -1) + Point2(Rational(5, 2), 1) + Point2(2, 2) +
                                               Point2(1, 2) + Point2(Rational(1, 2), 1)));
  CHECK_THROWS_AS(from_edges(arc, right, BezierCurve({Point2(1, 3), Point2(0, 0)})), InputError);
  CHECK_THROWS_AS(barycentric_extension(3, std::vector<Point2>(8)), InputError);
}

TEST_CASE("corner angles: exact cotangents of the control legs") {
  // Right isosceles: 90 degrees at v0, 45 at v1 and v2 (cot 0, 1, 1), at every order (the
  // elevated net has the same tangent directions).
  for (int n : {1, 2, 3, 5}) {
    CAPTURE(n);
    const BezierTriangle t = linear_triangle(Point2(0, 0), Point2(1, 0), Point2(0, 1), n);
    const auto c = corner_angle_cots(t);
    REQUIRE((c[0] && c[1] && c[2]));
    CHECK(*c[0] == 0);
    CHECK(*c[1] == 1);
    CHECK(*c[2] == 1);
    CHECK(*smallest_corner_angle_cot(t) == 1);
  }
  // A quadratic with edge 1 bulged out: p011 = (3/2, 2) instead of (1, 1). By hand: at v1
  // the legs (3/2,2)-(2,0) = (-1/2, 2) and (1,0)-(2,0) = (-1, 0), cross 2, dot 1/2: cot 1/4
  // (atan 4 = 75.96 degrees); at v2 (0,1)-(0,2) = (0,-1) and (3/2,2)-(0,2) = (3/2,0), cross
  // 3/2, dot 0: 90 degrees; at v0 90 degrees. The angles sum to 255.96 degrees, not 180.
  BezierTriangle q = linear_triangle(Point2(0, 0), Point2(2, 0), Point2(0, 2), 2);
  q.at(0, 1, 1) = Point2(Rational(3, 2), 2);
  const auto c = corner_angle_cots(q);
  REQUIRE((c[0] && c[1] && c[2]));
  CHECK(*c[0] == 0);
  CHECK(*c[1] == Rational(1, 4));
  CHECK(*c[2] == 0);
  CHECK(*smallest_corner_angle_cot(q) == Rational(1, 4));
  // Pull p011 past the line of v1's other leg: at v1 the legs (1, 0) - (2, 0) and p011 - v1
  // become parallel (cross 0), then folded: no interior angle.
  q.at(0, 1, 1) = Point2(3, 0);
  CHECK_FALSE(corner_angle_cots(q)[1].has_value());
  CHECK_FALSE(smallest_corner_angle_cot(q).has_value());
  // A clockwise triangle has no interior angle at any corner.
  const auto cw = corner_angle_cots(linear_triangle(Point2(0, 0), Point2(0, 1), Point2(1, 0), 2));
  CHECK_FALSE((cw[0] || cw[1] || cw[2]));
  // Perturbed nets with unrelated denominators: each cot is dot / cross of the legs taken in
  // Rationals, and the smallest angle's cot is the largest of those that exist.
  std::mt19937 rng(41);
  for (int k = 0; k < 200; ++k) {
    BezierTriangle r = linear_triangle(Point2(0, 0), Point2(3, 0), Point2(1, 2), 3);
    for (Point2& p : r.net)
      p += Point2(Rational(static_cast<long>(rng() % 201) - 100, static_cast<long>(rng() % 97) + 150),
                  Rational(static_cast<long>(rng() % 201) - 100, static_cast<long>(rng() % 89) + 150));
    const auto got = corner_angle_cots(r);
    const std::array<std::array<Point2, 3>, 3> legs{{{r.at(3, 0, 0), r.at(2, 1, 0), r.at(2, 0, 1)},
                                                    {r.at(0, 3, 0), r.at(0, 2, 1), r.at(1, 2, 0)},
                                                    {r.at(0, 0, 3), r.at(1, 0, 2), r.at(0, 1, 2)}}};
    std::optional<Rational> worst;
    bool all = true;
    for (std::size_t c = 0; c < 3; ++c) {
      const Point2 a = legs[c][1] - legs[c][0], b = legs[c][2] - legs[c][0];
      const Rational area = cross(a, b);
      REQUIRE(got[c].has_value() == (area > 0));
      if (area > 0) {
        CHECK(*got[c] == dot(a, b) / area);
        if (!worst || *got[c] > *worst) worst = got[c];
      } else {
        all = false;
      }
    }
    CHECK(smallest_corner_angle_cot(r) == (all ? worst : std::nullopt));
  }
  // Straight triangles, short (the fixed-width route) and with 140-bit coordinates (beyond
  // it: the Integer route): the largest cot of the three corners, nullopt when clockwise.
  for (int k = 0; k < 200; ++k) {
    const Integer wide = k % 2 == 0 ? Integer(1) : Integer(1) << 140;
    const auto coordinate = [&] {
      return Rational(Integer(static_cast<long>(rng() % 2001) - 1000) * wide, static_cast<long>(rng() % 64) + 1);
    };
    const Point2 a(coordinate(), coordinate()), b(coordinate(), coordinate()), c(coordinate(), coordinate());
    const Rational area = cross(b - a, c - a);
    CAPTURE(k);
    if (area <= 0) {
      CHECK_FALSE(smallest_corner_angle_cot(a, b, c).has_value());
      continue;
    }
    const Rational cots[3] = {dot(b - a, c - a) / area, dot(c - b, a - b) / area, dot(a - c, b - c) / area};
    CHECK(*smallest_corner_angle_cot(a, b, c) == std::max({cots[0], cots[1], cots[2]}));
    CHECK(*smallest_corner_angle_cot(linear_triangle(a, b, c, 2)) == std::max({cots[0], cots[1], cots[2]}));
  }
}
