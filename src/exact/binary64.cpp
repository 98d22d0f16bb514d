// Implementation of certmesh/exact/binary64.hpp. Exact integer arithmetic throughout (GMP
// through the Integer backend); the only fixed-size integers are 53-bit significands and
// 17-digit decimal significands, both below 2^63.
#include "certmesh/exact/binary64.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"

#include <gmp.h>

#include <stdexcept>
#include <vector>

namespace certmesh {
namespace {

static_assert(sizeof(unsigned long) == 8, "significands are moved through mpz_*_ui");

constexpr std::uint64_t kHidden = std::uint64_t(1) << 52;
constexpr std::uint64_t kTwo53 = std::uint64_t(1) << 53;
constexpr int kMaxDigits = 17;

// 5^k for the exponents a binary64 needs (|decimal exponent| <= 324 plus 17 digits).
const Integer& power_of_five(long k) {
  static const std::vector<Integer> table = [] {
    std::vector<Integer> t(400);
    for (unsigned long i = 0; i < t.size(); ++i) mpz_ui_pow_ui(t[i].backend().data(), 5, i);
    return t;
  }();
  if (k < 0 || static_cast<std::size_t>(k) >= table.size())
    throw std::logic_error("binary64: power of five out of range");
  return table[static_cast<std::size_t>(k)];
}

std::int64_t power_of_ten_small(int k) {
  std::int64_t p = 1;
  for (int i = 0; i < k; ++i) p *= 10;
  return p;
}

// base * 2^two * 5^five as num / den (both positive for positive base).
struct Scaled {
  Integer num, den;
};

Scaled scaled(const Integer& base, long two, long five) {
  Scaled s{base, Integer(1)};
  if (five >= 0) s.num *= power_of_five(five);
  else s.den = power_of_five(-five);
  if (two >= 0) mpz_mul_2exp(s.num.backend().data(), s.num.backend().data(), static_cast<unsigned long>(two));
  else mpz_mul_2exp(s.den.backend().data(), s.den.backend().data(), static_cast<unsigned long>(-two));
  return s;
}

// floor(num / den) and whether the division is exact.
struct Floor {
  std::int64_t value;
  bool exact;
};

Floor floor_of(const Scaled& s) {
  Integer q, r;
  mpz_fdiv_qr(q.backend().data(), r.backend().data(), s.num.backend().data(), s.den.backend().data());
  return {static_cast<std::int64_t>(mpz_get_si(q.backend().data())), r.is_zero()};
}

long floor_div(long a, long b) {
  const long d = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? d - 1 : d;
}

Integer from_u64(std::uint64_t v) {
  Integer z;
  mpz_set_ui(z.backend().data(), static_cast<unsigned long>(v));
  return z;
}

// The printed form of digits * 10^(x - (digits.size() - 1)), see the header.
std::string format(const std::string& digits, long x, bool negative) {
  std::string out = negative ? "-" : "";
  const long nd = static_cast<long>(digits.size());
  if (x >= -4 && x < 16) {
    if (x < 0) {
      out += "0.";
      out.append(static_cast<std::size_t>(-x - 1), '0');
      out += digits;
    } else if (nd <= x + 1) {
      out += digits;
      out.append(static_cast<std::size_t>(x + 1 - nd), '0');
    } else {
      out += digits.substr(0, static_cast<std::size_t>(x + 1));
      out += '.';
      out += digits.substr(static_cast<std::size_t>(x + 1));
    }
    return out;
  }
  out += digits[0];
  if (nd > 1) {
    out += '.';
    out += digits.substr(1);
  }
  const long ax = x < 0 ? -x : x;
  out += x < 0 ? "e-" : "e+";
  if (ax < 10) out += '0';
  out += std::to_string(ax);
  return out;
}

}  // namespace

std::optional<Binary64> nearest_binary64(const Rational& x) {
  const int sign = x.sign();
  if (sign == 0) return Binary64{};
  Integer p = abs(numerator_of(x));
  const Integer q = denominator_of(x);
  const long e0 = static_cast<long>(mpz_sizeinbase(p.backend().data(), 2)) -
                  static_cast<long>(mpz_sizeinbase(q.backend().data(), 2));
  // |x| lies in [2^(e0-1), 2^(e0+1)).
  if (e0 - 1 > 1023) return std::nullopt;   // |x| >= 2^1024
  if (e0 + 1 < -1075) return Binary64{};    // |x| < 2^-1075, below half the smallest subnormal
  long e = e0;
  {
    Integer lhs = p, rhs = q;
    if (e0 >= 0) mpz_mul_2exp(rhs.backend().data(), rhs.backend().data(), static_cast<unsigned long>(e0));
    else mpz_mul_2exp(lhs.backend().data(), lhs.backend().data(), static_cast<unsigned long>(-e0));
    if (lhs < rhs) e = e0 - 1;
  }
  if (e > 1023) return std::nullopt;
  // The unit of the significand: 2^(e-52) for normal numbers, 2^-1074 below them.
  long unit = e - 52 < kBinary64MinExponent ? kBinary64MinExponent : e - 52;
  Scaled s = scaled(p, -unit, 0);
  s.den *= q;
  Integer m, r;
  mpz_tdiv_qr(m.backend().data(), r.backend().data(), s.num.backend().data(), s.den.backend().data());
  mpz_mul_2exp(r.backend().data(), r.backend().data(), 1);
  const int half = mpz_cmp(r.backend().data(), s.den.backend().data());
  std::uint64_t significand = mpz_get_ui(m.backend().data());
  if (half > 0 || (half == 0 && (significand & 1) != 0)) ++significand;
  if (significand == kTwo53) {
    significand = kHidden;
    ++unit;
  }
  if (unit > kBinary64MaxExponent) return std::nullopt;
  if (significand == 0) return Binary64{};
  return Binary64{sign < 0, significand, static_cast<int>(unit)};
}

Rational to_rational(const Binary64& b) {
  Rational r(from_u64(b.significand));
  if (b.exponent >= 0) mpq_mul_2exp(r.backend().data(), r.backend().data(), static_cast<unsigned long>(b.exponent));
  else mpq_div_2exp(r.backend().data(), r.backend().data(), static_cast<unsigned long>(-b.exponent));
  return b.negative ? Rational(-r) : r;
}

Binary64 largest_binary64() { return {false, kTwo53 - 1, kBinary64MaxExponent}; }
Binary64 smallest_binary64() { return {false, 1, kBinary64MinExponent}; }

RationalInterval rounding_interval(const Binary64& b) {
  // Half gaps in units of 2^(exponent - 2): 2 (a gap of 2^exponent) or 1 (the narrow gap
  // below a power of two, whose lower neighbour has the unit 2^(exponent - 1)).
  const bool narrow_toward_zero = b.significand == kHidden && b.exponent > kBinary64MinExponent;
  Rational quarter(1);
  if (b.exponent - 2 >= 0) mpq_mul_2exp(quarter.backend().data(), quarter.backend().data(), static_cast<unsigned long>(b.exponent - 2));
  else mpq_div_2exp(quarter.backend().data(), quarter.backend().data(), static_cast<unsigned long>(2 - b.exponent));
  const Rational v = to_rational(b);
  const Rational toward_zero = quarter * (narrow_toward_zero ? 1 : 2), away = quarter * 2;
  if (b.negative) return {v - away, v + toward_zero};
  return {v - toward_zero, v + away};
}

std::string shortest_decimal(const Binary64& b) {
  if (b.significand == 0) return "0";
  const std::uint64_t m = b.significand;
  const long u = b.exponent;
  const Integer mz = from_u64(m);
  // Decimal exponent E with 10^E <= v < 10^(E+1): estimate from floor(log2 v) with
  // 78913 / 2^18 just below log10(2), then correct exactly.
  const long log2v = static_cast<long>(mpz_sizeinbase(mz.backend().data(), 2)) - 1 + u;
  long E = floor_div(log2v * 78913, 262144);
  auto at_least_power_of_ten = [&](long k) {  // v >= 10^k
    const Scaled s = scaled(mz, u - k, -k);
    return s.num >= s.den;
  };
  while (at_least_power_of_ten(E + 1)) ++E;
  while (!at_least_power_of_ten(E)) --E;

  // Work in units of 10^(E-16): v is T + rest with 10^16 <= T < 10^17.
  const long s = kMaxDigits - 1 - E;
  const Scaled vs = scaled(mz, u + s, s);
  Integer tq, tr;
  mpz_tdiv_qr(tq.backend().data(), tr.backend().data(), vs.num.backend().data(), vs.den.backend().data());
  const std::int64_t T = static_cast<std::int64_t>(mpz_get_si(tq.backend().data()));
  const bool sticky = !tr.is_zero();
  mpz_mul_2exp(tr.backend().data(), tr.backend().data(), 1);
  const int rest_vs_half = mpz_cmp(tr.backend().data(), vs.den.backend().data());

  // The rounding interval of v (the reals whose nearest binary64 is v), in the same units;
  // its end points belong to it when m is even. Below a power of two the gap is halved.
  const bool even = (m & 1) == 0;
  const bool narrow_below = m == kHidden && u > kBinary64MinExponent;
  const Floor lo = narrow_below ? floor_of(scaled(from_u64(4 * m - 1), u - 2 + s, s))
                                : floor_of(scaled(from_u64(2 * m - 1), u - 1 + s, s));
  const Floor hi = floor_of(scaled(from_u64(2 * m + 1), u - 1 + s, s));
  auto round_trips = [&](std::int64_t c) {
    const bool above_lo = c > lo.value || (lo.exact && even && c == lo.value);
    const bool below_hi = hi.exact ? (c < hi.value || (even && c == hi.value)) : c <= hi.value;
    return above_lo && below_hi;
  };

  for (int d = 1; d <= kMaxDigits; ++d) {
    const std::int64_t unit = power_of_ten_small(kMaxDigits - d);
    const std::int64_t quotient = T / unit, remainder = T % unit;
    bool up;
    if (d < kMaxDigits) {
      const std::int64_t half = unit / 2;
      up = remainder > half || (remainder == half && (sticky || (quotient & 1) != 0));
    } else {
      up = rest_vs_half > 0 || (rest_vs_half == 0 && (quotient & 1) != 0);
    }
    const std::int64_t digits = quotient + (up ? 1 : 0);
    if (!round_trips(digits * unit)) continue;
    if (digits == power_of_ten_small(d)) return format("1", E + 1, b.negative);
    std::string text = std::to_string(digits);
    while (text.size() > 1 && text.back() == '0') text.pop_back();
    return format(text, E, b.negative);
  }
  // 17 correctly rounded significant digits always identify a binary64.
  throw std::logic_error("shortest_decimal: no round-trip decimal with 17 digits");
}

std::string binary64_decimal(const Rational& x) {
  const std::optional<Binary64> b = nearest_binary64(x);
  if (!b)
    throw InputError("the value " + to_decimal(x, 6) +
                     " is beyond the largest finite binary64 (1.7976931348623157e+308)");
  return shortest_decimal(*b);
}

}  // namespace certmesh
