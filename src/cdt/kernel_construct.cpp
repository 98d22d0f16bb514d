// Keys and constructions of the refinement on aligned integers (cdt/kernel.hpp).
//
// Bit bounds (coordinates |x| < 2^b, b <= 64 C - 3, differences < 2^(b+1)):
//   squared lengths, cross d    < 2^(2b+3)          2C limbs
//   circumcenter numerators     < 2^(3b+5)          3C limbs  (|lu vy - lv uy|)
//   A * 2d + numerator          < 2^(3b+6)          3C limbs
//   |numerators|^2 sum          < 2^(6b+11)         6C limbs
//   product of three squares    < 2^(6b+9)          6C limbs
// floor_log2_ratio works in 6C + 2 limbs, which holds those and the denominators shifted
// up to the numerator's length.
#include "certmesh/cdt/kernel.hpp"

#include "kernel_align.hpp"

#include "certmesh/exact/bits.hpp"

#include <gmp.h>

#include <algorithm>
#include <limits>

namespace certmesh::cdt {

using detail::dispatch;
using detail::load;
using detail::Plan;
using detail::plan;

namespace {

using i128 = __int128;

// A positive number as m * 2^e with 2^62 <= m < 2^63 (truncating: keys only need monotone,
// reproducible values).
struct Scaled {
  std::uint64_t m;
  long e;
};

Scaled scaled_of(unsigned __int128 v) {
  // Bit length from the leading-zero count of the high or low half (v > 0).
  const std::uint64_t hi = static_cast<std::uint64_t>(v >> 64);
  const int bits = hi != 0 ? 128 - __builtin_clzll(hi) : bit_length_u64(static_cast<std::uint64_t>(v));
  if (bits > 63) return {static_cast<std::uint64_t>(v >> (bits - 63)), bits - 63};
  return {static_cast<std::uint64_t>(v << (63 - bits)), bits - 63};
}

Scaled times(Scaled a, Scaled b) {
  const unsigned __int128 p = static_cast<unsigned __int128>(a.m) * b.m;  // in [2^124, 2^126)
  Scaled r = scaled_of(p);
  r.e += a.e + b.e;
  return r;
}

Scaled divided(Scaled a, Scaled b) {
  const unsigned __int128 q = (static_cast<unsigned __int128>(a.m) << 64) / b.m;  // ~2^64
  Scaled r = scaled_of(q);
  r.e += a.e - b.e - 64;
  return r;
}

constexpr int kFraction = 20;

// The fine key on dyadic points whose mantissas align within 62 bits (the form that had the
// fine key from the start; kept exactly so that refinement orders, hence meshes, stay the same).
bool fine_key_applies(const KernelPoint* const (&pts)[3], int E) {
  for (const KernelPoint* p : pts)
    if (!p->small || p->o != 1 || p->e > 1000 || p->bits > 62 || p->bits + (E - p->e) > 62)
      return false;
  return true;
}

std::int64_t fine_key(const KernelPoint* const (&pts)[3], int E) {
  std::int64_t x[3], y[3];
  for (int i = 0; i < 3; ++i) {
    const int s = E - pts[i]->e;
    x[i] = static_cast<std::int64_t>(pts[i]->mx.w[0]) * (std::int64_t{1} << s);
    y[i] = static_cast<std::int64_t>(pts[i]->my.w[0]) * (std::int64_t{1} << s);
  }
  const auto sq = [](i128 dx, i128 dy) {
    return static_cast<unsigned __int128>(dx * dx) + static_cast<unsigned __int128>(dy * dy);
  };
  const i128 bx = i128(x[1]) - x[0], by = i128(y[1]) - y[0];
  const i128 cx = i128(x[2]) - x[0], cy = i128(y[2]) - y[0];
  const i128 d = bx * cy - by * cx;
  if (d == 0) return std::numeric_limits<std::int64_t>::min();
  const unsigned __int128 ad = static_cast<unsigned __int128>(d < 0 ? -d : d);
  const Scaled dd = times(scaled_of(ad), scaled_of(ad));
  const Scaled num = times(times(scaled_of(sq(bx, by)), scaled_of(sq(cx, cy))),
                           scaled_of(sq(cx - bx, cy - by)));
  const Scaled r2 = divided(num, dd);
  // r2.m in [2^62, 2^63): log2 R^2 = r2.e + 62 + log2(m / 2^62) - 2 E; the fraction is taken
  // from the mantissa's leading bits (monotone in R^2).
  const long exponent = r2.e + 62 - 2L * E;
  const std::int64_t fraction = static_cast<std::int64_t>((r2.m >> (62 - kFraction)) &
                                                          ((std::uint64_t{1} << kFraction) - 1));
  return (static_cast<std::int64_t>(exponent) << kFraction) + fraction;
}

// scaled_of for a positive FixedInt (the same truncation to the leading 63 bits).
template <int N>
Scaled scaled_of_fixed(const FixedInt<N>& v) {
  const int bits = bit_length(v);
  if (bits <= 128) {
    unsigned __int128 low = v.w[0];
    if constexpr (N > 1) low |= static_cast<unsigned __int128>(v.w[1]) << 64;
    return scaled_of(low);
  }
  // bits > 128: the leading 63 bits from the top two limbs that hold them.
  const int shift = bits - 63;
  std::uint64_t m = 0;
  for (int b = 0; b < 63; ++b) {
    const int at = shift + b;
    m |= ((v.w[at / 64] >> (at % 64)) & 1u) << b;
  }
  return {m, shift};
}

// The fine key (above) on aligned integers of any tier with O = 1: the same formula, so
// within 62 bits it is the same number.
template <int C>
std::int64_t fine_key_fixed(const FixedInt<C> (&x)[3], const FixedInt<C> (&y)[3], int E) {
  const FixedInt<2 * C> d = abs_of(twice_area_fixed(x[0], y[0], x[1], y[1], x[2], y[2]));
  if (sign_of(d) == 0) return std::numeric_limits<std::int64_t>::min();
  const auto sq = [](const FixedInt<C>& dx, const FixedInt<C>& dy) {
    return mul(dx, dx) + mul(dy, dy);
  };
  const Scaled dd = times(scaled_of_fixed(d), scaled_of_fixed(d));
  const Scaled num = times(times(scaled_of_fixed(sq(x[1] - x[0], y[1] - y[0])), scaled_of_fixed(sq(x[2] - x[0], y[2] - y[0]))),
                           scaled_of_fixed(sq((x[2] - x[0]) - (x[1] - x[0]), (y[2] - y[0]) - (y[1] - y[0]))));
  const Scaled r2 = divided(num, dd);
  const long exponent = r2.e + 62 - 2L * E;
  const std::int64_t fraction = static_cast<std::int64_t>((r2.m >> (62 - kFraction)) &
                                                          ((std::uint64_t{1} << kFraction) - 1));
  return (static_cast<std::int64_t>(exponent) << kFraction) + fraction;
}

// q * 2^-m as a canonical Rational for a native integer q (|q| < 2^126), m >= 0 (the grid
// exponents of rounded centers here): the factors 2 common to q and 2^m are removed by a
// trailing-zero count, the limbs written directly (what dyadic_rational does through GMP).
Rational dyadic_from_i128(__int128 q, long m) {
  using u128 = unsigned __int128;
  Rational r;
  if (q == 0) return r;
  u128 mag = q < 0 ? static_cast<u128>(-q) : static_cast<u128>(q);
  const std::uint64_t lo = static_cast<std::uint64_t>(mag);
  const long tz = lo != 0 ? __builtin_ctzll(lo) : 64 + __builtin_ctzll(static_cast<std::uint64_t>(mag >> 64));
  const long sh = std::min(tz, m);
  mag >>= sh;
  mpz_ptr num = mpq_numref(r.backend().data());
  const std::uint64_t limbs[2] = {static_cast<std::uint64_t>(mag), static_cast<std::uint64_t>(mag >> 64)};
  mpz_import(num, limbs[1] != 0 ? 2 : 1, -1, sizeof(std::uint64_t), 0, 0, limbs);
  if (q < 0) mpz_neg(num, num);
  if (m > sh) {
    mpz_ptr den = mpq_denref(r.backend().data());
    mpz_set_ui(den, 0);
    mpz_setbit(den, static_cast<mp_bitcnt_t>(m - sh));
  }
  return r;
}

FixedInt<2> square_of(std::uint64_t o) {
  const unsigned __int128 s = static_cast<unsigned __int128>(o) * o;  // < 2^124
  return FixedInt<2>{{static_cast<std::uint64_t>(s), static_cast<std::uint64_t>(s >> 64)}};
}

template <int C>
FixedInt<2 * C> squared(const FixedInt<C>& dx, const FixedInt<C>& dy) {
  return mul(dx, dx) + mul(dy, dy);
}

}  // namespace

std::int64_t kernel_circumradius_key(const KernelPoint& a, const KernelPoint& b,
                                     const KernelPoint& c, bool fine_at_any_width) {
  const KernelPoint* const pts[3] = {&a, &b, &c};
  Plan<3> pl;
  if (!plan(pts, pl)) {
    const Rational d = cross(b.p - a.p, c.p - a.p);
    if (d.sign() == 0) return std::numeric_limits<std::int64_t>::min();
    const Rational r2 = squared_distance(a.p, b.p) * squared_distance(b.p, c.p) *
                        squared_distance(c.p, a.p) / (d * d);
    return static_cast<std::int64_t>(floor_log2(r2)) << kFraction;
  }
  if (fine_key_applies(pts, pl.E)) return fine_key(pts, pl.E);
  if (fine_at_any_width && pl.O == 1)
    return dispatch(pl.tier, [&](auto tier) {
      constexpr int C = decltype(tier)::value;
      FixedInt<C> x[3], y[3];
      load(pl, pts, x, y);
      return fine_key_fixed(x, y, pl.E);
    });
  // floor(log2(|ab|^2 |bc|^2 |ca|^2 / d^2)) exactly, d the cross product (as the fine key).
  return dispatch(pl.tier, [&](auto tier) -> std::int64_t {
    constexpr int C = decltype(tier)::value;
    FixedInt<C> x[3], y[3];
    load(pl, pts, x, y);
    const FixedInt<2 * C> d = twice_area_fixed(x[0], y[0], x[1], y[1], x[2], y[2]);
    if (sign_of(d) == 0) return std::numeric_limits<std::int64_t>::min();
    const FixedInt<6 * C> n = mul(mul(squared(x[1] - x[0], y[1] - y[0]), squared(x[2] - x[1], y[2] - y[1])),
                                  squared(x[0] - x[2], y[0] - y[2]));
    const FixedInt<4 * C + 2> den = mul(mul(d, d), square_of(pl.O));
    const long e = floor_log2_ratio<6 * C + 2>(n, den) - 2L * pl.E;
    return static_cast<std::int64_t>(e) << kFraction;
  });
}

long kernel_floor_log2_squared_distance(const KernelPoint& a, const KernelPoint& b) {
  const KernelPoint* const pts[2] = {&a, &b};
  Plan<2> pl;
  if (!plan(pts, pl)) return floor_log2(squared_distance(a.p, b.p));
  return dispatch(pl.tier, [&](auto tier) -> long {
    constexpr int C = decltype(tier)::value;
    FixedInt<C> x[2], y[2];
    load(pl, pts, x, y);
    const FixedInt<2 * C> l = squared(x[1] - x[0], y[1] - y[0]);
    return floor_log2_ratio<2 * C + 3>(l, square_of(pl.O)) - 2L * pl.E;
  });
}

std::optional<Point2> kernel_rounded_circumcenter(const KernelPoint& a, const KernelPoint& b,
                                                  const KernelPoint& c, int k) {
  const KernelPoint* const pts[3] = {&a, &b, &c};
  Plan<3> pl;
  if (!plan(pts, pl)) return std::nullopt;
  // center = (nx, ny) / d (d != 0, any sign), held at the widest tier's sizes.
  struct Parts {
    FixedInt<3 * kKernelLimbs> nx, ny;
    FixedInt<2 * kKernelLimbs> d;
    long fl;  // floor(log2 R^2)
    bool ok;
  };
  const Parts parts = dispatch(pl.tier, [&](auto tier) -> Parts {
    constexpr int C = decltype(tier)::value;
    FixedInt<C> x[3], y[3];
    load(pl, pts, x, y);
    const FixedInt<C> ux = x[1] - x[0], uy = y[1] - y[0], vx = x[2] - x[0], vy = y[2] - y[0];
    const FixedInt<2 * C> lu = squared(ux, uy), lv = squared(vx, vy);
    const FixedInt<2 * C> cr = mul(ux, vy) - mul(uy, vx);
    if (sign_of(cr) == 0) return Parts{{}, {}, {}, 0, false};
    const FixedInt<2 * C> d = cr + cr;
    // center - a = (cx, cy) / d (geom/circumcenter.cpp's formula).
    const FixedInt<3 * C> cx = mul(lu, vy) - mul(lv, uy);
    const FixedInt<3 * C> cy = mul(lv, ux) - mul(lu, vx);
    // R^2 = (cx^2 + cy^2) / d^2 in aligned units, / (O 2^E)^2 absolutely.
    const FixedInt<6 * C> nr = mul(cx, cx) + mul(cy, cy);
    const FixedInt<4 * C + 2> dr = mul(mul(d, d), square_of(pl.O));
    const long fl = floor_log2_ratio<6 * C + 2>(nr, dr) - 2L * pl.E;
    const FixedInt<3 * C> nx = mul(resized<C>(x[0]), d) + cx, ny = mul(resized<C>(y[0]), d) + cy;
    return Parts{resized<3 * kKernelLimbs>(nx), resized<3 * kKernelLimbs>(ny), resized<2 * kKernelLimbs>(d), fl, true};
  });
  if (!parts.ok) return std::nullopt;
  // geom/circumcenter.cpp: m = ceil((2k - 1 - floor(log2 R^2)) / 2).
  const long n = 2L * k - 1 - parts.fl;
  const long m = n >= 0 ? (n + 1) / 2 : -((-n) / 2);
  // Coordinate = nx / (d * O * 2^E); rounded: round_half_even(nx * 2^m / (d O 2^E)).
  const long up = m - pl.E;  // multiply the numerator by 2^up (or the denominator by 2^-up)
  const long bits_num = std::max(bit_length(parts.nx), bit_length(parts.ny)) + std::max(up, 0L);
  const long bits_den = bit_length(parts.d) + bit_length_u64(pl.O) + std::max(-up, 0L);
  if (bits_num <= 125 && bits_den <= 125) {
    // Everything below 2^125: native 128-bit division, floor quotient, ties to even.
    using u128 = unsigned __int128;
    const auto low = [](const auto& f) {
      return static_cast<i128>((static_cast<u128>(f.w[1]) << 64) | f.w[0]);
    };
    i128 den = low(parts.d) * static_cast<i128>(pl.O);
    const bool flip = den < 0;
    if (flip) den = -den;
    if (up < 0) den <<= -up;
    const auto rounded = [&](i128 num) {
      if (flip) num = -num;
      if (up > 0) num <<= up;
      i128 q = num / den, r = num % den;
      if (r < 0) {
        q -= 1;
        r += den;
      }
      if (r > den - r || (r == den - r && (q & 1) != 0)) ++q;
      if (m >= 0) return dyadic_from_i128(q, m);
      const u128 uq = static_cast<u128>(q);
      return dyadic_rational(to_integer(FixedInt<2>{{static_cast<std::uint64_t>(uq), static_cast<std::uint64_t>(uq >> 64)}}), m);
    };
    return Point2(rounded(low(parts.nx)), rounded(low(parts.ny)));
  }
  Integer den = to_integer(parts.d) * Integer(pl.O);
  const bool flip = den < 0;
  if (flip) den = -den;
  if (up < 0) den <<= static_cast<unsigned>(-up);
  const auto rounded = [&](const Integer& num0) {
    Integer num = flip ? Integer(-num0) : num0;
    if (up > 0) num <<= static_cast<unsigned>(up);
    return dyadic_rational(round_half_even_quotient(num, den), m);
  };
  return Point2(rounded(to_integer(parts.nx)), rounded(to_integer(parts.ny)));
}

}  // namespace certmesh::cdt
