// src/cdt/kernel_align.hpp (private) — bringing KernelPoints to a common denominator in a
// fixed tier (see cdt/kernel.hpp and geom/integer_predicates.hpp for the bounds).
//
//   plan(points)   -> common O = lcm(o_i), E = max(e_i), per point factor f_i = O / o_i and
//                     shift s_i = E - e_i, aligned bit length b = max(bits_i + len(f_i) + s_i)
//                     (an upper bound: len(m f) <= len(m) + len(f)), tier = fixed_tier_for_bits(b)
//   load<C>(plan)  -> x_i = mx_i * f_i * 2^s_i as FixedInt<C> (exact: |x_i| < 2^b <= 2^(64C-3))
//   dispatch(tier, f) calls f(std::integral_constant<int, C>) for the plan's C.
#pragma once

#include "certmesh/cdt/kernel.hpp"
#include "certmesh/geom/integer_predicates.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <type_traits>

namespace certmesh::cdt::detail {

template <std::size_t K>
struct Plan {
  int tier = 0;  // 1, 2 or 4 limbs
  int E = 0;
  int bits = 0;  // aligned bit length bound b
  std::uint64_t O = 1;
  std::uint64_t f[K];
  int s[K];
};

template <std::size_t K>
bool plan(const KernelPoint* const (&pts)[K], Plan<K>& pl) {
  int E = 0;
  std::uint64_t O = pts[0]->o;
  bool same = true;
  for (const KernelPoint* p : pts) {
    if (!p->small) return false;
    E = std::max(E, p->e);
    same = same && p->o == O;
  }
  int b = 0;
  if (same) {
    // The usual case (integers and dyadics: o = 1 everywhere): no factors, only shifts.
    for (std::size_t i = 0; i < K; ++i) {
      pl.f[i] = 1;
      pl.s[i] = E - pts[i]->e;
      b = std::max(b, pts[i]->bits == 0 ? 0 : pts[i]->bits + pl.s[i]);
    }
  } else {
    for (const KernelPoint* p : pts)
      if ((O = lcm_below_2_62(O, p->o)) == 0) return false;
    for (std::size_t i = 0; i < K; ++i) {
      pl.f[i] = O / pts[i]->o;
      pl.s[i] = E - pts[i]->e;
      const int bi = pts[i]->bits == 0 ? 0
                                       : pts[i]->bits + pl.s[i] +
                                             (pl.f[i] == 1 ? 0 : bit_length_u64(pl.f[i]));
      b = std::max(b, bi);
    }
  }
  pl.tier = fixed_tier_for_bits(b);
  pl.E = E;
  pl.O = O;
  pl.bits = b;
  return pl.tier != 0;
}

// The aligned coordinates as GMP integers (for aligned lengths beyond the fixed tiers);
// false when the points have no common form.
template <std::size_t K>
bool aligned_integers(const KernelPoint* const (&pts)[K], std::array<Integer, K>& x,
                      std::array<Integer, K>& y) {
  int E = 0;
  std::uint64_t O = 1;
  for (const KernelPoint* p : pts) {
    if (!p->small) return false;
    E = std::max(E, p->e);
    if ((O = lcm_below_2_62(O, p->o)) == 0) return false;
  }
  for (std::size_t i = 0; i < K; ++i) {
    const Integer f(O / pts[i]->o);
    const unsigned s = static_cast<unsigned>(E - pts[i]->e);
    x[i] = (to_integer(pts[i]->mx) * f) << s;
    y[i] = (to_integer(pts[i]->my) * f) << s;
  }
  return true;
}

template <int C>
[[gnu::always_inline]] inline FixedInt<C> aligned(const FixedInt<kKernelLimbs>& m, std::uint64_t f, int s) {
  if constexpr (C == 1) {
    // One limb: the aligned value is below 2^61, so the wrapping product and shift of the
    // low limb are exact (two's complement modulo 2^64). A zero mantissa does not bound s.
    const std::uint64_t v = m.w[0] * f;
    return FixedInt<1>{{s >= 64 ? 0 : v << s}};
  }
  FixedInt<C> x;
  if (f == 1) {
    x = resized<C>(m);
  } else {
    x = resized<C>(mul(resized<C>(m), FixedInt<1>{{f}}));
  }
  return s == 0 ? x : shifted_left(x, s);
}

template <int C, std::size_t K>
void load(const Plan<K>& pl, const KernelPoint* const (&pts)[K], FixedInt<C> (&x)[K],
          FixedInt<C> (&y)[K]) {
  for (std::size_t i = 0; i < K; ++i) {
    x[i] = aligned<C>(pts[i]->mx, pl.f[i], pl.s[i]);
    y[i] = aligned<C>(pts[i]->my, pl.f[i], pl.s[i]);
  }
}

template <class F>
decltype(auto) dispatch(int tier, F&& f) {
  switch (tier) {
    case 1: return f(std::integral_constant<int, 1>{});
    case 2: return f(std::integral_constant<int, 2>{});
    default: return f(std::integral_constant<int, 4>{});
  }
}

}  // namespace certmesh::cdt::detail
