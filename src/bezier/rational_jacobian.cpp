// bezier/rational_jacobian.hpp: D as the triple product n^2 det[H_0, H_1, H_2], N_u and
// N_v by the quotient rule's numerators. Every product is taken on integers in the scaled
// Bernstein form c_g = C(d; g) b_g (the coefficients of the barycentric monomials
// u0^i u1^j u2^k, triangle_product.hpp): there a product is a plain convolution and a sum
// is a sum, so no Rational (and no gcd) appears between the homogeneous net and the
// finished polynomial, which is divided once per coefficient by C(d; g) and its scale.
#include "certmesh/bezier/rational_jacobian.hpp"

#include "certmesh/exact/fixed_int.hpp"

#include <boost/multiprecision/integer.hpp>

#include <algorithm>
#include <type_traits>

namespace certmesh {

namespace {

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

// C(d; g) by storage index g (the product table of degrees d and 0 holds them).
const std::vector<Integer>& multinomials(int d) { return product_table(d, 0).result_multinomial; }

using IntegerNet = BernsteinTriangle<Integer>;

int bit_length(const Integer& v) { return v == 0 ? 0 : static_cast<int>(mpz_sizeinbase(v.backend().data(), 2)); }

int ceil_log2(std::size_t k) {
  int r = 0;
  while ((std::size_t{1} << r) < k) ++r;
  return r;
}

// The fixed-width tier (exact/fixed_int.hpp): every net of one computation in Wide, the
// width chosen so that the homogeneous nets met in meshing fit (their Qn needs about
// 4 b + 40 bits for b-bit entries; b is 30-90). Each operation bounds its result's bit
// length from its operands' bounds before it starts; a bound above the width throws
// WiderThanFixed, and the entry points redo the computation on GMP. Unchecked two's
// complement arithmetic is exact within the width, so both tiers give the same integers.
constexpr int kWideLimbs = 6;
using Wide = FixedInt<kWideLimbs>;
constexpr int kWideBits = 64 * kWideLimbs - 1;
struct WiderThanFixed {};

template <class T>
void require_width(int bits) {
  if constexpr (std::is_same_v<T, Wide>)
    if (bits > kWideBits) throw WiderThanFixed{};
}

template <class T>
T converted(const Integer& v) {
  if constexpr (std::is_same_v<T, Integer>) {
    return v;
  } else {
    Wide out{};
    if (!to_fixed(v, out)) throw WiderThanFixed{};
    return out;
  }
}

Integer as_integer(const Integer& v) { return v; }
Integer as_integer(const Wide& v) { return to_integer(v); }

// |a| and its sign, the operand form of a product (fixed_int.hpp multiplies magnitudes).
struct WideOperand {
  std::uint64_t w[kWideLimbs];
  bool negative;
};
WideOperand operand(const Wide& a) {
  const SignedMagnitude<kWideLimbs> m = magnitude(a);
  WideOperand out;
  std::copy(std::begin(m.m.w), std::end(m.m.w), std::begin(out.w));
  out.negative = m.negative;
  return out;
}
// Limbs of a magnitude below 2^bits.
int limbs_for(int bits) { return std::max(1, (bits + 63) / 64); }

// acc += a b, the magnitudes a (A limbs) and b (B limbs) multiplied at their own length,
// the product added or subtracted on its limbs and the carry (borrow) carried up only as far
// as it goes: two's complement over the accumulator's width, where the sum fits (the
// caller's bound).
template <int A, int B>
[[gnu::always_inline]] inline void add_product(Wide& acc, const WideOperand& a, const WideOperand& b) {
  using fixed_detail::u128;
  constexpr int P = A + B < kWideLimbs ? A + B : kWideLimbs;  // limbs of the product that count
  std::uint64_t p[A + B] = {};
#pragma GCC unroll 8
  for (int i = 0; i < A; ++i) {
    std::uint64_t carry = 0;
#pragma GCC unroll 8
    for (int j = 0; j < B; ++j) {
      const u128 t = u128(a.w[i]) * b.w[j] + p[i + j] + carry;
      p[i + j] = static_cast<std::uint64_t>(t);
      carry = static_cast<std::uint64_t>(t >> 64);
    }
    p[i + B] = carry;
  }
  unsigned char c = 0;
  if (a.negative != b.negative) {
#pragma GCC unroll 8
    for (int i = 0; i < P; ++i) acc.w[i] = fixed_detail::sub_borrow(acc.w[i], p[i], c);
    for (int i = P; c != 0 && i < kWideLimbs; ++i) acc.w[i] = fixed_detail::sub_borrow(acc.w[i], 0, c);
  } else {
#pragma GCC unroll 8
    for (int i = 0; i < P; ++i) acc.w[i] = fixed_detail::add_carry(acc.w[i], p[i], c);
    for (int i = P; c != 0 && i < kWideLimbs; ++i) acc.w[i] = fixed_detail::add_carry(acc.w[i], 0, c);
  }
}

// f.template operator()<A, B>() for the operand lengths la, lb in [1, kWideLimbs]: one
// unrolled product kernel per pair of lengths, chosen once per operation.
template <int A, class F>
void with_second_length(int lb, const F& f) {
  switch (lb) {
    case 1: return f.template operator()<A, 1>();
    case 2: return f.template operator()<A, 2>();
    case 3: return f.template operator()<A, 3>();
    case 4: return f.template operator()<A, 4>();
    case 5: return f.template operator()<A, 5>();
    default: return f.template operator()<A, 6>();
  }
}
template <class F>
void with_lengths(int la, int lb, const F& f) {
  static_assert(kWideLimbs == 6, "with_lengths enumerates the lengths 1-6");
  switch (la) {
    case 1: return with_second_length<1>(lb, f);
    case 2: return with_second_length<2>(lb, f);
    case 3: return with_second_length<3>(lb, f);
    case 4: return with_second_length<4>(lb, f);
    case 5: return with_second_length<5>(lb, f);
    default: return with_second_length<6>(lb, f);
  }
}

// A polynomial of degree `degree` in the scaled Bernstein form: c_g = C(d; g) b_g times the
// scale of the homogeneous net it was built from (kept by the caller); in the fixed tier
// |c_g| < 2^bits (on GMP `bits` is not kept).
template <class T>
struct Monomials {
  int degree = 0;
  std::vector<T> c;
  int bits = 0;
};

// The operands of one net for a product: the entries themselves on GMP, their magnitudes
// and limb count in the fixed tier.
template <class T>
struct Operands {
  const std::vector<Integer>* integers = nullptr;
  std::vector<WideOperand> wide;
  int limbs = 0;
};
template <class T>
Operands<T> operands(const Monomials<T>& a) {
  Operands<T> out;
  if constexpr (std::is_same_v<T, Integer>) {
    out.integers = &a.c;
  } else {
    out.wide.reserve(a.c.size());
    for (const Wide& v : a.c) out.wide.push_back(operand(v));
    out.limbs = limbs_for(a.bits);
  }
  return out;
}

// add(out, r, s) over `pairs` (index triples g, r, s) adds a_r b_s to out[g], in the
// kernel for the operands' lengths.
template <class T, class Pairs>
void add_products(const Operands<T>& a, const Operands<T>& b, const Pairs& pairs) {
  if constexpr (std::is_same_v<T, Integer>) {
    pairs([&](Integer& g, std::size_t r, std::size_t s) {
      mpz_addmul(g.backend().data(), (*a.integers)[r].backend().data(), (*b.integers)[s].backend().data());
    });
  } else {
    with_lengths(a.limbs, b.limbs, [&]<int A, int B>() {
      pairs([&](Wide& g, std::size_t r, std::size_t s) { add_product<A, B>(g, a.wide[r], b.wide[s]); });
    });
  }
}

template <class T>
Monomials<T> from_integers(int degree, const std::vector<Integer>& c) {
  Monomials<T> out{degree, {}, 0};
  out.c.reserve(c.size());
  if constexpr (std::is_same_v<T, Wide>) {  // GMP needs no bound
    for (const Integer& v : c) out.bits = std::max(out.bits, bit_length(v));
    require_width<T>(out.bits);
  }
  for (const Integer& v : c) out.c.push_back(converted<T>(v));
  return out;
}

// The scaled form of an integer net (the homogeneous net's common denominator already in it).
std::vector<Integer> monomial_coefficients(const IntegerNet& s) {
  const std::vector<Integer>& m = multinomials(s.degree);
  std::vector<Integer> out;
  out.reserve(s.net.size());
  for (std::size_t g = 0; g < s.net.size(); ++g) out.push_back(s.net[g] * m[g]);
  return out;
}
template <class T>
Monomials<T> monomials(const IntegerNet& s) {
  return from_integers<T>(s.degree, monomial_coefficients(s));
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

// The product: a convolution of monomial coefficients (the table's index triples); at most
// min(|a|, |b|) terms meet in one coefficient.
template <class T>
Monomials<T> operator*(const Monomials<T>& a, const Monomials<T>& b) {
  const ProductTable& table = product_table(a.degree, b.degree);
  Monomials<T> out{a.degree + b.degree, std::vector<T>(triangle_net_size(a.degree + b.degree)),
                   a.bits + b.bits + ceil_log2(std::min(a.c.size(), b.c.size()))};
  require_width<T>(out.bits);
  const Operands<T> oa = operands(a), ob = operands(b);
  add_products(oa, ob, [&](const auto& add) {
    for (const ProductTerm& t : table.terms) add(out.c[t.g], t.r, t.s);
  });
  return out;
}

// a * a, each unordered pair of indices once (about half the products of a * a).
template <class T>
Monomials<T> squared(const Monomials<T>& a) {
  Monomials<T> out{2 * a.degree, std::vector<T>(triangle_net_size(2 * a.degree)),
                   2 * a.bits + ceil_log2(a.c.size())};
  require_width<T>(out.bits);
  const Operands<T> o = operands(a);
  add_products(o, o, [&](const auto& add) { add_symmetric_products(product_table(a.degree, a.degree), out.c, add); });
  return out;
}

// Entry by entry a_g b_g, or a_g b_0 when b has a single entry.
template <class T>
Monomials<T> entrywise(const Monomials<T>& a, const Monomials<T>& b) {
  Monomials<T> out{a.degree, std::vector<T>(a.c.size()), a.bits + b.bits};
  require_width<T>(out.bits);
  const bool single = b.c.size() == 1;
  add_products(operands(a), operands(b), [&](const auto& add) {
    for (std::size_t g = 0; g < a.c.size(); ++g) add(out.c[g], g, single ? 0 : g);
  });
  return out;
}

// m f.
template <class T>
Monomials<T> scaled(const Monomials<T>& m, const Integer& f) {
  return f == 1 ? m : entrywise(m, from_integers<T>(0, {f}));
}

// a + f b for nets of one degree.
template <class T>
Monomials<T> combined(Monomials<T> a, const Monomials<T>& b, const Integer& f) {
  const Monomials<T> factor = from_integers<T>(0, {f});
  a.bits = std::max(a.bits, b.bits + factor.bits) + 1;
  require_width<T>(a.bits);
  add_products(operands(b), operands(factor), [&](const auto& add) {
    for (std::size_t g = 0; g < a.c.size(); ++g) add(a.c[g], g, 0);
  });
  return a;
}

template <class T>
Monomials<T> operator-(const Monomials<T>& a, const Monomials<T>& b) {
  return combined(a, b, Integer(-1));
}
template <class T>
Monomials<T> operator+(const Monomials<T>& a, const Monomials<T>& b) {
  return combined(a, b, Integer(1));
}

// The Bernstein net of m / scale.
Scalar bernstein(const Monomials<Integer>& m, const Integer& scale) {
  const std::vector<Integer>& mult = multinomials(m.degree);
  Scalar out{m.degree, {}};
  out.net.reserve(m.c.size());
  for (std::size_t g = 0; g < m.c.size(); ++g) out.net.emplace_back(m.c[g], mult[g] * scale);
  return out;
}

// (u0 + u1 + u2)^k = 1 has the scaled coefficients C(k; g): the product with it is the
// degree elevation by k.
template <class T>
Monomials<T> elevated(const Monomials<T>& m, int degree) {
  if (m.degree == degree) return m;
  return m * from_integers<T>(degree - m.degree, multinomials(degree - m.degree));
}

// m / scale as Bernstein integers b_g = c_g cofactor_g over common_multiple * scale
// (cofactor_g = common_multiple / C(d; g), triangle_product.hpp), the entries times `factor`.
template <class T>
std::pair<IntegerNet, Integer> bernstein_integers(const Monomials<T>& m, const Integer& scale, const Integer& factor = 1) {
  const ProductTable& table = product_table(m.degree, 0);
  const Monomials<T> b = entrywise(scaled(m, factor), from_integers<T>(m.degree, table.cofactor));
  IntegerNet net{m.degree, {}};
  net.net.reserve(b.c.size());
  for (const T& v : b.c) net.net.push_back(as_integer(v));
  return {std::move(net), table.common_multiple * scale};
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

template <class T>
Monomials<T> as_monomials(const IntegerNet& scaled) {
  return from_integers<T>(scaled.degree, scaled.net);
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

// The computation `compute` (a template lambda over the coefficient type) in the fixed tier,
// on GMP when a bound leaves it.
template <class Compute>
auto fixed_width_first(const Compute& compute) {
  try {
    return compute.template operator()<Wide>();
  } catch (const WiderThanFixed&) {
    return compute.template operator()<Integer>();
  }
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
