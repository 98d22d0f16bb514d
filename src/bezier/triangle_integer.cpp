// Integer forms of hot Bézier-triangle constructions (step 4 of Sec. 5.2 builds one triangle
// per mesh element): barycentric_of (barycentric.hpp), linear_triangle (triangle_ops.hpp) and
// the subtriangle of a map (triangle_subdivision.hpp). They keep every value over one common
// denominator, so the
// de Casteljau combinations are integer multiply-adds and each output value is reduced once;
// general Rational arithmetic would take a gcd at every operation (DESIGN.md "Cost"). The
// results are the same exact (canonical) Rationals as the generic formulas give.
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/bezier/triangle_subdivision.hpp"
#include "certmesh/exact/bits.hpp"

#include <sstream>
#include <string>

namespace certmesh {

namespace {

// A degree-d net of points over one denominator: point m = (x[m], y[m]) / den.
struct IntegerNet {
  int degree = 0;
  std::vector<Integer> x, y;
  Integer den;
};

IntegerNet integer_net(const BezierTriangle& p) {
  std::vector<const Rational*> values;
  values.reserve(2 * p.net.size());
  for (const Point2& q : p.net) values.push_back(&q.x);
  for (const Point2& q : p.net) values.push_back(&q.y);
  CommonDenominator c = common_denominator_of(values);
  IntegerNet n;
  n.degree = p.degree;
  n.x.assign(c.num.begin(), c.num.begin() + static_cast<std::ptrdiff_t>(p.net.size()));
  n.y.assign(c.num.begin() + static_cast<std::ptrdiff_t>(p.net.size()), c.num.end());
  n.den = std::move(c.den);
  return n;
}

// Barycentrics (u0, u1, u2) = (w0, w1, w2) / den.
struct IntegerBary {
  Integer w[3];
  Integer den;
};

IntegerBary integer_bary(const Bary& u) {
  CommonDenominator c = common_denominator_of({&u[0], &u[1], &u[2]});
  return {{std::move(c.num[0]), std::move(c.num[1]), std::move(c.num[2])}, std::move(c.den)};
}

// One de Casteljau step (triangle_ops.hpp) on numerators: the denominator is multiplied by
// u's.
IntegerNet step(const IntegerNet& p, const IntegerBary& u) {
  const int d = p.degree - 1;
  IntegerNet q;
  q.degree = d;
  q.x.resize(triangle_net_size(d));
  q.y.resize(triangle_net_size(d));
  std::size_t m = 0;
  for (int i = d; i >= 0; --i)
    for (int j = d - i; j >= 0; --j, ++m) {
      const std::size_t a = triangle_net_index(p.degree, i + 1, j), b = triangle_net_index(p.degree, i, j + 1),
                        c = triangle_net_index(p.degree, i, j);
      assign_weighted_sum(q.x[m], u.w, p.x[a], p.x[b], p.x[c]);
      assign_weighted_sum(q.y[m], u.w, p.y[a], p.y[b], p.y[c]);
    }
  q.den = p.den * u.den;
  return q;
}

}  // namespace

void require_subtriangle_corners(const std::array<Bary, 3>& corners) {
  for (const Bary& c : corners)
    if (c[0] + c[1] + c[2] != 1)
      throw InputError("subtriangle: barycentric corner (" + c[0].str() + ", " + c[1].str() + ", " +
                       c[2].str() + ") does not sum to 1");
  if (sign_of(bary_area_ratio(corners)) == 0)
    throw InputError("subtriangle: the sub-triangle corners are collinear (degenerate sub-triangle)");
}

Bary barycentric_of(const Point2& p, const std::array<Point2, 3>& tri) {
  // Over the common denominator D of the four points the cross products are integers / D^2,
  // and D^2 cancels in each ratio.
  const CommonDenominator c =
      common_denominator_of({&tri[0].x, &tri[0].y, &tri[1].x, &tri[1].y, &tri[2].x, &tri[2].y, &p.x, &p.y});
  const auto& v = c.num;
  const Integer ux = v[2] - v[0], uy = v[3] - v[1], wx = v[4] - v[0], wy = v[5] - v[1];
  const Integer px = v[6] - v[0], py = v[7] - v[1];
  const Integer area = ux * wy - uy * wx;
  if (area == 0) {
    std::ostringstream msg;
    msg << "barycentric_of: the domain triangle " << tri[0] << ", " << tri[1] << ", " << tri[2]
        << " is degenerate (zero area)";
    throw InputError(msg.str());
  }
  const Integer c1 = px * wy - py * wx, c2 = ux * py - uy * px;
  return {Rational(area - c1 - c2, area), Rational(c1, area), Rational(c2, area)};
}

BezierTriangle linear_triangle(const Point2& a, const Point2& b, const Point2& c, int n) {
  if (n < 1) throw InputError("linear_triangle: degree " + std::to_string(n) + " is below 1");
  // (i a + j b + k c) / n with a, b, c over their common denominator D per axis.
  const CommonDenominator cx = common_denominator_of({&a.x, &b.x, &c.x});
  const CommonDenominator cy = common_denominator_of({&a.y, &b.y, &c.y});
  const Integer dx = cx.den * n, dy = cy.den * n;
  BezierTriangle t{n, {}};
  t.net.reserve(triangle_net_size(n));
  Integer sx, sy;
  for (int i = n; i >= 0; --i)
    for (int j = n - i; j >= 0; --j) {
      const int k = n - i - j;
      if (i == n || j == n || k == n) {  // the corners themselves
        t.net.push_back(i == n ? a : (j == n ? b : c));
        continue;
      }
      const Integer w[3] = {Integer(i), Integer(j), Integer(k)};
      assign_weighted_sum(sx, w, cx.num[0], cx.num[1], cx.num[2]);
      assign_weighted_sum(sy, w, cy.num[0], cy.num[1], cy.num[2]);
      t.net.emplace_back(Rational(sx, dx), Rational(sy, dy));
    }
  return t;
}

bool is_identity_on(const BezierTriangle& t, const std::array<Point2, 3>& domain) {
  const int n = t.degree;
  if (n < 1 || t.net.size() != triangle_net_size(n)) return false;
  const Point2 &a = domain[0], &b = domain[1], &c = domain[2];
  std::size_t g = 0;
  // net order as in linear_triangle; a curved edge usually differs early along edge 0
  for (int i = n; i >= 0; --i)
    for (int j = n - i; j >= 0; --j, ++g) {
      const int k = n - i - j;
      const Point2& q = t.net[g];
      if (i == n || j == n || k == n) {
        if (q != (i == n ? a : (j == n ? b : c))) return false;
        continue;
      }
      // n q == i a + j b + k c, division free
      const Rational ri(i), rj(j), rk(k), rn(n);
      if (q.x * rn != ri * a.x + rj * b.x + rk * c.x || q.y * rn != ri * a.y + rj * b.y + rk * c.y) return false;
    }
  return true;
}

BezierTriangle subtriangle(const BezierTriangle& p, const std::array<Bary, 3>& corners) {
  require_triangle_net(p, "subtriangle");
  require_subtriangle_corners(corners);
  const int n = p.degree;
  const IntegerBary u[3] = {integer_bary(corners[0]), integer_bary(corners[1]), integer_bary(corners[2])};
  BezierTriangle q{n, std::vector<Point2>(triangle_net_size(n))};
  // The blossom b(a^i, b^j, c^k) (generic subtriangle), every level on numerators.
  IntegerNet after_a = integer_net(p);
  for (int i = 0; i <= n; ++i) {
    IntegerNet after_b = after_a;
    for (int j = 0; j <= n - i; ++j) {
      IntegerNet v = after_b;
      while (v.degree > 0) v = step(v, u[2]);
      q.at(i, j, n - i - j) = Point2(Rational(v.x[0], v.den), Rational(v.y[0], v.den));
      if (j < n - i) after_b = step(after_b, u[1]);
    }
    if (i < n) after_a = step(after_a, u[0]);
  }
  return q;
}

}  // namespace certmesh
