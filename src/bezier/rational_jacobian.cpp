// bezier/rational_jacobian.hpp: D as the triple product n^2 det[H_0, H_1, H_2], N_u and
// N_v by the quotient rule's numerators. Every product is taken on integers in the scaled
// Bernstein form c_g = C(d; g) b_g (the coefficients of the barycentric monomials
// u0^i u1^j u2^k, triangle_product.hpp): there a product is a plain convolution and a sum
// is a sum, so no Rational (and no gcd) appears between the homogeneous net and the
// finished polynomial, which is divided once per coefficient by C(d; g) and its scale.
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

// C(d; g) by storage index g (the product table of degrees d and 0 holds them).
const std::vector<Integer>& multinomials(int d) { return product_table(d, 0).result_multinomial; }

// A polynomial of degree `degree` in the scaled Bernstein form: c_g = C(d; g) b_g times the
// scale of the homogeneous net it was built from (kept by the caller).
struct Monomials {
  int degree = 0;
  std::vector<Integer> c;
};

using IntegerNet = BernsteinTriangle<Integer>;

// The scaled form of an integer net (the homogeneous net's common denominator already in it).
Monomials monomials(const IntegerNet& s) {
  const std::vector<Integer>& m = multinomials(s.degree);
  Monomials out{s.degree, {}};
  out.c.reserve(s.net.size());
  for (std::size_t g = 0; g < s.net.size(); ++g) out.c.push_back(s.net[g] * m[g]);
  return out;
}

// Entries (ijk + e_l) of a degree-n net: the degree-(n-1) net H_l (one de Casteljau step at
// corner l, which only selects entries). n (H_0 - H_2) and n (H_1 - H_2) are the derivative
// nets along u and v of jacobian.hpp's reference triangle.
IntegerNet shifted(const IntegerNet& a, int l) {
  const int m = a.degree - 1;
  IntegerNet out{m, {}};
  out.net.reserve(triangle_net_size(m));
  for (int i = m; i >= 0; --i)
    for (int j = m - i; j >= 0; --j) out.net.push_back(a.at(i + (l == 0 ? 1 : 0), j + (l == 1 ? 1 : 0), 0));
  return out;
}

IntegerNet derivative(const IntegerNet& a, bool along_v) {
  IntegerNet d = shifted(a, along_v ? 1 : 0);
  const IntegerNet corner2 = shifted(a, 2);
  for (std::size_t g = 0; g < d.net.size(); ++g) d.net[g] = a.degree * (d.net[g] - corner2.net[g]);
  return d;
}

// The product: a convolution of monomial coefficients (the table's index triples).
Monomials operator*(const Monomials& a, const Monomials& b) {
  const ProductTable& table = product_table(a.degree, b.degree);
  Monomials out{a.degree + b.degree, std::vector<Integer>(triangle_net_size(a.degree + b.degree))};
  for (const ProductTerm& t : table.terms)
    mpz_addmul(out.c[t.g].backend().data(), a.c[t.r].backend().data(), b.c[t.s].backend().data());
  return out;
}

// a * a, each unordered pair of indices once (about half the products of a * a).
Monomials squared(const Monomials& a) {
  Monomials out{2 * a.degree, std::vector<Integer>(triangle_net_size(2 * a.degree))};
  add_symmetric_products(product_table(a.degree, a.degree), out.c, [&](Integer& g, std::size_t r, std::size_t s) {
    mpz_addmul(g.backend().data(), a.c[r].backend().data(), a.c[s].backend().data());
  });
  return out;
}

// a + f b for nets of one degree.
Monomials combined(Monomials a, const Monomials& b, const Integer& f) {
  for (std::size_t g = 0; g < a.c.size(); ++g) mpz_addmul(a.c[g].backend().data(), f.backend().data(), b.c[g].backend().data());
  return a;
}

Monomials operator-(const Monomials& a, const Monomials& b) { return combined(a, b, Integer(-1)); }
Monomials operator+(const Monomials& a, const Monomials& b) { return combined(a, b, Integer(1)); }

// The Bernstein net of m / scale.
Scalar bernstein(const Monomials& m, const Integer& scale) {
  const std::vector<Integer>& mult = multinomials(m.degree);
  Scalar out{m.degree, {}};
  out.net.reserve(m.c.size());
  for (std::size_t g = 0; g < m.c.size(); ++g) out.net.emplace_back(m.c[g], mult[g] * scale);
  return out;
}

// (u0 + u1 + u2)^k = 1 has the scaled coefficients C(k; g): the product with it is the
// degree elevation by k.
Monomials elevated(const Monomials& m, int degree) {
  if (m.degree == degree) return m;
  return m * Monomials{degree - m.degree, multinomials(degree - m.degree)};
}

// m / scale as Bernstein integers b_g = c_g cofactor_g over common_multiple * scale
// (cofactor_g = common_multiple / C(d; g), triangle_product.hpp).
std::pair<BernsteinTriangle<Integer>, Integer> bernstein_integers(const Monomials& m, const Integer& scale) {
  const ProductTable& table = product_table(m.degree, 0);
  BernsteinTriangle<Integer> net{m.degree, {}};
  net.net.reserve(m.c.size());
  for (std::size_t g = 0; g < m.c.size(); ++g) net.net.push_back(m.c[g] * table.cofactor[g]);
  return {std::move(net), table.common_multiple * scale};
}

// Entries and scale divided by their gcd: the scale is then the lcm of the entries' reduced
// denominators, exactly the nets integer_quotient_nets / integer_polynomial_net give.
IntegerJacobianNets reduced(BernsteinTriangle<Integer> det, BernsteinTriangle<Integer> q, Integer scale) {
  Integer g = scale;
  for (const BernsteinTriangle<Integer>* n : {&det, &q})
    for (const Integer& v : n->net) {
      if (g == 1) break;
      if (v != 0) g = boost::multiprecision::gcd(g, v);
    }
  if (g != 1) {
    for (BernsteinTriangle<Integer>* n : {&det, &q})
      for (Integer& v : n->net) mpz_divexact(v.backend().data(), v.backend().data(), g.backend().data());
    mpz_divexact(scale.backend().data(), scale.backend().data(), g.backend().data());
  }
  return {std::move(det), std::move(q), Rational(scale)};
}

// numerator / denominator (each over its positive scale) at the higher degree, one scale.
IntegerJacobianNets quotient_nets(const Monomials& num, const Integer& num_scale, const Monomials& den,
                                  const Integer& den_scale) {
  const int d = std::max(num.degree, den.degree);
  auto [a, sa] = bernstein_integers(elevated(num, d), num_scale);
  auto [b, sb] = bernstein_integers(elevated(den, d), den_scale);
  const Integer common = boost::multiprecision::lcm(sa, sb);
  const Integer fa = common / sa, fb = common / sb;
  if (fa != 1) for (Integer& v : a.net) v *= fa;
  if (fb != 1) for (Integer& v : b.net) v *= fb;
  return reduced(std::move(b), std::move(a), common);
}

// The homogeneous net's common denominator L: every net linear in h (components, H_l,
// derivatives) has integer entries times L, a form of homogeneous degree k gets L^k.
Integer homogeneous_scale(const BernsteinTriangle<HomogeneousPoint>& h) {
  const Scalar x = component(h, 0), y = component(h, 1), w = component(h, 2);
  return common_denominator({&x, &y, &w});
}

// The homogeneous net times its common denominator `scale`: integer x, y and w nets.
HomogeneousIntegers scaled_components(const BernsteinTriangle<HomogeneousPoint>& h, const Integer& scale) {
  return {times(component(h, 0), scale), times(component(h, 1), scale), times(component(h, 2), scale)};
}

Monomials as_monomials(const BernsteinTriangle<Integer>& scaled) { return {scaled.degree, scaled.net}; }

// D = n^2 H_0 . (H_1 x H_2) of the homogeneous net (degree n >= 1), times scale^3.
Monomials det_monomials(const HomogeneousIntegers& h) {
  const int n = h[0].degree;
  std::array<std::array<Monomials, 3>, 3> H;  // H[l][c]: component c of H_l
  for (int l = 0; l < 3; ++l)
    for (std::size_t c = 0; c < 3; ++c) H[static_cast<std::size_t>(l)][c] = monomials(shifted(h[c], l));
  const auto& H0 = H[0];
  const auto& H1 = H[1];
  const auto& H2 = H[2];
  const Monomials cx = H1[1] * H2[2] - H1[2] * H2[1];
  const Monomials cy = H1[2] * H2[0] - H1[0] * H2[2];
  const Monomials cw = H1[0] * H2[1] - H1[1] * H2[0];
  Monomials d = H0[0] * cx + H0[1] * cy + H0[2] * cw;
  const Integer n2 = Integer(n) * n;
  for (Integer& v : d.c) v *= n2;
  return d;
}

// N_u = X_u w - X w_u and N_v likewise, x and y components, times scale^2.
struct NormalMonomials {
  std::array<Monomials, 2> u, v;
};
NormalMonomials normal_monomials(const HomogeneousIntegers& h) {
  const IntegerNet& W = h[2];
  const Monomials mw = monomials(W), mwu = monomials(derivative(W, false)), mwv = monomials(derivative(W, true));
  NormalMonomials out;
  for (std::size_t c = 0; c < 2; ++c) {
    const Monomials m = monomials(h[c]);
    out.u[c] = monomials(derivative(h[c], false)) * mw - m * mwu;
    out.v[c] = monomials(derivative(h[c], true)) * mw - m * mwv;
  }
  return out;
}

// a |N_u|^2 - 2 b N_u . N_v + c |N_v|^2 over the integers: the metric times 2 K, K the common
// denominator of (a, 2b, c); the value is the result over 2 K scale^4 (second). Per
// component, with f = K (a, -2b, c),
//     f0 N_u^2 + f1 N_u N_v + f2 N_v^2 = ((2 f0 - f1) N_u^2 + f1 (N_u + N_v)^2 + (2 f2 - f1) N_v^2) / 2:
// three squares (each about half a product) instead of three products.
std::pair<Monomials, Integer> metric_monomials(const HomogeneousIntegers& h, const Integer& s, const Rational& a,
                                               const Rational& b, const Rational& c) {
  const NormalMonomials n = normal_monomials(h);
  const std::array<Rational, 3> metric{a, Rational(-2) * b, c};
  Integer k = 1;
  for (const Rational& m : metric) k = boost::multiprecision::lcm(k, denominator_of(m));
  std::array<Integer, 3> f;
  for (std::size_t i = 0; i < 3; ++i) f[i] = numerator_of(metric[i]) * (k / denominator_of(metric[i]));
  const Integer fu = 2 * f[0] - f[1], fv = 2 * f[2] - f[1];
  const auto component_part = [&](std::size_t i) {
    const Monomials& nu = n.u[i];
    const Monomials& nv = n.v[i];
    Monomials part = squared(nu);
    for (Integer& v : part.c) v *= fu;
    return combined(combined(std::move(part), squared(nu + nv), f[1]), squared(nv), fv);
  };
  return {component_part(0) + component_part(1), 2 * k * s * s * s * s};
}

BernsteinTriangle<HomogeneousPoint> checked_net(const RationalBezierTriangle& t, const char* what) {
  require_rational_triangle(t, what);
  if (t.degree() < 1) throw InputError(std::string(what) + ": a degree-0 triangle has no Jacobian");
  return homogeneous_net(t);
}

}  // namespace

RationalJacobianPolynomials rational_jacobian_polynomials(const RationalBezierTriangle& t, bool with_mips) {
  const BernsteinTriangle<HomogeneousPoint> hr = checked_net(t, "rational_jacobian_polynomials");
  const Integer s = homogeneous_scale(hr);
  const HomogeneousIntegers h = scaled_components(hr, s);
  RationalJacobianPolynomials out;
  const Monomials d = det_monomials(h);
  const Monomials w = monomials(h[2]);
  out.det = bernstein(d, s * s * s);
  out.weight_cube = bernstein(w * w * w, s * s * s);
  if (!with_mips) return out;
  out.weight_det = bernstein(w * d, s * s * s * s);
  // Qn = |N_u|^2 - N_u . N_v + |N_v|^2: the metric (1, 1/2, 1) of the equilateral triangle.
  const auto [q, q_scale] = metric_monomials(h, s, Rational(1), Rational(1, 2), Rational(1));
  out.q = bernstein(q, q_scale);
  return out;
}

RationalJacobianFactors rational_jacobian_factors(const RationalBezierTriangle& t) {
  RationalJacobianFactors f;
  const BernsteinTriangle<HomogeneousPoint> h = checked_net(with_integer_homogeneous_net(t), "rational_jacobian_factors");
  f.scale = homogeneous_scale(h);
  f.homogeneous = scaled_components(h, f.scale);
  Monomials d = det_monomials(f.homogeneous);
  Monomials w = monomials(f.homogeneous[2]);
  f.det_scaled = {d.degree, std::move(d.c)};
  f.weight_scaled = {w.degree, std::move(w.c)};
  return f;
}

RationalQuotientNets rational_quotient_nets(const RationalJacobianFactors& f, bool with_mips) {
  const Integer& s = f.scale;
  const Integer s3 = s * s * s;
  const Monomials d = as_monomials(f.det_scaled), w = as_monomials(f.weight_scaled);
  const Monomials w3 = w * w * w;
  RationalQuotientNets out;
  out.det = rational_det_net(f);
  out.det_over_cube = quotient_nets(d, s3, w3, s3);  // as rational_det_over_cube_nets, w^3 shared
  out.cube_over_det = quotient_nets(w3, s3, d, s3);
  if (with_mips) {
    const auto [q, q_scale] = metric_monomials(f.homogeneous, s, Rational(1), Rational(1, 2), Rational(1));
    out.mips = quotient_nets(q, q_scale, w * d, s3 * s);
  }
  return out;
}

IntegerJacobianNets rational_det_over_cube_nets(const RationalJacobianFactors& f) {
  const Integer s3 = f.scale * f.scale * f.scale;
  const Monomials w = as_monomials(f.weight_scaled);
  return quotient_nets(as_monomials(f.det_scaled), s3, w * w * w, s3);
}

IntegerJacobianNets rational_det_net(const RationalJacobianFactors& f) {
  auto [det, det_scale] = bernstein_integers(as_monomials(f.det_scaled), f.scale * f.scale * f.scale);
  return reduced(std::move(det), {}, std::move(det_scale));
}

IntegerJacobianNets rational_metric_quotient_nets(const RationalJacobianFactors& f, const Rational& a,
                                                  const Rational& b, const Rational& c, const Rational& det_factor) {
  const Integer& s = f.scale;
  const auto [q, q_scale] = metric_monomials(f.homogeneous, s, a, b, c);
  Monomials wd = as_monomials(f.weight_scaled) * as_monomials(f.det_scaled);
  const Integer k = numerator_of(det_factor);
  if (k != 1) for (Integer& v : wd.c) v *= k;
  return quotient_nets(q, q_scale, wd, s * s * s * s * denominator_of(det_factor));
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
