// bezier/rational_jacobian.hpp: D as the triple product n^2 det[H_0, H_1, H_2], N_u and
// N_v by the quotient rule's numerators, every product on integers in the scaled Bernstein
// form of scaled_monomials.hpp (fixed width first, GMP where the bounds leave it).
#include "certmesh/bezier/rational_jacobian.hpp"

#include "scaled_monomials.hpp"

#include <boost/multiprecision/integer.hpp>

#include <algorithm>
#include <string>

namespace certmesh {

namespace {

using namespace scaled_monomials;
using Scalar = BernsteinTriangle<Rational>;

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

// Entries and scale divided by their gcd: the scale is then the lcm of the entries' reduced
// denominators, exactly the nets integer_quotient_nets / integer_polynomial_net give.
IntegerJacobianNets reduced(IntegerNet det, IntegerNet q, Integer scale) {
  // g divides the (short) scale and soon stops changing: a divisibility test is cheaper
  // than a gcd for the entries it already divides
  Integer g = scale;
  for (const IntegerNet* n : {&det, &q})
    for (const Integer& v : n->net) {
      if (g == 1) break;
      if (v != 0 && !mpz_divisible_p(v.backend().data(), g.backend().data())) g = boost::multiprecision::gcd(g, v);
    }
  if (g != 1) {
    for (IntegerNet* n : {&det, &q})
      for (Integer& v : n->net) mpz_divexact(v.backend().data(), v.backend().data(), g.backend().data());
    mpz_divexact(scale.backend().data(), scale.backend().data(), g.backend().data());
  }
  return {std::move(det), std::move(q), Rational(scale)};
}

// numerator / denominator (each over its positive scale) at the higher degree, one scale.
template <class T>
IntegerJacobianNets quotient_nets(const Monomials<T>& num, const Integer& num_scale, const Monomials<T>& den,
                                  const Integer& den_scale) {
  const int d = std::max(num.degree, den.degree);
  // one scale for both sides, the table's common multiple times lcm(num_scale, den_scale):
  // each side's entries are multiplied by the lcm over its own scale
  const Integer common = boost::multiprecision::lcm(num_scale, den_scale);
  auto [a, sa] = bernstein_integers(elevated(num, d), num_scale, common / num_scale);
  auto [b, sb] = bernstein_integers(elevated(den, d), den_scale, common / den_scale);
  return reduced(std::move(b), std::move(a), product_table(d, 0).common_multiple * common);
}

// D = n^2 H_0 . (H_1 x H_2) of the homogeneous net (degree n >= 1), times scale^3.
template <class T>
Monomials<T> det_monomials(const HomogeneousIntegers& h) {
  const int n = h[0].degree;
  std::array<std::array<Monomials<T>, 3>, 3> H;  // H[l][c]: component c of H_l
  for (int l = 0; l < 3; ++l)
    for (std::size_t c = 0; c < 3; ++c) H[static_cast<std::size_t>(l)][c] = monomials<T>(shifted(h[c], l));
  const auto& H0 = H[0];
  const auto& H1 = H[1];
  const auto& H2 = H[2];
  const Monomials<T> cx = H1[1] * H2[2] - H1[2] * H2[1];
  const Monomials<T> cy = H1[2] * H2[0] - H1[0] * H2[2];
  const Monomials<T> cw = H1[0] * H2[1] - H1[1] * H2[0];
  return scaled(H0[0] * cx + H0[1] * cy + H0[2] * cw, Integer(n) * n);
}

// N_u = X_u w - X w_u and N_v likewise, x and y components, times scale^2.
template <class T>
struct NormalMonomials {
  std::array<Monomials<T>, 2> u, v;
};
template <class T>
NormalMonomials<T> normal_monomials(const HomogeneousIntegers& h) {
  const IntegerNet& W = h[2];
  const Monomials<T> mw = monomials<T>(W), mwu = monomials<T>(derivative(W, false)),
                     mwv = monomials<T>(derivative(W, true));
  NormalMonomials<T> out;
  for (std::size_t c = 0; c < 2; ++c) {
    const Monomials<T> m = monomials<T>(h[c]);
    out.u[c] = monomials<T>(derivative(h[c], false)) * mw - m * mwu;
    out.v[c] = monomials<T>(derivative(h[c], true)) * mw - m * mwv;
  }
  return out;
}

// a |N_u|^2 - 2 b N_u . N_v + c |N_v|^2 over the integers: the metric times 2 K, K the common
// denominator of (a, 2b, c); the value is the result over 2 K scale^4 (second). Per
// component, with f = K (a, -2b, c),
//     f0 N_u^2 + f1 N_u N_v + f2 N_v^2 = ((2 f0 - f1) N_u^2 + f1 (N_u + N_v)^2 + (2 f2 - f1) N_v^2) / 2:
// three squares (each about half a product) instead of three products.
template <class T>
std::pair<Monomials<T>, Integer> metric_monomials(const HomogeneousIntegers& h, const Integer& s, const Rational& a,
                                                  const Rational& b, const Rational& c) {
  const NormalMonomials<T> n = normal_monomials<T>(h);
  const std::array<Rational, 3> metric{a, Rational(-2) * b, c};
  Integer k = 1;
  for (const Rational& m : metric) k = boost::multiprecision::lcm(k, denominator_of(m));
  std::array<Integer, 3> f;
  for (std::size_t i = 0; i < 3; ++i) f[i] = numerator_of(metric[i]) * (k / denominator_of(metric[i]));
  const Integer fu = 2 * f[0] - f[1], fv = 2 * f[2] - f[1];
  const auto component_part = [&](std::size_t i) {
    const Monomials<T>& nu = n.u[i];
    const Monomials<T>& nv = n.v[i];
    return combined(combined(scaled(squared(nu), fu), squared(nu + nv), f[1]), squared(nv), fv);
  };
  return {component_part(0) + component_part(1), 2 * k * s * s * s * s};
}

// The least and largest Bernstein coefficient b_g = c_g / C(d; g) of an integer net in the
// scaled form, compared as the integers b_g L = c_g cofactor_g (L the table's common multiple).
CoefficientRange bernstein_range(const IntegerNet& m) {
  const ProductTable& table = product_table(m.degree, 0);
  Integer low, high, b;
  for (std::size_t g = 0; g < m.net.size(); ++g) {
    b = m.net[g] * table.cofactor[g];
    if (g == 0 || b < low) low = b;
    if (g == 0 || b > high) high = b;
  }
  return {Rational(low, table.common_multiple), Rational(high, table.common_multiple)};
}

// At corner l the degree-1 net of de Casteljau is (q_0, q_1, q_2), q_m the entry
// (n - 1) e_l + e_m next to the corner: P = q_l, P_u = n (q_0 - q_2), P_v = n (q_1 - q_2).
RationalJacobianAt jacobian_at_corner(const HomogeneousIntegers& h, int l) {
  const int n = h[0].degree;
  const auto entry = [&](std::size_t c, int m) -> const Integer& {
    std::array<int, 3> e{0, 0, 0};
    e[static_cast<std::size_t>(l)] += n - 1;
    e[static_cast<std::size_t>(m)] += 1;
    return h[c].at(e[0], e[1], e[2]);
  };
  std::array<Integer, 3> p, pu, pv;
  for (std::size_t c = 0; c < 3; ++c) {
    p[c] = entry(c, l);
    pu[c] = n * (entry(c, 0) - entry(c, 2));
    pv[c] = n * (entry(c, 1) - entry(c, 2));
  }
  RationalJacobianAt out;
  out.weight = p[2];
  out.det = p[0] * (pu[1] * pv[2] - pu[2] * pv[1]) + p[1] * (pu[2] * pv[0] - pu[0] * pv[2]) +
            p[2] * (pu[0] * pv[1] - pu[1] * pv[0]);
  for (std::size_t c = 0; c < 2; ++c) {
    out.normal_u[c] = pu[c] * p[2] - p[c] * pu[2];
    out.normal_v[c] = pv[c] * p[2] - p[c] * pv[2];
  }
  return out;
}

void require_jacobian_triangle(const RationalBezierTriangle& t, const char* what) {
  require_rational_triangle(t, what);
  if (t.degree() < 1) throw InputError(std::string(what) + ": a degree-0 triangle has no Jacobian");
}

}  // namespace

RationalJacobianPolynomials rational_jacobian_polynomials(const RationalBezierTriangle& t, bool with_mips) {
  using M = Monomials<Integer>;
  require_jacobian_triangle(t, "rational_jacobian_polynomials");
  // every net linear in the homogeneous net (components, H_l, derivatives) has integer
  // entries times its scale L; a form of homogeneous degree k gets L^k
  const IntegerHomogeneousNet hn = integer_homogeneous_net(t);
  const HomogeneousIntegers& h = hn.components;
  const Integer& s = hn.scale;
  RationalJacobianPolynomials out;
  const M d = det_monomials<Integer>(h);
  const M w = monomials<Integer>(h[2]);
  out.det = bernstein(d, s * s * s);
  out.weight_cube = bernstein(w * w * w, s * s * s);
  if (!with_mips) return out;
  out.weight_det = bernstein(w * d, s * s * s * s);
  // Qn = |N_u|^2 - N_u . N_v + |N_v|^2: the metric (1, 1/2, 1) of the equilateral triangle.
  const auto [q, q_scale] = metric_monomials<Integer>(h, s, Rational(1), Rational(1, 2), Rational(1));
  out.q = bernstein(q, q_scale);
  return out;
}

RationalJacobianFactors rational_jacobian_factors(const RationalBezierTriangle& t) {
  require_jacobian_triangle(t, "rational_jacobian_factors");
  RationalJacobianFactors f;
  f.homogeneous = integer_homogeneous_net(t).components;
  f.det_scaled = fixed_width_first([&]<class T>() {
    const Monomials<T> d = det_monomials<T>(f.homogeneous);
    IntegerNet out{d.degree, {}};
    out.net.reserve(d.c.size());
    for (const T& v : d.c) out.net.push_back(as_integer(v));
    return out;
  });
  f.weight_scaled = {f.homogeneous[2].degree, monomial_coefficients(f.homogeneous[2])};
  return f;
}

// The factors' homogeneous net is integer: every scale below starts from 1.
RationalQuotientNets rational_quotient_nets(const RationalJacobianFactors& f, bool with_mips) {
  const Integer one = 1;
  RationalQuotientNets out;
  out.det = rational_det_net(f);
  fixed_width_first([&]<class T>() {
    const Monomials<T> d = as_monomials<T>(f.det_scaled), w = as_monomials<T>(f.weight_scaled);
    const Monomials<T> w3 = w * w * w;
    out.det_over_cube = quotient_nets(d, one, w3, one);  // as rational_det_over_cube_nets, w^3 shared
    out.cube_over_det = quotient_nets(w3, one, d, one);
    if (with_mips) {
      const auto [q, q_scale] = metric_monomials<T>(f.homogeneous, one, Rational(1), Rational(1, 2), Rational(1));
      out.mips = quotient_nets(q, q_scale, w * d, one);
    }
    return 0;
  });
  return out;
}

RationalFactorRanges rational_factor_ranges(const RationalJacobianFactors& f) {
  return {bernstein_range(f.det_scaled), bernstein_range(f.weight_scaled)};
}

RationalJacobianAt rational_jacobian_at_corner(const RationalJacobianFactors& f, int l) {
  if (l < 0 || l > 2) throw InputError("rational_jacobian_at_corner: corner " + std::to_string(l) + " is not 0, 1 or 2");
  return jacobian_at_corner(f.homogeneous, l);
}

Rational metric_at(const RationalJacobianAt& v, const Rational& a, const Rational& b, const Rational& c) {
  Rational out = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    const Rational nu(v.normal_u[k]), nv(v.normal_v[k]);
    out += a * nu * nu - 2 * b * nu * nv + c * nv * nv;
  }
  return out;
}

IntegerJacobianNets rational_det_over_cube_nets(const RationalJacobianFactors& f) {
  const Integer one = 1;
  return fixed_width_first([&]<class T>() {
    const Monomials<T> w = as_monomials<T>(f.weight_scaled);
    return quotient_nets(as_monomials<T>(f.det_scaled), one, w * w * w, one);
  });
}

IntegerJacobianNets rational_det_net(const RationalJacobianFactors& f) {
  auto [det, det_scale] = bernstein_integers(as_monomials<Integer>(f.det_scaled), Integer(1));
  return reduced(std::move(det), {}, std::move(det_scale));
}

IntegerJacobianNets rational_metric_quotient_nets(const RationalJacobianFactors& f, const Rational& a,
                                                  const Rational& b, const Rational& c, const Rational& det_factor) {
  return fixed_width_first([&]<class T>() {
    const auto [q, q_scale] = metric_monomials<T>(f.homogeneous, Integer(1), a, b, c);
    const Monomials<T> wd =
        scaled(as_monomials<T>(f.weight_scaled) * as_monomials<T>(f.det_scaled), numerator_of(det_factor));
    return quotient_nets(q, q_scale, wd, denominator_of(det_factor));
  });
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
