// bezier/scaled_monomials.hpp (private to src/bezier) — integer polynomials on a triangle in
// the scaled Bernstein form, in two integer tiers; the arithmetic of rational_jacobian.cpp.
//
// Scaled form: c_g = C(d; g) b_g, the coefficients of the barycentric monomials
// u0^i u1^j u2^k (bezier/triangle_product.hpp). There a product is a plain convolution over
// the product table's index triples and a sum is a sum, so no Rational (and no gcd) appears
// until a finished polynomial is divided once per coefficient by C(d; g) and its scale.
//
// Tiers: T = Integer (GMP) or Wide = FixedInt<6> (exact/fixed_int.hpp, 383 bits and sign).
// In the fixed tier each operation bounds its result's bit length from its operands' bounds
// (Monomials::bits) before it starts; a bound above the width throws WiderThanFixed, and
// fixed_width_first redoes the whole computation on GMP. Unchecked two's complement
// arithmetic is exact within the width, so both tiers give the same integers.
#pragma once

#include "certmesh/bezier/triangle_product.hpp"
#include "certmesh/exact/fixed_int.hpp"

#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

namespace certmesh::scaled_monomials {

// C(d; g) by storage index g (the product table of degrees d and 0 holds them).
inline const std::vector<Integer>& multinomials(int d) { return product_table(d, 0).result_multinomial; }

using IntegerNet = BernsteinTriangle<Integer>;

inline int bit_length(const Integer& v) { return v == 0 ? 0 : static_cast<int>(mpz_sizeinbase(v.backend().data(), 2)); }

inline int ceil_log2(std::size_t k) {
  int r = 0;
  while ((std::size_t{1} << r) < k) ++r;
  return r;
}

// The width is chosen so that the homogeneous nets met in meshing fit (their Qn needs about
// 4 b + 40 bits for b-bit entries; b is 30-90).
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

inline Integer as_integer(const Integer& v) { return v; }
inline Integer as_integer(const Wide& v) { return to_integer(v); }

// |a| and its sign, the operand form of a product (fixed_int.hpp multiplies magnitudes).
struct WideOperand {
  std::uint64_t w[kWideLimbs];
  bool negative;
};
inline WideOperand operand(const Wide& a) {
  const SignedMagnitude<kWideLimbs> m = magnitude(a);
  WideOperand out;
  std::copy(std::begin(m.m.w), std::end(m.m.w), std::begin(out.w));
  out.negative = m.negative;
  return out;
}
// Limbs of a magnitude below 2^bits.
inline int limbs_for(int bits) { return std::max(1, (bits + 63) / 64); }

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
inline std::vector<Integer> monomial_coefficients(const IntegerNet& s) {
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
inline BernsteinTriangle<Rational> bernstein(const Monomials<Integer>& m, const Integer& scale) {
  const std::vector<Integer>& mult = multinomials(m.degree);
  BernsteinTriangle<Rational> out{m.degree, {}};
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

template <class T>
Monomials<T> as_monomials(const IntegerNet& scaled) {
  return from_integers<T>(scaled.degree, scaled.net);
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

}  // namespace certmesh::scaled_monomials
