// bezier/rational_jacobian.hpp: D as the triple product n^2 det[H_0, H_1, H_2], N_u and
// N_v by the quotient rule's numerators, all products by bezier/triangle_product.hpp.
#include "certmesh/bezier/rational_jacobian.hpp"

#include <boost/multiprecision/integer.hpp>

namespace certmesh {

namespace {

using Scalar = BernsteinTriangle<Rational>;

// The coordinate `c` (0: x, 1: y, 2: w) of a homogeneous net.
Scalar component(const BernsteinTriangle<HomogeneousPoint>& h, int c) {
  Scalar s{h.degree, {}};
  s.net.reserve(h.net.size());
  for (const HomogeneousPoint& p : h.net) s.net.push_back(c == 0 ? p.x : c == 1 ? p.y : p.w);
  return s;
}

// H_l: the degree-(n-1) net h_(ijk + e_l), one de Casteljau step at corner l.
BernsteinTriangle<HomogeneousPoint> shifted(const BernsteinTriangle<HomogeneousPoint>& h, int l) {
  return de_casteljau_step(h, bary_corner(l));
}

Scalar sum(const Scalar& a, const Scalar& b, const Rational& sb = Rational(1)) {
  Scalar s = a;
  for (std::size_t g = 0; g < s.net.size(); ++g) s.net[g] += sb * b.net[g];
  return s;
}

Scalar scaled(Scalar a, const Rational& f) {
  for (Rational& v : a.net) v *= f;
  return a;
}


// Derivative nets along u and v (jacobian.hpp's R) of the scalar pair (a, b), as a Point2
// net so that derivative_u / derivative_v do the work.
std::pair<Scalar, Scalar> derivative(const Scalar& a, const Scalar& b, bool along_v) {
  BezierTriangle pair{a.degree, {}};
  for (std::size_t g = 0; g < a.net.size(); ++g) pair.net.emplace_back(a.net[g], b.net[g]);
  const BezierTriangle d = along_v ? derivative_v(pair) : derivative_u(pair);
  std::pair<Scalar, Scalar> out{{d.degree, {}}, {d.degree, {}}};
  for (const Point2& p : d.net) {
    out.first.net.push_back(p.x);
    out.second.net.push_back(p.y);
  }
  return out;
}

Integer common_denominator(const std::vector<const Scalar*>& nets) {
  Integer common = 1;
  for (const Scalar* s : nets)
    for (const Rational& v : s->net) {
      const Integer den = denominator_of(v);
      if (den != 1) common = boost::multiprecision::lcm(common, den);
    }
  return common;
}

BernsteinTriangle<Integer> times(const Scalar& s, const Integer& common) {
  BernsteinTriangle<Integer> out{s.degree, {}};
  out.net.reserve(s.net.size());
  for (const Rational& v : s.net) out.net.push_back(numerator_of(v) * (common / denominator_of(v)));
  return out;
}

}  // namespace

namespace {

// The Bernstein product on integers: both nets over their common denominators, the raw
// product of triangle_product.hpp (binomial weights), then one division per coefficient.
// Exactly bernstein_product's values, without a gcd in the inner loop.
Scalar product(const Scalar& a, const Scalar& b) {
  const Integer da = common_denominator({&a}), db = common_denominator({&b});
  const BernsteinTriangle<Integer> ia = times(a, da), ib = times(b, db);
  const std::vector<Integer> raw =
      bernstein_product_raw<Integer>(ia, ib, [](const Integer& x, const Integer& y) { return x * y; });
  const ProductTable& table = product_table(a.degree, b.degree);
  const Integer dab = da * db;
  Scalar out{a.degree + b.degree, {}};
  out.net.reserve(raw.size());
  for (std::size_t g = 0; g < raw.size(); ++g) out.net.emplace_back(raw[g], table.result_multinomial[g] * dab);
  return out;
}

// D = n^2 H_0 . (H_1 x H_2) of the homogeneous net h (degree n >= 1).
Scalar det_net(const BernsteinTriangle<HomogeneousPoint>& h) {
  const int n = h.degree;
  std::array<std::array<Scalar, 3>, 3> H;  // H[l][c]: component c of H_l
  for (int l = 0; l < 3; ++l)
    for (int c = 0; c < 3; ++c) H[static_cast<std::size_t>(l)][static_cast<std::size_t>(c)] = component(shifted(h, l), c);
  const auto& H0 = H[0];
  const auto& H1 = H[1];
  const auto& H2 = H[2];
  const Scalar cx = sum(product(H1[1], H2[2]), product(H1[2], H2[1]), Rational(-1));
  const Scalar cy = sum(product(H1[2], H2[0]), product(H1[0], H2[2]), Rational(-1));
  const Scalar cw = sum(product(H1[0], H2[1]), product(H1[1], H2[0]), Rational(-1));
  return scaled(sum(sum(product(H0[0], cx), product(H0[1], cy)), product(H0[2], cw)), Rational(n) * Rational(n));
}

// a |N_u|^2 - 2 b N_u . N_v + c |N_v|^2 with N_u = X_u w - X w_u, N_v likewise (degree 2n - 1).
Scalar metric_numerator(const BernsteinTriangle<HomogeneousPoint>& h, const Rational& a, const Rational& b,
                        const Rational& c) {
  const Scalar X = component(h, 0), Y = component(h, 1), W = component(h, 2);
  const auto [Xu, Yu] = derivative(X, Y, false);
  const auto [Xv, Yv] = derivative(X, Y, true);
  const Scalar Wu = derivative(W, W, false).first, Wv = derivative(W, W, true).first;
  const Scalar nux = sum(product(Xu, W), product(X, Wu), Rational(-1));
  const Scalar nuy = sum(product(Yu, W), product(Y, Wu), Rational(-1));
  const Scalar nvx = sum(product(Xv, W), product(X, Wv), Rational(-1));
  const Scalar nvy = sum(product(Yv, W), product(Y, Wv), Rational(-1));
  const Scalar uu = sum(product(nux, nux), product(nuy, nuy));
  const Scalar uv = sum(product(nux, nvx), product(nuy, nvy));
  const Scalar vv = sum(product(nvx, nvx), product(nvy, nvy));
  return sum(sum(scaled(uu, a), uv, Rational(-2) * b), vv, c);
}

BernsteinTriangle<HomogeneousPoint> checked_net(const RationalBezierTriangle& t, const char* what) {
  require_rational_triangle(t, what);
  if (t.degree() < 1) throw InputError(std::string(what) + ": a degree-0 triangle has no Jacobian");
  return homogeneous_net(t);
}

}  // namespace

RationalJacobianPolynomials rational_jacobian_polynomials(const RationalBezierTriangle& t, bool with_mips) {
  const BernsteinTriangle<HomogeneousPoint> h = checked_net(t, "rational_jacobian_polynomials");
  RationalJacobianPolynomials out;
  out.det = det_net(h);
  const Scalar W = component(h, 2);
  out.weight_cube = product(product(W, W), W);
  if (!with_mips) return out;
  out.weight_det = product(W, out.det);
  // Qn = |N_u|^2 - N_u . N_v + |N_v|^2: the metric (1, 1/2, 1) of the equilateral triangle.
  out.q = metric_numerator(h, Rational(1), Rational(1, 2), Rational(1));
  return out;
}

BernsteinTriangle<Rational> rational_metric_numerator(const RationalBezierTriangle& t, const Rational& a,
                                                      const Rational& b, const Rational& c) {
  return metric_numerator(checked_net(t, "rational_metric_numerator"), a, b, c);
}

BernsteinTriangle<Rational> rational_weight_det(const RationalBezierTriangle& t) {
  const BernsteinTriangle<HomogeneousPoint> h = checked_net(t, "rational_weight_det");
  return product(component(h, 2), det_net(h));
}

IntegerJacobianNets integer_quotient_nets(const Scalar& numerator, const Scalar& denominator) {
  require_triangle_net(numerator, "integer_quotient_nets");
  require_triangle_net(denominator, "integer_quotient_nets");
  const int d = std::max(numerator.degree, denominator.degree);
  const Scalar a = elevate_to(numerator, d), b = elevate_to(denominator, d);
  const Integer common = common_denominator({&a, &b});
  return {times(b, common), times(a, common), Rational(common)};
}

IntegerJacobianNets integer_polynomial_net(const Scalar& det) {
  require_triangle_net(det, "integer_polynomial_net");
  const Integer common = common_denominator({&det});
  return {times(det, common), {}, Rational(common)};
}

}  // namespace certmesh
