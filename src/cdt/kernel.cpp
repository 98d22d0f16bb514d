// Exact integer fast path of the CDT predicates (see cdt/kernel.hpp for why).
#include "certmesh/cdt/kernel.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/geom/predicates.hpp"

#include <algorithm>
#include <limits>

namespace certmesh::cdt {
namespace {

using i128 = __int128;

bool is_power_of_two(const Integer& d) { return d > 0 && (d & (d - 1)) == 0; }

int sign128(i128 v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

int bits_of(std::int64_t v) {
  std::uint64_t u = v < 0 ? static_cast<std::uint64_t>(-v) : static_cast<std::uint64_t>(v);
  int b = 0;
  while (u != 0) { ++b; u >>= 1; }
  return b;
}

// The mantissas of the given points on their common (finest) exponent, or false when an
// aligned mantissa would need more than 62 bits.
template <std::size_t N>
bool align(const KernelPoint* const (&pts)[N], std::int64_t (&x)[N], std::int64_t (&y)[N]) {
  int e = 0;
  for (const KernelPoint* p : pts) {
    if (!p->small) return false;
    e = std::max(e, p->e);
  }
  for (std::size_t i = 0; i < N; ++i) {
    const int s = e - pts[i]->e;
    if (pts[i]->bits + s > 62) return false;
    x[i] = pts[i]->mx * (std::int64_t{1} << s);
    y[i] = pts[i]->my * (std::int64_t{1} << s);
  }
  return true;
}

}  // namespace

KernelPoint make_kernel_point(const Point2& p) {
  KernelPoint k;
  k.p = p;
  const Integer dx = denominator_of(p.x), dy = denominator_of(p.y);
  if (!is_power_of_two(dx) || !is_power_of_two(dy)) return k;
  const Integer d = std::max(dx, dy);
  const long e = static_cast<long>(bit_length(d)) - 1;
  const Integer mx = numerator_of(p.x) * (d / dx), my = numerator_of(p.y) * (d / dy);
  if (bit_length(mx) > 62 || bit_length(my) > 62 || e > 1000) return k;
  k.small = true;
  k.mx = static_cast<std::int64_t>(mx);
  k.my = static_cast<std::int64_t>(my);
  k.e = static_cast<int>(e);
  k.bits = std::max(bits_of(k.mx), bits_of(k.my));
  return k;
}

int kernel_orient(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c) {
  const KernelPoint* const pts[3] = {&a, &b, &c};
  std::int64_t x[3], y[3];
  if (!align(pts, x, y)) return orient2d(a.p, b.p, c.p);
  const i128 bx = i128(x[1]) - x[0], by = i128(y[1]) - y[0];
  const i128 cx = i128(x[2]) - x[0], cy = i128(y[2]) - y[0];
  return sign128(bx * cy - by * cx);
}

int kernel_incircle(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                    const KernelPoint& d) {
  const KernelPoint* const pts[4] = {&a, &b, &c, &d};
  std::int64_t x[4], y[4];
  if (!align(pts, x, y)) return incircle(a.p, b.p, c.p, d.p);
  // Differences to d fit in 64 bits (|mantissa| < 2^62).
  std::int64_t ux[3], uy[3];
  std::int64_t m = 0;
  for (int i = 0; i < 3; ++i) {
    ux[i] = x[i] - x[3];
    uy[i] = y[i] - y[3];
    m = std::max({m, ux[i] < 0 ? -ux[i] : ux[i], uy[i] < 0 ? -uy[i] : uy[i]});
  }
  if (m < (std::int64_t{1} << 30)) {
    // |lift| < 2^61, |cross| < 2^61: each product < 2^122, the sum < 2^124.
    i128 l[3], cr[3];
    for (int i = 0; i < 3; ++i) l[i] = i128(ux[i]) * ux[i] + i128(uy[i]) * uy[i];
    cr[0] = i128(ux[1]) * uy[2] - i128(uy[1]) * ux[2];
    cr[1] = i128(ux[0]) * uy[2] - i128(uy[0]) * ux[2];
    cr[2] = i128(ux[0]) * uy[1] - i128(uy[0]) * ux[1];
    return sign128(l[0] * cr[0] - l[1] * cr[1] + l[2] * cr[2]);
  }
  Integer X[3], Y[3];
  for (int i = 0; i < 3; ++i) { X[i] = ux[i]; Y[i] = uy[i]; }
  const Integer l0 = X[0] * X[0] + Y[0] * Y[0], l1 = X[1] * X[1] + Y[1] * Y[1],
                l2 = X[2] * X[2] + Y[2] * Y[2];
  const Integer det = l0 * (X[1] * Y[2] - Y[1] * X[2]) - l1 * (X[0] * Y[2] - Y[0] * X[2]) +
                      l2 * (X[0] * Y[1] - Y[0] * X[1]);
  return sign_of(det);
}

bool kernel_all_angles_at_least(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                                const Rational& tan_phi) {
  const KernelPoint* const pts[3] = {&a, &b, &c};
  std::int64_t x[3], y[3];
  const Integer num = numerator_of(tan_phi), den = denominator_of(tan_phi);
  if (tan_phi.sign() <= 0 || !align(pts, x, y) || bit_length(num) > 62 || bit_length(den) > 62)
    return triangle_all_angles_at_least(a.p, b.p, c.p, tan_phi);
  // Edge vectors fit in 64 bits; dot products and the twice the area in 127.
  const i128 abx = i128(x[1]) - x[0], aby = i128(y[1]) - y[0];
  const i128 bcx = i128(x[2]) - x[1], bcy = i128(y[2]) - y[1];
  const i128 cax = i128(x[0]) - x[2], cay = i128(y[0]) - y[2];
  const i128 area2 = abx * (-cay) - aby * (-cax);
  if (area2 <= 0) return false;
  const i128 da = -(abx * cax + aby * cay), db = -(bcx * abx + bcy * aby),
             dc = -(cax * bcx + cay * bcy);
  const i128 worst = std::max({da, db, dc});
  const i128 p = static_cast<std::int64_t>(num), q = static_cast<std::int64_t>(den);
  i128 lhs, rhs;
  if (__builtin_mul_overflow(p, worst, &lhs) || __builtin_mul_overflow(q, area2, &rhs))
    return triangle_all_angles_at_least(a.p, b.p, c.p, tan_phi);
  return lhs <= rhs;
}

int kernel_compare_twice_area(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                              const Rational& bound) {
  const KernelPoint* const pts[3] = {&a, &b, &c};
  std::int64_t x[3], y[3];
  if (!align(pts, x, y)) return sign_of(cross(b.p - a.p, c.p - a.p) - bound);
  const i128 bx = i128(x[1]) - x[0], by = i128(y[1]) - y[0];
  const i128 cx = i128(x[2]) - x[0], cy = i128(y[2]) - y[0];
  const i128 d = bx * cy - by * cx;  // = twice the area * 2^(2e)
  const int e = std::max({a.e, b.e, c.e});
  Integer lhs = static_cast<std::int64_t>(d >> 64);
  lhs <<= 64;
  lhs += static_cast<std::uint64_t>(d & ~std::uint64_t{0});
  lhs *= denominator_of(bound);
  Integer rhs = numerator_of(bound);
  rhs <<= static_cast<unsigned>(2 * e);
  return lhs < rhs ? -1 : (lhs > rhs ? 1 : 0);
}

namespace {

// A positive number as m * 2^e with 2^62 <= m < 2^63 (truncating: keys only need monotone,
// reproducible values).
struct Scaled {
  std::uint64_t m;
  long e;
};

Scaled scaled_of(unsigned __int128 v) {
  int bits = 0;
  for (unsigned __int128 w = v; w != 0; w >>= 1) ++bits;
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

}  // namespace

std::int64_t kernel_circumradius_key(const KernelPoint& a, const KernelPoint& b,
                                     const KernelPoint& c) {
  constexpr int kFraction = 20;
  const KernelPoint* const pts[3] = {&a, &b, &c};
  std::int64_t x[3], y[3];
  if (!align(pts, x, y)) {
    const Rational d = cross(b.p - a.p, c.p - a.p);
    if (d.sign() == 0) return std::numeric_limits<std::int64_t>::min();
    const Rational r2 = squared_distance(a.p, b.p) * squared_distance(b.p, c.p) *
                        squared_distance(c.p, a.p) / (d * d);
    return static_cast<std::int64_t>(floor_log2(r2)) << kFraction;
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
  // r2.m in [2^62, 2^63): log2 R^2 = r2.e + 62 + log2(m / 2^62) - 2 e_align; the fraction
  // is taken from the mantissa's leading bits (monotone in R^2).
  const long exponent = r2.e + 62 - 2L * std::max({a.e, b.e, c.e});
  const std::int64_t fraction = static_cast<std::int64_t>((r2.m >> (62 - kFraction)) &
                                                          ((std::uint64_t{1} << kFraction) - 1));
  return (static_cast<std::int64_t>(exponent) << kFraction) + fraction;
}

long kernel_floor_log2_squared_distance(const KernelPoint& a, const KernelPoint& b) {
  const KernelPoint* const pts[2] = {&a, &b};
  std::int64_t x[2], y[2];
  if (align(pts, x, y)) {
    const i128 dx = i128(x[1]) - x[0], dy = i128(y[1]) - y[0];
    unsigned __int128 l = static_cast<unsigned __int128>(dx * dx + dy * dy);
    long bits = 0;
    while (l != 0) { ++bits; l >>= 1; }
    if (bits > 0) return bits - 1 - 2L * std::max(a.e, b.e);
  }
  return floor_log2(squared_distance(a.p, b.p));
}

}  // namespace certmesh::cdt
