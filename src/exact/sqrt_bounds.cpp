#include "certmesh/exact/sqrt_bounds.hpp"

#include "certmesh/exact/bits.hpp"

#include <gmp.h>

#include <stdexcept>
#include <string>
#include <utility>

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
  // floor(sqrt(y)) = floor(sqrt(floor(y))) for y >= 0, with y = x * 4^m = p 4^m / q, on
  // integers: sqrt(x) is on the grid exactly when y is an integer (no remainder) that is a
  // perfect square (no root remainder).
  Integer num = numerator_of(x), den = denominator_of(x), y, rest;
  if (m >= 0) mpz_mul_2exp(num.backend().data(), num.backend().data(), static_cast<mp_bitcnt_t>(2 * m));
  else mpz_mul_2exp(den.backend().data(), den.backend().data(), static_cast<mp_bitcnt_t>(-2 * m));
  mpz_tdiv_qr(y.backend().data(), rest.backend().data(), num.backend().data(), den.backend().data());
  const bool integral = rest.is_zero();
  Integer k;
  mpz_sqrtrem(k.backend().data(), rest.backend().data(), y.backend().data());
  const bool on_grid = integral && rest.is_zero();
  Rational lower = dyadic_rational(k, m);
  if (on_grid) return {lower, lower};
  ++k;
  return {std::move(lower), dyadic_rational(k, m)};
}

namespace {

// floor(n^(1/k)) and whether it is exact; n >= 0.
std::pair<Integer, bool> integer_root(const Integer& n, int k) {
  Integer r;
  const bool exact = mpz_root(r.backend().data(), n.backend().data(), static_cast<unsigned long>(k)) != 0;
  return {std::move(r), exact};
}

void require_root_arguments(const Rational& x, int k, const char* what) {
  if (x.sign() < 0 || k < 1) throw std::invalid_argument(std::string(what) + ": negative argument or order < 1");
}

}  // namespace

SqrtBounds root_bounds(const Rational& x, int k, long m) {
  require_root_arguments(x, k, "root_bounds");
  const auto [r, exact] = integer_root(floor_to_integer(x * power_of_two(static_cast<long>(k) * m)), k);
  const Rational step = power_of_two(-m);
  Rational lower = Rational(r) * step;
  bool on_grid = exact;
  if (on_grid) {  // the floor may have cut x: exact only if x itself is on the k-th power grid
    Rational p(1);
    for (int i = 0; i < k; ++i) p *= lower;
    on_grid = p == x;
  }
  Rational upper = on_grid ? lower : lower + step;
  return {std::move(lower), std::move(upper)};
}

std::optional<Rational> exact_root(const Rational& x, int k) {
  require_root_arguments(x, k, "exact_root");
  const auto [n, n_exact] = integer_root(numerator_of(x), k);
  const auto [d, d_exact] = integer_root(denominator_of(x), k);
  if (!n_exact || !d_exact) return std::nullopt;
  return Rational(n) / Rational(d);
}

Rational sqrt_lower(const Rational& x, int bits) { return sqrt_bounds(x, bits).lower; }
Rational sqrt_upper(const Rational& x, int bits) { return sqrt_bounds(x, bits).upper; }

}  // namespace certmesh
