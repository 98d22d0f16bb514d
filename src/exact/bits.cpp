#include "certmesh/exact/bits.hpp"

#include <gmp.h>

#include <stdexcept>

namespace certmesh {

std::size_t bit_length(const Integer& z) {
  if (z.is_zero()) return 0;
  return mpz_sizeinbase(z.backend().data(), 2);
}

std::size_t bit_length(const Rational& r) {
  // Read in place (numerator_of / denominator_of would copy both integers).
  const __mpz_struct* num = mpq_numref(r.backend().data());
  const std::size_t n = mpz_sgn(num) == 0 ? 0 : mpz_sizeinbase(num, 2);
  const std::size_t d = mpz_sizeinbase(mpq_denref(r.backend().data()), 2);
  return n > d ? n : d;
}

Rational power_of_two(long e) {
  Integer p = 1;
  const unsigned long shift = e >= 0 ? static_cast<unsigned long>(e) : 0UL - static_cast<unsigned long>(e);
  mpz_mul_2exp(p.backend().data(), p.backend().data(), shift);
  return e >= 0 ? Rational(p) : Rational(Integer(1), p);
}

Integer floor_to_integer(const Rational& x) {
  Integer q;
  mpz_fdiv_q(q.backend().data(), mpq_numref(x.backend().data()), mpq_denref(x.backend().data()));
  return q;
}

Integer ceil_to_integer(const Rational& x) {
  Integer q;
  mpz_cdiv_q(q.backend().data(), mpq_numref(x.backend().data()), mpq_denref(x.backend().data()));
  return q;
}

Integer round_half_even(const Rational& x) { return round_half_even_quotient(numerator_of(x), denominator_of(x)); }

Integer round_half_even_quotient(const Integer& num, const Integer& den) {
  Integer q, r;
  mpz_fdiv_qr(q.backend().data(), r.backend().data(), num.backend().data(), den.backend().data());
  r <<= 1;  // 0 <= 2r < 2 den
  const int c = r.compare(den);
  if (c > 0 || (c == 0 && mpz_odd_p(q.backend().data()))) ++q;
  return q;
}

namespace {

// x 2^m as the unreduced fraction num / den (den > 0): the numerator or the denominator
// shifted, into the caller's integers (no Rational product, no gcd before a rounding).
void times_power_of_two_parts(const Rational& x, long m, Integer& num, Integer& den) {
  const __mpz_struct* n = mpq_numref(x.backend().data());
  const __mpz_struct* d = mpq_denref(x.backend().data());
  if (m >= 0) {
    mpz_mul_2exp(num.backend().data(), n, static_cast<mp_bitcnt_t>(m));
    mpz_set(den.backend().data(), d);
  } else {
    mpz_set(num.backend().data(), n);
    mpz_mul_2exp(den.backend().data(), d, static_cast<mp_bitcnt_t>(-m));
  }
}

// floor (or with `up` the ceiling) of x 2^m; the parts go to scratch integers (they keep
// their largest allocation per thread).
Integer rounded_times_power_of_two(const Rational& x, long m, bool up) {
  thread_local Integer num, den;
  times_power_of_two_parts(x, m, num, den);
  Integer q;
  (up ? mpz_cdiv_q : mpz_fdiv_q)(q.backend().data(), num.backend().data(), den.backend().data());
  return q;
}

}  // namespace

Rational round_to_dyadic(const Rational& x, long m) {
  Integer num, den;
  times_power_of_two_parts(x, m, num, den);
  return dyadic_rational(round_half_even_quotient(num, den), m);
}

Integer floor_times_power_of_two(const Rational& x, long m) { return rounded_times_power_of_two(x, m, false); }

Integer ceil_times_power_of_two(const Rational& x, long m) { return rounded_times_power_of_two(x, m, true); }

Rational floor_to_dyadic(const Rational& x, long m) { return dyadic_rational(floor_times_power_of_two(x, m), m); }

Rational ceil_to_dyadic(const Rational& x, long m) { return dyadic_rational(ceil_times_power_of_two(x, m), m); }

namespace {

// The grid exponent that leaves x (nonzero) 64 significant bits.
long significant_grid(const Rational& x) { return 63 - floor_log2(abs(x)); }

}  // namespace

Rational short_lower_bound(const Rational& x, const std::optional<Rational>& keep) {
  if (bit_length(x) <= kShortBoundBits) return x;
  const Rational r = floor_to_dyadic(x, significant_grid(x));
  return keep && *keep <= x && r < *keep ? *keep : r;
}

Rational short_upper_bound(const Rational& x, const std::optional<Rational>& keep) {
  if (bit_length(x) <= kShortBoundBits) return x;
  const Rational r = ceil_to_dyadic(x, significant_grid(x));
  return keep && x <= *keep && *keep < r ? *keep : r;
}

Rational dyadic_rational(const Integer& k, long m) {
  Rational r(k);
  if (m > 0) mpq_div_2exp(r.backend().data(), r.backend().data(), static_cast<mp_bitcnt_t>(m));
  if (m < 0) mpq_mul_2exp(r.backend().data(), r.backend().data(), static_cast<mp_bitcnt_t>(-m));
  return r;
}

namespace {
std::size_t hash_of_mpz(const __mpz_struct* z, std::size_t h) {
  const int size = z->_mp_size < 0 ? -z->_mp_size : z->_mp_size;
  h ^= static_cast<std::size_t>(z->_mp_size) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  for (int i = 0; i < size; ++i)
    h ^= static_cast<std::size_t>(z->_mp_d[i]) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h;
}
}  // namespace

std::size_t hash_of(const Rational& r) {
  return hash_of_mpz(mpq_denref(r.backend().data()), hash_of_mpz(mpq_numref(r.backend().data()), 0));
}

Integer lcm_of(const Integer& a, const Integer& b) {
  Integer l;
  mpz_lcm(l.backend().data(), a.backend().data(), b.backend().data());
  return l;
}

CommonDenominator common_denominator_of(const std::vector<const Rational*>& values) {
  CommonDenominator c;
  c.den = 1;
  for (const Rational* v : values) {
    const __mpz_struct* d = mpq_denref(v->backend().data());
    if (mpz_cmp_ui(d, 1) != 0 && !mpz_divisible_p(c.den.backend().data(), d))
      mpz_lcm(c.den.backend().data(), c.den.backend().data(), d);
  }
  c.num.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const __mpz_struct* d = mpq_denref(values[i]->backend().data());
    if (mpz_cmp(d, c.den.backend().data()) == 0) {  // the usual case: one denominator throughout
      mpz_set(c.num[i].backend().data(), mpq_numref(values[i]->backend().data()));
      continue;
    }
    mpz_divexact(c.num[i].backend().data(), c.den.backend().data(), d);
    mpz_mul(c.num[i].backend().data(), c.num[i].backend().data(), mpq_numref(values[i]->backend().data()));
  }
  return c;
}

void assign_weighted_sum(Integer& out, const Integer (&w)[3], const Integer& a, const Integer& b,
                         const Integer& c) {
  mpz_mul(out.backend().data(), w[0].backend().data(), a.backend().data());
  mpz_addmul(out.backend().data(), w[1].backend().data(), b.backend().data());
  mpz_addmul(out.backend().data(), w[2].backend().data(), c.backend().data());
}

long floor_log2(const Rational& x) {
  if (x.sign() <= 0) throw std::invalid_argument("floor_log2: argument must be positive");
  const __mpz_struct* p = mpq_numref(x.backend().data());
  const __mpz_struct* q = mpq_denref(x.backend().data());
  const long e0 = static_cast<long>(mpz_sizeinbase(p, 2)) - static_cast<long>(mpz_sizeinbase(q, 2));
  // x lies in (2^(e0-1), 2^(e0+1)), so the answer is e0 or e0 - 1: compare p with q 2^e0,
  // the shifted side in a scratch integer (no copies)
  thread_local Integer shifted;
  if (e0 >= 0) {
    mpz_mul_2exp(shifted.backend().data(), q, static_cast<unsigned long>(e0));
    return mpz_cmp(p, shifted.backend().data()) >= 0 ? e0 : e0 - 1;
  }
  mpz_mul_2exp(shifted.backend().data(), p, static_cast<unsigned long>(-e0));
  return mpz_cmp(shifted.backend().data(), q) >= 0 ? e0 : e0 - 1;
}

Integer integer_product_difference(const Rational& p, const Rational& q, const Rational& r, const Rational& s) {
  Integer t;
  mpz_mul(t.backend().data(), mpq_numref(p.backend().data()), mpq_numref(q.backend().data()));
  mpz_submul(t.backend().data(), mpq_numref(r.backend().data()), mpq_numref(s.backend().data()));
  return t;
}

}  // namespace certmesh
