// certmesh/exact/fixed_int.hpp — fixed-width signed integers: the allocation-free tier
// between __int128 and GMP for the exact predicates.
//
// Why: an exact predicate on b-bit integer coordinates needs a known number of bits
// (orient2d about 2b + 3, incircle about 4b + 8), so its whole evaluation fits a width that
// is chosen once from b. GMP pays for a variable size (allocation, normalisation) on every
// operation; a FixedInt<N> is N 64-bit limbs on the stack and every operation is a fixed
// loop the compiler unrolls.
//
// Conventions
//  - FixedInt<N> holds a two's complement value modulo 2^(64N): limb w[0] is the least
//    significant. Values in [-2^(64N-1), 2^(64N-1)) are represented exactly.
//  - Arithmetic wraps (it is unchecked): +, -, negation and the widening product are exact
//    ring operations modulo 2^(64N), so a result is the true value whenever the true value
//    lies in the representable range. Callers prove that from bit lengths known in advance
//    (geom/integer_predicates.hpp states each bound); nothing here tests for overflow.
//  - mul(a, b) of an N-limb and an M-limb number is the exact (N+M)-limb product; it never
//    wraps.
//  - Conversions to and from Integer (GMP) read and write the limbs directly.
#pragma once

#include "certmesh/exact/number.hpp"

#include <gmp.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <numeric>

namespace certmesh {

static_assert(sizeof(mp_limb_t) == 8 && GMP_NUMB_BITS == 64,
              "FixedInt reads GMP's limbs directly: 64-bit limbs without nails");

template <int N>
struct FixedInt {
  static_assert(N >= 1, "FixedInt needs at least one limb");
  std::uint64_t w[N];
};

namespace fixed_detail {
using u128 = unsigned __int128;
}

template <int N>
inline FixedInt<N> fixed_from_int64(std::int64_t v) {
  FixedInt<N> r{};
  r.w[0] = static_cast<std::uint64_t>(v);
  const std::uint64_t ext = v < 0 ? ~std::uint64_t{0} : 0;
  for (int i = 1; i < N; ++i) r.w[i] = ext;
  return r;
}

template <int N>
inline bool is_negative(const FixedInt<N>& a) {
  return (a.w[N - 1] >> 63) != 0;
}

template <int N>
inline int sign_of(const FixedInt<N>& a) {
  if (is_negative(a)) return -1;
  for (int i = 0; i < N; ++i)
    if (a.w[i] != 0) return 1;
  return 0;
}

// Carry chains: the x86-64 add/subtract-with-carry builtins give one adc/sbb per limb; the
// portable form goes through 128-bit sums.
namespace fixed_detail {
[[gnu::always_inline]] inline std::uint64_t add_carry(std::uint64_t a, std::uint64_t b,
                                                     unsigned char& carry) {
#if defined(__x86_64__)
  unsigned long long r;
  carry = __builtin_ia32_addcarryx_u64(carry, a, b, &r);
  return r;
#else
  const u128 s = u128(a) + b + carry;
  carry = static_cast<unsigned char>(s >> 64);
  return static_cast<std::uint64_t>(s);
#endif
}
[[gnu::always_inline]] inline std::uint64_t sub_borrow(std::uint64_t a, std::uint64_t b,
                                                      unsigned char& borrow) {
#if defined(__x86_64__)
  unsigned long long r;
  borrow = __builtin_ia32_sbb_u64(borrow, a, b, &r);
  return r;
#else
  const u128 d = u128(a) - b - borrow;
  borrow = static_cast<unsigned char>((d >> 64) & 1u);
  return static_cast<std::uint64_t>(d);
#endif
}
}  // namespace fixed_detail

template <int N>
[[gnu::always_inline]] inline FixedInt<N> operator+(const FixedInt<N>& a, const FixedInt<N>& b) {
  FixedInt<N> r;
  unsigned char carry = 0;
#pragma GCC unroll 32
  for (int i = 0; i < N; ++i) r.w[i] = fixed_detail::add_carry(a.w[i], b.w[i], carry);
  return r;
}

template <int N>
[[gnu::always_inline]] inline FixedInt<N> operator-(const FixedInt<N>& a, const FixedInt<N>& b) {
  FixedInt<N> r;
  unsigned char borrow = 0;
#pragma GCC unroll 32
  for (int i = 0; i < N; ++i) r.w[i] = fixed_detail::sub_borrow(a.w[i], b.w[i], borrow);
  return r;
}

template <int N>
[[gnu::always_inline]] inline FixedInt<N> operator-(const FixedInt<N>& a) {
  return FixedInt<N>{} - a;
}

// Sign extension to M >= N limbs (same value).
template <int M, int N>
inline FixedInt<M> widen(const FixedInt<N>& a) {
  static_assert(M >= N, "widen: target must not be narrower");
  FixedInt<M> r{};
  for (int i = 0; i < N; ++i) r.w[i] = a.w[i];
  const std::uint64_t ext = is_negative(a) ? ~std::uint64_t{0} : 0;
  for (int i = N; i < M; ++i) r.w[i] = ext;
  return r;
}

// The exact signed product in N + M limbs. The unsigned product of the bit patterns differs
// from the signed one by b * 2^(64N) when a < 0 and by a * 2^(64M) when b < 0 (mod
// 2^(64(N+M))), which is subtracted.
template <int N, int M>
inline FixedInt<N + M> mul(const FixedInt<N>& a, const FixedInt<M>& b) {
  using fixed_detail::u128;
  FixedInt<N + M> r{};
  for (int i = 0; i < N; ++i) {
    std::uint64_t carry = 0;
    for (int j = 0; j < M; ++j) {
      const u128 t = u128(a.w[i]) * b.w[j] + r.w[i + j] + carry;
      r.w[i + j] = static_cast<std::uint64_t>(t);
      carry = static_cast<std::uint64_t>(t >> 64);
    }
    r.w[i + M] = carry;
  }
  const auto subtract_at = [&r](int offset, const std::uint64_t* x, int count) {
    unsigned char borrow = 0;
    for (int j = 0; j < count; ++j) r.w[offset + j] = fixed_detail::sub_borrow(r.w[offset + j], x[j], borrow);
  };
  if (is_negative(a)) subtract_at(N, b.w, M);
  if (is_negative(b)) subtract_at(M, a.w, N);
  return r;
}

// The product of two non-negative numbers read as unsigned limbs (a, b < 2^(64N), 2^(64M)):
// exact in N + M limbs, no sign corrections (the predicates multiply magnitudes).
template <int N, int M>
[[gnu::always_inline]] inline FixedInt<N + M> umul(const FixedInt<N>& a, const FixedInt<M>& b) {
  using fixed_detail::u128;
  FixedInt<N + M> r{};
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) {
    std::uint64_t carry = 0;
#pragma GCC unroll 16
    for (int j = 0; j < M; ++j) {
      const u128 t = u128(a.w[i]) * b.w[j] + r.w[i + j] + carry;
      r.w[i + j] = static_cast<std::uint64_t>(t);
      carry = static_cast<std::uint64_t>(t >> 64);
    }
    r.w[i + M] = carry;
  }
  return r;
}

// A signed number as magnitude and sign (for products: unsigned multiplication, no
// corrections). |a| must be representable (a != -2^(64N-1)).
template <int N>
struct SignedMagnitude {
  FixedInt<N> m;
  bool negative;
};

template <int N>
[[gnu::always_inline]] inline SignedMagnitude<N> magnitude(const FixedInt<N>& a) {
  const bool n = is_negative(a);
  return {n ? -a : a, n};
}

// The two's complement value of the product of two signed magnitudes.
template <int N, int M>
[[gnu::always_inline]] inline FixedInt<N + M> signed_product(const SignedMagnitude<N>& a,
                                                                const SignedMagnitude<M>& b) {
  const FixedInt<N + M> p = umul(a.m, b.m);
  return a.negative != b.negative ? -p : p;
}

// a * 2^s for 0 <= s < 64N (wraps like every operation here).
template <int N>
inline FixedInt<N> shifted_left(const FixedInt<N>& a, int s) {
  FixedInt<N> r{};
  const int limbs = s / 64, bits = s % 64;
  for (int i = N - 1; i >= limbs; --i) {
    std::uint64_t v = a.w[i - limbs] << bits;
    if (bits != 0 && i - limbs - 1 >= 0) v |= a.w[i - limbs - 1] >> (64 - bits);
    r.w[i] = v;
  }
  return r;
}

// -1, 0, +1 as a < b, a == b, a > b (signed, never wraps).
template <int N>
inline int compare(const FixedInt<N>& a, const FixedInt<N>& b) {
  const bool na = is_negative(a), nb = is_negative(b);
  if (na != nb) return na ? -1 : 1;
  for (int i = N - 1; i >= 0; --i)
    if (a.w[i] != b.w[i]) return a.w[i] < b.w[i] ? -1 : 1;
  return 0;
}

template <int N>
inline FixedInt<N> abs_of(const FixedInt<N>& a) {
  return is_negative(a) ? -a : a;
}

// Number of bits of |a| (0 for 0); |a| must be representable (a != -2^(64N-1)).
template <int N>
inline int bit_length(const FixedInt<N>& a) {
  const FixedInt<N> m = abs_of(a);
  for (int i = N - 1; i >= 0; --i)
    if (m.w[i] != 0) return 64 * i + 64 - __builtin_clzll(m.w[i]);
  return 0;
}

// The exact value as an Integer.
template <int N>
Integer to_integer(const FixedInt<N>& a) {
  const FixedInt<N> m = abs_of(a);
  int size = N;
  while (size > 0 && m.w[size - 1] == 0) --size;
  Integer z;
  if (size == 0) return z;
  mp_limb_t* limbs = mpz_limbs_write(z.backend().data(), size);
  std::copy(m.w, m.w + size, limbs);
  mpz_limbs_finish(z.backend().data(), is_negative(a) ? -size : size);
  return z;
}

// z as FixedInt<N> when |z| < 2^(64N-1); false (out untouched) otherwise.
template <int N>
bool mpz_to_fixed(const __mpz_struct* m, FixedInt<N>& out);
template <int N>
bool to_fixed(const Integer& z, FixedInt<N>& out) {
  return mpz_to_fixed(z.backend().data(), out);
}

// Low M limbs (M < N: the value must fit) or sign extension (M >= N).
template <int M, int N>
inline FixedInt<M> resized(const FixedInt<N>& a) {
  if constexpr (M >= N) {
    return widen<M>(a);
  } else {
    FixedInt<M> r{};
    for (int i = 0; i < M; ++i) r.w[i] = a.w[i];
    return r;
  }
}

// floor(log2(n / d)) for n, d > 0 (exact): the bit lengths give e or e - 1, one comparison
// decides. Both are brought to W limbs, which must hold n and d * 2^(e) without wrapping
// (W >= max(N, M) + 1 suffices when n fits N limbs and d fits M limbs).
template <int W, int N, int M>
inline long floor_log2_ratio(const FixedInt<N>& n, const FixedInt<M>& d) {
  const FixedInt<W> nw = resized<W>(n), dw = resized<W>(d);
  const long e = static_cast<long>(bit_length(nw)) - static_cast<long>(bit_length(dw));
  // n / d lies in (2^(e-1), 2^(e+1)).
  const int c = e >= 0 ? compare(nw, shifted_left(dw, static_cast<int>(e)))
                       : compare(shifted_left(nw, static_cast<int>(-e)), dw);
  return c >= 0 ? e : e - 1;
}

inline int bit_length_u64(std::uint64_t v) { return v == 0 ? 0 : 64 - __builtin_clzll(v); }

// lcm of a and b when below 2^62, else 0 (common odd denominator parts of aligned points).
inline std::uint64_t lcm_below_2_62(std::uint64_t a, std::uint64_t b) {
  if (a % b == 0) return a;
  if (b % a == 0) return b;
  const std::uint64_t g = std::gcd(a, b);
  unsigned __int128 l = static_cast<unsigned __int128>(a / g) * b;
  return l < (static_cast<unsigned __int128>(1) << 62) ? static_cast<std::uint64_t>(l) : 0;
}

// The numerator or the denominator of x as FixedInt<N> (read in place, no copy), when its
// magnitude is below 2^(64N-1); false otherwise.
template <int N>
bool mpz_to_fixed(const __mpz_struct* m, FixedInt<N>& out) {
  const int size = m->_mp_size < 0 ? -m->_mp_size : m->_mp_size;
  if (size > N) return false;
  FixedInt<N> r{};
  for (int i = 0; i < size; ++i) r.w[i] = m->_mp_d[i];
  if (is_negative(r)) return false;
  out = m->_mp_size < 0 ? -r : r;
  return true;
}
template <int N>
bool numerator_to_fixed(const Rational& x, FixedInt<N>& out) {
  return mpz_to_fixed(mpq_numref(x.backend().data()), out);
}
template <int N>
bool denominator_to_fixed(const Rational& x, FixedInt<N>& out) {
  return mpz_to_fixed(mpq_denref(x.backend().data()), out);
}

// The denominator of x split as odd * 2^twos; false when the odd part is >= 2^62.
inline bool denominator_split(const Rational& x, std::uint64_t& odd, int& twos) {
  const __mpz_struct* d = mpq_denref(x.backend().data());
  const mp_bitcnt_t t = mpz_scan1(d, 0);
  const std::size_t bits = mpz_sizeinbase(d, 2);
  if (bits - t > 62) return false;
  twos = static_cast<int>(t);
  const std::size_t limb = t / 64;
  const unsigned shift = static_cast<unsigned>(t % 64);
  std::uint64_t v = d->_mp_d[limb] >> shift;
  if (shift != 0 && static_cast<int>(limb) + 1 < d->_mp_size)
    v |= d->_mp_d[limb + 1] << (64 - shift);
  odd = v;
  return true;
}

// numerator(x) * factor * 2^shift as FixedInt<N> with its bit length, when that is at most
// max_bits (<= 64N - 1); false otherwise. factor >= 1, shift >= 0.
template <int N>
bool scaled_numerator(const Rational& x, std::uint64_t factor, int shift, int max_bits,
                      FixedInt<N>& out, int& bits) {
  const __mpz_struct* m = mpq_numref(x.backend().data());
  const int size = m->_mp_size < 0 ? -m->_mp_size : m->_mp_size;
  if (size > N) return false;
  FixedInt<N + 1> mag{};
  for (int i = 0; i < size; ++i) mag.w[i] = m->_mp_d[i];
  FixedInt<N + 2> scaled = factor == 1 ? resized<N + 2>(mag) : mul(mag, FixedInt<1>{{factor}});
  int b = bit_length(scaled);
  if (b == 0) {
    out = FixedInt<N>{};
    bits = 0;
    return true;
  }
  if (b + shift > max_bits) return false;
  FixedInt<N> r = resized<N>(scaled);
  if (shift > 0) r = shifted_left(r, shift);
  out = m->_mp_size < 0 ? -r : r;
  bits = b + shift;
  return true;
}

// The K values c[i] over one common denominator O * 2^E (O odd, below 2^62; E the largest
// power of two of any denominator), as the FixedInt<N> numerators out[i] = c[i] * O * 2^E,
// each of at most max_bits bits (<= 64N - 1), with the largest bit length in `bits`; false
// when the odd parts have no common multiple below 2^62 or a numerator needs more bits.
// Multiplying every coordinate by one positive factor is an exact similarity: signs of
// orientations and comparisons of squared lengths are unchanged.
template <int N, std::size_t K>
bool align_to_fixed(const std::array<const Rational*, K>& c, int max_bits, std::array<FixedInt<N>, K>& out,
                    int& bits) {
  std::uint64_t odd[K], O = 1;
  int twos[K], E = 0;
  for (std::size_t i = 0; i < K; ++i) {
    if (!denominator_split(*c[i], odd[i], twos[i])) return false;
    if ((O = lcm_below_2_62(O, odd[i])) == 0) return false;
    E = std::max(E, twos[i]);
  }
  bits = 0;
  for (std::size_t i = 0; i < K; ++i) {
    int b = 0;
    if (!scaled_numerator(*c[i], O / odd[i], E - twos[i], max_bits, out[i], b)) return false;
    bits = std::max(bits, b);
  }
  return true;
}

}  // namespace certmesh
