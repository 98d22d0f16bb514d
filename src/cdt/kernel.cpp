// Exact integer predicates of the CDT (see cdt/kernel.hpp for why; bounds in
// geom/integer_predicates.hpp, alignment in kernel_align.hpp).
#include "certmesh/cdt/kernel.hpp"

#include "kernel_align.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/geom/predicates.hpp"

#include <algorithm>
#include <utility>

namespace certmesh::cdt {

using detail::dispatch;
using detail::load;
using detail::Plan;
using detail::plan;

namespace {

// make_kernel_point for coordinates whose numerators and denominators have one limb each
// (every refined PSLG point and rounded center): the same fields from 64- and 128-bit
// arithmetic. False when a mantissa would need more than 126 bits (the general code then
// decides, with the same result).
bool one_limb_kernel_form(const Point2& p, KernelPoint& k) {
  const __mpz_struct* const num[2] = {mpq_numref(p.x.backend().data()), mpq_numref(p.y.backend().data())};
  const __mpz_struct* const den[2] = {mpq_denref(p.x.backend().data()), mpq_denref(p.y.backend().data())};
  for (int i = 0; i < 2; ++i)
    if (mpz_size(num[i]) > 1 || mpz_size(den[i]) != 1) return false;
  std::uint64_t odd[2];
  int twos[2];
  for (int i = 0; i < 2; ++i) {
    const std::uint64_t d = mpz_getlimbn(den[i], 0);
    twos[i] = __builtin_ctzll(d);
    odd[i] = d >> twos[i];
    if (bit_length_u64(odd[i]) > 62) return false;
  }
  const std::uint64_t o = lcm_below_2_62(odd[0], odd[1]);
  if (o == 0) return false;
  const int e = std::max(twos[0], twos[1]);
  using u128 = unsigned __int128;
  u128 mag[2];
  int bits[2];
  for (int i = 0; i < 2; ++i) {
    const u128 scaled = static_cast<u128>(mpz_size(num[i]) == 0 ? 0 : mpz_getlimbn(num[i], 0)) * (o / odd[i]);
    const std::uint64_t hi = static_cast<std::uint64_t>(scaled >> 64);
    const int b = hi != 0 ? 128 - __builtin_clzll(hi) : bit_length_u64(static_cast<std::uint64_t>(scaled));
    const int shift = e - twos[i];
    if (b == 0) {
      mag[i] = 0;
      bits[i] = 0;
      continue;
    }
    if (b + shift > 126) return false;
    mag[i] = scaled << shift;
    bits[i] = b + shift;
  }
  FixedInt<kKernelLimbs>* const out[2] = {&k.mx, &k.my};
  for (int i = 0; i < 2; ++i) {
    FixedInt<kKernelLimbs> m{};
    m.w[0] = static_cast<std::uint64_t>(mag[i]);
    m.w[1] = static_cast<std::uint64_t>(mag[i] >> 64);
    *out[i] = mpz_sgn(num[i]) < 0 ? -m : m;
  }
  k.small = true;
  k.o = o;
  k.e = e;
  k.bits = std::max(bits[0], bits[1]);
  return true;
}

}  // namespace

KernelPoint make_kernel_point(const Point2& p) { return make_kernel_point(Point2(p)); }

KernelPoint make_kernel_point(Point2&& q) {
  KernelPoint k;
  k.p = std::move(q);
  const Point2& p = k.p;
  if (one_limb_kernel_form(p, k)) return k;
  std::uint64_t ox = 1, oy = 1;
  int ex = 0, ey = 0;
  if (!denominator_split(p.x, ox, ex) || !denominator_split(p.y, oy, ey)) return k;
  const std::uint64_t o = lcm_below_2_62(ox, oy);
  if (o == 0) return k;
  const int e = std::max(ex, ey);
  int bx = 0, by = 0;
  if (!scaled_numerator(p.x, o / ox, e - ex, kKernelMantissaBits, k.mx, bx) ||
      !scaled_numerator(p.y, o / oy, e - ey, kKernelMantissaBits, k.my, by))
    return k;
  k.small = true;
  k.o = o;
  k.e = e;
  k.bits = std::max(bx, by);
  return k;
}

int kernel_orient(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c) {
  const KernelPoint* const pts[3] = {&a, &b, &c};
  Plan<3> pl;
  if (!plan(pts, pl)) {
    std::array<Integer, 3> x, y;
    return detail::aligned_integers(pts, x, y) ? orient2d_integer(x, y) : orient2d(a.p, b.p, c.p);
  }
  return dispatch(pl.tier, [&](auto tier) {
    constexpr int C = decltype(tier)::value;
    FixedInt<C> x[3], y[3];
    load(pl, pts, x, y);
    return orient2d_fixed(x[0], y[0], x[1], y[1], x[2], y[2]);
  });
}

int kernel_incircle(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                    const KernelPoint& d) {
  const KernelPoint* const pts[4] = {&a, &b, &c, &d};
  Plan<4> pl;
  if (!plan(pts, pl)) {
    std::array<Integer, 4> x, y;
    return detail::aligned_integers(pts, x, y) ? incircle_integer(x, y) : incircle(a.p, b.p, c.p, d.p);
  }
  if (pl.bits <= kIncircle128Bits) {
    FixedInt<1> x[4], y[4];
    load(pl, pts, x, y);
    std::int64_t sx[4], sy[4];
    for (int i = 0; i < 4; ++i) {
      sx[i] = static_cast<std::int64_t>(x[i].w[0]);
      sy[i] = static_cast<std::int64_t>(y[i].w[0]);
    }
    return incircle_128(sx, sy);
  }
  return dispatch(pl.tier, [&](auto tier) {
    constexpr int C = decltype(tier)::value;
    FixedInt<C> x[4], y[4];
    load(pl, pts, x, y);
    return incircle_fixed(x, y);
  });
}

int kernel_forward(const KernelPoint& o, const KernelPoint& q, const KernelPoint& p) {
  const KernelPoint* const pts[3] = {&o, &q, &p};
  Plan<3> pl;
  if (!plan(pts, pl)) return sign_of(dot(q.p - o.p, p.p - o.p));
  return dispatch(pl.tier, [&](auto tier) {
    constexpr int C = decltype(tier)::value;
    FixedInt<C> x[3], y[3];
    load(pl, pts, x, y);
    const FixedInt<C> ux = x[1] - x[0], uy = y[1] - y[0], vx = x[2] - x[0], vy = y[2] - y[0];
    return sign_of(mul(ux, vx) + mul(uy, vy));
  });
}

bool kernel_sharper_than_60(const KernelPoint& apex, const KernelPoint& e1, const KernelPoint& e2) {
  const KernelPoint* const pts[3] = {&apex, &e1, &e2};
  Plan<3> pl;
  if (!plan(pts, pl)) {
    const Point2 u = e1.p - apex.p, v = e2.p - apex.p;
    const Rational d = dot(u, v);
    if (d.sign() <= 0) return false;
    const Rational c = cross(u, v);
    return c * c < 3 * d * d;
  }
  return dispatch(pl.tier, [&](auto tier) {
    constexpr int C = decltype(tier)::value;
    FixedInt<C> x[3], y[3];
    load(pl, pts, x, y);
    const FixedInt<C> ux = x[1] - x[0], uy = y[1] - y[0], vx = x[2] - x[0], vy = y[2] - y[0];
    const FixedInt<2 * C> d = mul(ux, vx) + mul(uy, vy), c = mul(ux, vy) - mul(uy, vx);
    if (sign_of(d) <= 0) return false;
    const FixedInt<4 * C + 1> d2 = resized<4 * C + 1>(mul(d, d)), c2 = resized<4 * C + 1>(mul(c, c));
    return compare(c2, d2 + d2 + d2) < 0;  // 3 d^2 < 2^(4b+8) fits 4C + 1 limbs
  });
}

int kernel_shortest_edge(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c) {
  const KernelPoint* const pts[3] = {&a, &b, &c};
  Plan<3> pl;
  if (!plan(pts, pl)) {
    const Rational l[3] = {squared_distance(b.p, c.p), squared_distance(c.p, a.p),
                           squared_distance(a.p, b.p)};
    int best = 0;
    for (int i = 1; i < 3; ++i)
      if (l[i] < l[best]) best = i;
    return best;
  }
  return dispatch(pl.tier, [&](auto tier) {
    constexpr int C = decltype(tier)::value;
    FixedInt<C> x[3], y[3];
    load(pl, pts, x, y);
    FixedInt<2 * C> l[3];
    for (int i = 0; i < 3; ++i) {
      const FixedInt<C> dx = x[(i + 2) % 3] - x[(i + 1) % 3], dy = y[(i + 2) % 3] - y[(i + 1) % 3];
      l[i] = mul(dx, dx) + mul(dy, dy);
    }
    int best = 0;
    for (int i = 1; i < 3; ++i)
      if (compare(l[i], l[best]) < 0) best = i;
    return best;
  });
}

KernelPoint kernel_interior_point(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c) {
  const KernelPoint* const pts[3] = {&a, &b, &c};
  Plan<3> pl;
  if (!plan(pts, pl)) return make_kernel_point((a.p + b.p + 2 * c.p) / Rational(4));
  // Sums of aligned coordinates: |x0 + x1 + 2 x2| < 2^(64C-1), no wrap.
  const auto [sx, sy] = dispatch(pl.tier, [&](auto tier) {
    constexpr int C = decltype(tier)::value;
    FixedInt<C> x[3], y[3];
    load(pl, pts, x, y);
    return std::pair<Integer, Integer>{to_integer(x[0] + x[1] + x[2] + x[2]),
                                       to_integer(y[0] + y[1] + y[2] + y[2])};
  });
  if (pl.O == 1) return make_kernel_point(Point2(dyadic_rational(sx, pl.E + 2), dyadic_rational(sy, pl.E + 2)));
  Integer den(pl.O);
  den <<= static_cast<unsigned>(pl.E + 2);
  return make_kernel_point(Point2(Rational(sx, den), Rational(sy, den)));
}

bool kernel_all_angles_at_least(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                                const Rational& tan_phi) {
  const KernelPoint* const pts[3] = {&a, &b, &c};
  Plan<3> pl;
  if (tan_phi.sign() <= 0 || !plan(pts, pl)) return triangle_all_angles_at_least(a.p, b.p, c.p, tan_phi);
  // tan(phi) in one limb (the refinement's 9-digit tangents) or in four (the 40-digit
  // bounds of the angle certificate).
  const auto test = [&](const auto& p, const auto& q) {
    return dispatch(pl.tier, [&](auto tier) {
      constexpr int C = decltype(tier)::value;
      FixedInt<C> x[3], y[3];
      load(pl, pts, x, y);
      return all_angles_at_least_fixed(x, y, p, q);
    });
  };
  FixedInt<1> p1{}, q1{};
  if (numerator_to_fixed(tan_phi, p1) && denominator_to_fixed(tan_phi, q1)) return test(p1, q1);
  FixedInt<4> p4{}, q4{};
  if (numerator_to_fixed(tan_phi, p4) && denominator_to_fixed(tan_phi, q4)) return test(p4, q4);
  return triangle_all_angles_at_least(a.p, b.p, c.p, tan_phi);
}

std::optional<LinearMipsParts> kernel_mips_parts(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c) {
  const KernelPoint* const pts[3] = {&a, &b, &c};
  Plan<3> pl;
  if (!plan(pts, pl) || pl.tier > 2) return linear_mips_parts(a.p, b.p, c.p);
  FixedInt<2> x[3], y[3];
  load(pl, pts, x, y);
  return linear_mips_parts_of_integers({x[0], y[0], x[1], y[1], x[2], y[2]});
}

KernelAreaBound make_kernel_area_bound(const Rational& bound) {
  KernelAreaBound k;
  k.value_ = bound;
  k.fixed_ = bound.sign() > 0 && numerator_to_fixed(bound, k.num_) && denominator_to_fixed(bound, k.den_);
  if (k.fixed_) {
    k.num_bits_ = bit_length(k.num_);
    k.den_bits_ = bit_length(k.den_);
  }
  return k;
}

int kernel_compare_twice_area(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                              const Rational& bound) {
  return kernel_compare_twice_area(a, b, c, make_kernel_area_bound(bound));
}

int kernel_compare_twice_area(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                              const KernelAreaBound& bound) {
  const KernelPoint* const pts[3] = {&a, &b, &c};
  Plan<3> pl;
  if (!plan(pts, pl)) return sign_of(cross(b.p - a.p, c.p - a.p) - bound.value_);
  // twice the area = d / (O 2^E)^2 with d the aligned determinant: compare d * den with
  // num * O^2 * 2^(2E) (bound = num / den > 0 in two limbs each, the refinement's case) in
  // 2C + 2 limbs, when the shifted right side fits there (|d den| < 2^(128C+127) always).
  if (bound.fixed_) {
    const int c = dispatch(pl.tier, [&](auto tier) {
      constexpr int C = decltype(tier)::value;
      constexpr int W = 2 * C + 2;
      FixedInt<C> x[3], y[3];
      load(pl, pts, x, y);
      const FixedInt<2 * C> d = twice_area_fixed(x[0], y[0], x[1], y[1], x[2], y[2]);
      if (sign_of(d) <= 0) return -1;  // the bound is positive
      if (pl.O == 1) {
        // Bit lengths first: 2^(ld + lden - 2) <= d den < 2^(ld + lden) against
        // 2^(lnum + 2E - 1) <= num 2^(2E) < 2^(lnum + 2E) decide most triangles.
        const int lhs_bits = bit_length(d) + bound.den_bits_, rhs_bits = bound.num_bits_ + 2 * pl.E;
        if (lhs_bits < rhs_bits) return -1;
        if (lhs_bits - 2 >= rhs_bits) return 1;
      }
      const FixedInt<4> r = pl.O == 1 ? resized<4>(bound.num_) : mul(bound.num_, mul(FixedInt<1>{{pl.O}}, FixedInt<1>{{pl.O}}));
      if (bit_length(r) + 2 * pl.E > 64 * W - 2) return 2;  // GMP below
      const FixedInt<W> lhs = mul(d, bound.den_);
      return compare(lhs, shifted_left(resized<W>(r), 2 * pl.E));
    });
    if (c != 2) return c;
  }
  const Integer d = dispatch(pl.tier, [&](auto tier) {
    constexpr int C = decltype(tier)::value;
    FixedInt<C> x[3], y[3];
    load(pl, pts, x, y);
    return to_integer(twice_area_fixed(x[0], y[0], x[1], y[1], x[2], y[2]));
  });
  Integer lhs = d * denominator_of(bound.value_);
  Integer rhs = numerator_of(bound.value_) * Integer(pl.O) * Integer(pl.O);
  rhs <<= static_cast<unsigned>(2 * pl.E);
  return lhs < rhs ? -1 : (lhs > rhs ? 1 : 0);
}

}  // namespace certmesh::cdt
