#include "certmesh/exact/decimal.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"

#include <gmp.h>

#include <cstddef>
#include <stdexcept>

namespace certmesh {

namespace {

[[noreturn]] void reject(std::string_view text, const char* why) {
  throw InputError("invalid number \"" + std::string(text) + "\": " + why);
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

Integer power_of_ten(unsigned long e) {
  Integer p;
  mpz_ui_pow_ui(p.backend().data(), 10, e);
  return p;
}

Integer digits_to_integer(const std::string& digits) {
  if (digits.empty()) return Integer(0);
  Integer z;
  mpz_set_str(z.backend().data(), digits.c_str(), 10);
  return z;
}

// Exact x * 10^e for any sign of e.
Rational scale_by_ten(const Rational& x, long e) {
  if (e >= 0) return x * Rational(power_of_ten(static_cast<unsigned long>(e)));
  return x / Rational(power_of_ten(static_cast<unsigned long>(-e)));
}

// Reads "[+-]digits" exactly spanning `part`; `allow_sign` false for denominators.
Integer parse_integer_part(std::string_view text, std::string_view part, bool allow_sign) {
  std::size_t i = 0;
  bool negative = false;
  if (allow_sign && i < part.size() && (part[i] == '+' || part[i] == '-')) {
    negative = part[i] == '-';
    ++i;
  }
  if (i == part.size()) reject(text, "expected digits");
  for (std::size_t j = i; j < part.size(); ++j) {
    if (!is_digit(part[j])) reject(text, "unexpected character in integer");
  }
  Integer z = digits_to_integer(std::string(part.substr(i)));
  return negative ? Integer(-z) : z;
}

Rational parse_fraction(std::string_view text, std::size_t slash) {
  const Integer p = parse_integer_part(text, text.substr(0, slash), true);
  const Integer q = parse_integer_part(text, text.substr(slash + 1), false);
  if (q.is_zero()) reject(text, "zero denominator");
  return Rational(p, q);
}

Rational parse_decimal(std::string_view text) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  bool negative = false;
  if (i < n && (text[i] == '+' || text[i] == '-')) {
    negative = text[i] == '-';
    ++i;
  }
  std::string digits;  // integer and fraction digits, the mantissa without its point
  while (i < n && is_digit(text[i])) digits += text[i++];
  std::size_t fraction_digits = 0;
  if (i < n && text[i] == '.') {
    ++i;
    while (i < n && is_digit(text[i])) {
      digits += text[i++];
      ++fraction_digits;
    }
  }
  if (digits.empty()) reject(text, "expected digits");
  long exponent = 0;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exponent_negative = false;
    if (i < n && (text[i] == '+' || text[i] == '-')) {
      exponent_negative = text[i] == '-';
      ++i;
    }
    if (i == n || !is_digit(text[i])) reject(text, "expected exponent digits");
    while (i < n && is_digit(text[i])) {
      exponent = exponent * 10 + (text[i++] - '0');
      if (exponent > kMaxDecimalExponent) reject(text, "exponent out of range");
    }
    if (exponent_negative) exponent = -exponent;
  }
  if (i != n) reject(text, "unexpected character");
  const Rational mantissa(digits_to_integer(digits));
  const Rational value = scale_by_ten(mantissa, exponent - static_cast<long>(fraction_digits));
  return negative ? Rational(-value) : value;
}

// 10^e <= x for x > 0, exactly.
bool power_of_ten_at_most(long e, const Integer& p, const Integer& q) {
  if (e >= 0) return p >= q * power_of_ten(static_cast<unsigned long>(e));
  return p * power_of_ten(static_cast<unsigned long>(-e)) >= q;
}

long floor_div(long a, long b) {
  const long d = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? d - 1 : d;
}

void strip_trailing_fraction_zeros(std::string& s) {
  if (s.find('.') == std::string::npos) return;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
}

}  // namespace

Integer parse_integer(std::string_view text) {
  if (text.empty()) reject(text, "empty");
  return parse_integer_part(text, text, true);
}

Rational parse_rational(std::string_view text) {
  if (text.empty()) reject(text, "empty");
  const std::size_t slash = text.find('/');
  if (slash != std::string_view::npos) return parse_fraction(text, slash);
  return parse_decimal(text);
}

std::string to_decimal(const Rational& r, int significant_digits) {
  if (significant_digits < 1) throw std::invalid_argument("to_decimal: need at least one digit");
  if (r.is_zero()) return "0";
  const long n_digits = significant_digits;
  const Integer p = abs(numerator_of(r)), q = denominator_of(r);
  // Decimal exponent E with 10^E <= |r| < 10^(E+1): start from the bit lengths
  // (log2|r| > e0 - 1, and 30103/100000 < log10 2), then correct exactly.
  const long e0 = static_cast<long>(bit_length(p)) - static_cast<long>(bit_length(q));
  long exponent = floor_div((e0 - 1) * 30103, 100000);
  while (power_of_ten_at_most(exponent + 1, p, q)) ++exponent;
  while (!power_of_ten_at_most(exponent, p, q)) --exponent;
  // N significant digits: the integer nearest to |r| * 10^(N-1-E).
  Integer mantissa = round_half_even(scale_by_ten(Rational(p, q), n_digits - 1 - exponent));
  if (mantissa == power_of_ten(static_cast<unsigned long>(n_digits))) {  // rounded up to 10^N
    mantissa = power_of_ten(static_cast<unsigned long>(n_digits - 1));
    ++exponent;
  }
  const std::string digits = mantissa.str();  // exactly N characters
  std::string out = r.sign() < 0 ? "-" : "";
  if (exponent < -4 || exponent >= n_digits) {
    std::string m = digits.substr(0, 1);
    m += '.';
    m += digits.substr(1);
    strip_trailing_fraction_zeros(m);
    out += m;
    out += exponent < 0 ? "e-" : "e+";
    out += std::to_string(exponent < 0 ? -exponent : exponent);
  } else if (exponent >= 0) {
    const std::size_t int_len = static_cast<std::size_t>(exponent) + 1;
    std::string m = digits.substr(0, int_len);
    m += '.';
    m += digits.substr(int_len);
    strip_trailing_fraction_zeros(m);
    out += m;
  } else {
    std::string m = "0.";
    m.append(static_cast<std::size_t>(-exponent - 1), '0');
    m += digits;
    strip_trailing_fraction_zeros(m);
    out += m;
  }
  return out;
}

std::string to_fraction_string(const Rational& r) {
  const Integer q = denominator_of(r);
  std::string s = numerator_of(r).str();
  if (q != 1) {
    s += '/';
    s += q.str();
  }
  return s;
}

}  // namespace certmesh
