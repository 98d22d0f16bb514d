// Implementation of certmesh/exact/tan_bounds.hpp (the proof is in the header).
#include "certmesh/exact/tan_bounds.hpp"

#include "certmesh/exact/bits.hpp"

#include <stdexcept>
#include <utility>

namespace certmesh {
namespace {

struct Bracket {
  Rational lo, hi;
};

// Sum of an alternating series with strictly decreasing |terms| (from term 1 on), given
// as term(k) -> k-th term (signed); stops when |term| < eps. The limit lies between the
// last two partial sums.
template <class Term>
Bracket alternating_sum(Term term, const Rational& eps) {
  Rational sum = term(0);
  Rational previous = sum;
  for (long k = 1;; ++k) {
    const Rational t = term(k);
    previous = sum;
    sum += t;
    if (k >= 2 && abs(t) < eps) break;
  }
  return previous < sum ? Bracket{previous, sum} : Bracket{sum, previous};
}

// atan(1/m) for an integer m >= 2.
Bracket atan_inverse(long m, const Rational& eps) {
  const Rational y(1, m);
  const Rational y2 = y * y;
  Rational power = y;  // y^(2k+1), updated as k grows
  long last = 0;
  return alternating_sum(
      [&](long k) {
        while (last < k) {
          power *= y2;
          ++last;
        }
        Rational t = power / Rational(2 * k + 1);
        return (k % 2 == 0) ? t : Rational(-t);
      },
      eps);
}

Bracket pi_bracket(const Rational& eps) {
  const Bracket a5 = atan_inverse(5, eps);
  const Bracket a239 = atan_inverse(239, eps);
  return {Rational(16) * a5.lo - Rational(4) * a239.hi, Rational(16) * a5.hi - Rational(4) * a239.lo};
}

// sum (-1)^k x^(2k+first) / (2k+first)!  (first = 1: sin, first = 0: cos).
Bracket sin_or_cos(const Rational& x, int first, const Rational& eps) {
  const Rational x2 = x * x;
  Rational t = first == 1 ? x : Rational(1);  // current term, |t| = x^n / n!
  long n = first;
  long last = 0;
  return alternating_sum(
      [&](long k) {
        while (last < k) {
          t *= -x2 / Rational((n + 1) * (n + 2));
          n += 2;
          ++last;
        }
        return t;
      },
      eps);
}

}  // namespace

TanBounds tan_degrees_bounds(const Rational& degrees, int bits) {
  if (degrees <= 0 || degrees >= 90) {
    throw std::invalid_argument("tan_degrees_bounds: degrees must be in (0, 90)");
  }
  if (bits < 1) throw std::invalid_argument("tan_degrees_bounds: bits must be >= 1");
  for (long precision = bits + 16;; precision *= 2) {
    const Rational eps = power_of_two(-precision);
    const Bracket pi = pi_bracket(eps);
    // Dyadic outward rounding keeps the series' numbers small.
    const Rational x_lo = round_to_dyadic(degrees * pi.lo / 180, precision) - eps;
    const Rational x_hi = round_to_dyadic(degrees * pi.hi / 180, precision) + eps;
    const Rational sin_lo = sin_or_cos(x_lo, 1, eps).lo;
    const Rational cos_hi = sin_or_cos(x_lo, 0, eps).hi;
    const Rational sin_hi = sin_or_cos(x_hi, 1, eps).hi;
    const Rational cos_lo = sin_or_cos(x_hi, 0, eps).lo;
    if (sin_lo <= 0 || cos_lo <= 0) continue;  // too coarse to separate from 0 or 90 degrees
    // Outward rounding to the grid 2^-(bits+2): short numbers, still strict bounds.
    const long grid = bits + 2;
    const Rational step = power_of_two(-grid);
    TanBounds b{Rational(floor_to_integer((sin_lo / cos_hi) / step)) * step,
                Rational(ceil_to_integer((sin_hi / cos_lo) / step)) * step};
    if (b.lower <= 0) continue;
    const Rational scale = b.lower > 1 ? b.lower : Rational(1);
    if (b.upper - b.lower <= power_of_two(-bits) * scale) return b;
  }
}

namespace {

// 10^-decimals, and bounds narrow enough that rounding to that unit dominates.
std::pair<Rational, TanBounds> unit_and_bounds(const Rational& degrees, int decimals) {
  if (decimals < 1) throw std::invalid_argument("tan_degrees_below/above: decimals must be >= 1");
  Integer ten_power = 1;
  for (int i = 0; i < decimals; ++i) ten_power *= 10;
  return {Rational(Integer(1), ten_power), tan_degrees_bounds(degrees, 4 * decimals + 8)};
}

}  // namespace

Rational tan_degrees_below(const Rational& degrees, int decimals) {
  const auto [unit, b] = unit_and_bounds(degrees, decimals);
  // floor(lower / unit) * unit <= lower < tan.
  return Rational(floor_to_integer(b.lower / unit)) * unit;
}

Rational tan_degrees_above(const Rational& degrees, int decimals) {
  const auto [unit, b] = unit_and_bounds(degrees, decimals);
  return Rational(ceil_to_integer(b.upper / unit)) * unit;
}

}  // namespace certmesh
