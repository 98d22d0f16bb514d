#include "certmesh/exact/sqrt_bounds.hpp"

#include "certmesh/exact/bits.hpp"

#include <gmp.h>

#include <stdexcept>

namespace certmesh {

Integer isqrt_floor(const Integer& n) {
  if (n.sign() < 0) throw std::invalid_argument("isqrt_floor: negative argument");
  Integer r;
  mpz_sqrt(r.backend().data(), n.backend().data());
  return r;
}

SqrtBounds sqrt_bounds(const Rational& x, int bits) {
  if (x.sign() < 0) throw std::invalid_argument("sqrt_bounds: negative argument");
  if (x.is_zero()) return {Rational(0), Rational(0)};
  // Grid spacing 2^-m must be <= 2^-bits * max(1, sqrt x). With e = floor_log2(x),
  // sqrt(x) >= 2^(e/2) >= 2^floor(e/2), so m = bits - max(0, floor(e/2)) suffices.
  const long e = floor_log2(x);
  const long half_e = e >= 0 ? e / 2 : -((-e + 1) / 2);
  const long m = static_cast<long>(bits) - (half_e > 0 ? half_e : 0);
  // floor(sqrt(y)) = floor(sqrt(floor(y))) for y >= 0, with y = x * 4^m.
  const Integer k = isqrt_floor(floor_to_integer(x * power_of_two(2 * m)));
  const Rational step = power_of_two(-m);
  Rational lower = Rational(k) * step;
  Rational upper = lower * lower == x ? lower : lower + step;
  return {std::move(lower), std::move(upper)};
}

Rational sqrt_lower(const Rational& x, int bits) { return sqrt_bounds(x, bits).lower; }
Rational sqrt_upper(const Rational& x, int bits) { return sqrt_bounds(x, bits).upper; }

}  // namespace certmesh
