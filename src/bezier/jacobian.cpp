// bezier/jacobian.hpp. The map is first scaled to integer control points (an exact
// similarity by the common denominator L), so every product below is an Integer one; the
// scale L^2, the factor n^2 of the derivatives and the multinomial denominators are
// folded into one rational scale at the end.
#include "certmesh/bezier/jacobian.hpp"

#include <boost/multiprecision/integer.hpp>

namespace certmesh {

namespace {

struct IntVec {
  Integer x, y;
};

void require_map(const BezierTriangle& p, const char* what) {
  require_triangle_net(p, what);
  if (p.degree < 1) throw InputError(std::string(what) + ": a degree-0 triangle has no Jacobian");
}

template <class V, class Diff>
BernsteinTriangle<V> derivative_net(const BernsteinTriangle<V>& p, bool along_v, Diff diff) {
  const int m = p.degree - 1;
  BernsteinTriangle<V> d{m, {}};
  d.net.reserve(triangle_net_size(m));
  for (int i = m; i >= 0; --i)
    for (int j = m - i; j >= 0; --j) {
      const int k = m - i - j;
      d.net.push_back(diff(along_v ? p.at(i, j + 1, k) : p.at(i + 1, j, k), p.at(i, j, k + 1)));
    }
  return d;
}

}  // namespace

BezierTriangle derivative_u(const BezierTriangle& p) {
  require_map(p, "derivative_u");
  const Rational n(p.degree);
  return derivative_net(p, false, [&](const Point2& a, const Point2& b) { return n * (a - b); });
}

BezierTriangle derivative_v(const BezierTriangle& p) {
  require_map(p, "derivative_v");
  const Rational n(p.degree);
  return derivative_net(p, true, [&](const Point2& a, const Point2& b) { return n * (a - b); });
}

IntegerJacobianNets integer_jacobian_nets(const BezierTriangle& p) {
  require_map(p, "integer_jacobian_nets");
  Integer common = 1;
  for (const Point2& c : p.net) {
    common = boost::multiprecision::lcm(common, denominator_of(c.x));
    common = boost::multiprecision::lcm(common, denominator_of(c.y));
  }
  BernsteinTriangle<IntVec> ip{p.degree, {}};
  ip.net.reserve(p.net.size());
  for (const Point2& c : p.net)
    ip.net.push_back({numerator_of(c.x) * (common / denominator_of(c.x)),
                      numerator_of(c.y) * (common / denominator_of(c.y))});
  const auto diff = [](const IntVec& a, const IntVec& b) { return IntVec{a.x - b.x, a.y - b.y}; };
  const BernsteinTriangle<IntVec> du = derivative_net(ip, false, diff);
  const BernsteinTriangle<IntVec> dv = derivative_net(ip, true, diff);

  // Pair the two derivatives at each index so that one pass gives both det and Q.
  struct Pair {
    const IntVec* u;
    const IntVec* v;
  };
  BernsteinTriangle<Pair> duv{du.degree, {}};
  for (std::size_t r = 0; r < du.net.size(); ++r) duv.net.push_back({&du.net[r], &dv.net[r]});

  std::vector<Integer> det = bernstein_product_raw<Integer>(duv, duv, [](const Pair& a, const Pair& b) {
    return a.u->x * b.v->y - a.u->y * b.v->x;
  });
  std::vector<Integer> q = bernstein_product_raw<Integer>(duv, duv, [](const Pair& a, const Pair& b) {
    return a.u->x * (b.u->x - b.v->x) + a.u->y * (b.u->y - b.v->y) + a.v->x * b.v->x + a.v->y * b.v->y;
  });
  const ProductTable& table = product_table(du.degree, du.degree);
  for (std::size_t g = 0; g < det.size(); ++g) {
    det[g] *= table.cofactor[g];
    q[g] *= table.cofactor[g];
  }
  const int d = 2 * du.degree;
  const Integer n2 = Integer(p.degree) * p.degree;
  return {{d, std::move(det)}, {d, std::move(q)}, Rational(table.common_multiple * common * common, n2)};
}

JacobianPolynomials jacobian_polynomials(const BezierTriangle& p) {
  IntegerJacobianNets in = integer_jacobian_nets(p);
  JacobianPolynomials out{{in.det.degree, {}}, {in.q.degree, {}}};
  for (const Integer& c : in.det.net) out.det.net.push_back(Rational(c) / in.scale);
  for (const Integer& c : in.q.net) out.q.net.push_back(Rational(c) / in.scale);
  return out;
}

}  // namespace certmesh
