#include "certmesh/exact/decimal.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/fixed_int.hpp"

#include <gmp.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace certmesh {

namespace {

// Exponent digits are read with saturation: any exponent past this is "huge" alike.
constexpr long long kExponentSaturation = 100'000'000'000'000'000LL;

[[noreturn]] void reject(std::string_view text, const char* why) {
  throw InputError("invalid number \"" + shorten_for_message(text) + "\": " + why);
}

[[noreturn]] void too_big(std::string_view text, std::size_t max_bits, const std::string& why) {
  throw LimitError("number \"" + shorten_for_message(text) + "\" exceeds the exact input limit of " +
                       std::to_string(max_bits) + " bits per numerator and denominator (--max-bits): " + why,
                   "--max-bits");
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Significant digits a written integer may have before it is refused unread: 2 max_bits + 1
// (see the header; the decimal case is proven to exceed max_bits beyond that).
std::size_t digit_budget(std::size_t max_bits) {
  return max_bits > (static_cast<std::size_t>(-1) - 1) / 2 ? static_cast<std::size_t>(-1) : 2 * max_bits + 1;
}

Integer power_of_ten(unsigned long e) {
  Integer p;
  mpz_ui_pow_ui(p.backend().data(), 10, e);
  return p;
}

// 10^e for the exponents of printing (binary64's range and 17 digits fall well inside):
// computed once (a function-local static, thread-safe), so that each printed number costs
// a few multiplications and one division instead of powers and Rational arithmetic.
constexpr unsigned long kCachedPowersOfTen = 400;

const Integer* cached_power_of_ten(unsigned long e) {
  static const std::vector<Integer> table = [] {
    std::vector<Integer> t(kCachedPowersOfTen);
    t[0] = 1;
    for (unsigned long k = 1; k < kCachedPowersOfTen; ++k) t[k] = t[k - 1] * 10;
    return t;
  }();
  return e < kCachedPowersOfTen ? &table[e] : nullptr;
}

// x * 10^e (e >= 0).
Integer times_power_of_ten(const Integer& x, unsigned long e) {
  if (const Integer* t = cached_power_of_ten(e)) return x * *t;
  return x * power_of_ten(e);
}

Integer digits_to_integer(std::string_view digits) {
  if (digits.empty()) return Integer(0);
  Integer z;
  mpz_set_str(z.backend().data(), std::string(digits).c_str(), 10);
  return z;
}

// Exact x * 10^e for any sign of e.
Rational scale_by_ten(const Rational& x, long e) {
  if (e >= 0) return x * Rational(power_of_ten(static_cast<unsigned long>(e)));
  return x / Rational(power_of_ten(static_cast<unsigned long>(-e)));
}

void check_bits(std::string_view text, const Rational& value, std::size_t max_bits) {
  const std::size_t p = bit_length(numerator_of(value)), q = bit_length(denominator_of(value));
  if (p > max_bits || q > max_bits)
    too_big(text, max_bits, "its exact value has a numerator of " + std::to_string(p) + " bits and a denominator of " +
                                std::to_string(q) + " bits");
}

// Reads "[+-]digits" exactly spanning `part`; `allow_sign` false for denominators.
Integer parse_integer_part(std::string_view text, std::string_view part, bool allow_sign, std::size_t max_bits) {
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
  std::string_view digits = part.substr(i);
  digits.remove_prefix(std::min(digits.find_first_not_of('0'), digits.size()));
  if (digits.size() > digit_budget(max_bits))
    too_big(text, max_bits, "it is written with " + std::to_string(digits.size()) + " significant digits");
  Integer z = digits_to_integer(digits);
  return negative ? Integer(-z) : z;
}

Rational parse_fraction(std::string_view text, std::size_t slash, std::size_t max_bits) {
  const Integer p = parse_integer_part(text, text.substr(0, slash), true, max_bits);
  const Integer q = parse_integer_part(text, text.substr(slash + 1), false, max_bits);
  if (q.is_zero()) reject(text, "zero denominator");
  Rational value(p, q);
  check_bits(text, value, max_bits);
  return value;
}

// mantissa * 10^exponent, the mantissa being the digits with the point removed. The bit
// budget is checked before any power of ten is formed (header: |net exponent| >= max_bits
// or more than 2 max_bits + 1 significant digits already exceed it).
Rational parse_decimal(std::string_view text, std::size_t max_bits) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  bool negative = false;
  if (i < n && (text[i] == '+' || text[i] == '-')) {
    negative = text[i] == '-';
    ++i;
  }
  const std::size_t int_start = i;
  while (i < n && is_digit(text[i])) ++i;
  const std::string_view int_digits = text.substr(int_start, i - int_start);
  std::string_view fraction_digits;
  if (i < n && text[i] == '.') {
    const std::size_t start = ++i;
    while (i < n && is_digit(text[i])) ++i;
    fraction_digits = text.substr(start, i - start);
  }
  if (int_digits.empty() && fraction_digits.empty()) reject(text, "expected digits");
  long long exponent = 0;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exponent_negative = false;
    if (i < n && (text[i] == '+' || text[i] == '-')) {
      exponent_negative = text[i] == '-';
      ++i;
    }
    if (i == n || !is_digit(text[i])) reject(text, "expected exponent digits");
    while (i < n && is_digit(text[i])) {
      if (exponent < kExponentSaturation) exponent = exponent * 10 + (text[i] - '0');
      ++i;
    }
    if (exponent_negative) exponent = -exponent;
  }
  if (i != n) reject(text, "unexpected character");
  std::string digits(int_digits);
  digits += fraction_digits;
  const std::size_t first = digits.find_first_not_of('0');
  if (first == std::string::npos) return Rational(0);  // 0, 0.000e99999: zero whatever the exponent
  const std::size_t last = digits.find_last_not_of('0');
  // value = m * 10^net with m = digits[first..last] (no factor 10 left in m)
  const long long net = exponent - static_cast<long long>(fraction_digits.size()) +
                        static_cast<long long>(digits.size() - 1 - last);
  const unsigned long long net_abs = net < 0 ? 0ULL - static_cast<unsigned long long>(net) : static_cast<unsigned long long>(net);
  if (net_abs >= max_bits)
    too_big(text, max_bits,
            "its decimal exponent " +
                (exponent >= kExponentSaturation || -exponent >= kExponentSaturation ? std::string("of 18 or more digits")
                                                                                     : std::to_string(net)) +
                " alone needs more bits");
  const std::size_t significant = last - first + 1;
  if (significant > digit_budget(max_bits))
    too_big(text, max_bits, "it has " + std::to_string(significant) + " significant digits");
  const Rational mantissa(digits_to_integer(std::string_view(digits).substr(first, significant)));
  const Rational value = scale_by_ten(mantissa, static_cast<long>(net));
  check_bits(text, value, max_bits);
  return negative ? Rational(-value) : value;
}

// 10^e <= x for x > 0, exactly.
bool power_of_ten_at_most(long e, const Integer& p, const Integer& q) {
  if (e >= 0) return p >= times_power_of_ten(q, static_cast<unsigned long>(e));
  return times_power_of_ten(p, static_cast<unsigned long>(-e)) >= q;
}

// The integer nearest to (p / q) * 10^s for p, q > 0, ties to even (round_half_even of the
// Rational, on integers: one division with remainder).
Integer rounded_scaled_by_ten(const Integer& p, const Integer& q, long s) {
  const Integer num = s >= 0 ? times_power_of_ten(p, static_cast<unsigned long>(s)) : p;
  const Integer den = s >= 0 ? q : times_power_of_ten(q, static_cast<unsigned long>(-s));
  return round_half_even_quotient(num, den);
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

std::string shorten_for_message(std::string_view text) {
  static const char hex[] = "0123456789abcdef";
  const bool cut = text.size() > 48;
  std::string out;
  auto append = [&](std::string_view part) {
    for (const char c : part) {
      const unsigned char u = static_cast<unsigned char>(c);
      if (u >= 0x20 && u != 0x7f) {
        out += c;
      } else {
        out += "\\x";
        out += hex[u >> 4];
        out += hex[u & 15];
      }
    }
  };
  append(cut ? text.substr(0, 24) : text);
  if (cut) {
    out += "...";
    append(text.substr(text.size() - 12));
    out += " (" + std::to_string(text.size()) + " characters)";
  }
  return out;
}

Integer parse_integer(std::string_view text, std::size_t max_bits) {
  if (max_bits < 1) throw std::invalid_argument("parse_integer: max_bits must be at least 1");
  if (text.empty()) reject(text, "empty");
  Integer z = parse_integer_part(text, text, true, max_bits);
  if (bit_length(z) > max_bits)
    too_big(text, max_bits, "it has " + std::to_string(bit_length(z)) + " bits");
  return z;
}

Rational parse_rational(std::string_view text, std::size_t max_bits) {
  if (max_bits < 1) throw std::invalid_argument("parse_rational: max_bits must be at least 1");
  if (text.empty()) reject(text, "empty");
  const std::size_t slash = text.find('/');
  if (slash != std::string_view::npos) return parse_fraction(text, slash, max_bits);
  return parse_decimal(text, max_bits);
}

namespace {

// The decimal exponent X (10^X <= p/q < 10^(X+1)) and the N digits of the rounded mantissa
// (below), for p, q > 0.
void decimal_digits(const Integer& p, const Integer& q, long n_digits, long& exponent, std::string& digits) {
  // Start from the bit lengths (log2(p/q) > e0 - 1, and 30103/100000 < log10 2), then
  // correct exactly.
  const long e0 = static_cast<long>(bit_length(p)) - static_cast<long>(bit_length(q));
  exponent = floor_div((e0 - 1) * 30103, 100000);
  while (power_of_ten_at_most(exponent + 1, p, q)) ++exponent;
  while (!power_of_ten_at_most(exponent, p, q)) --exponent;
  // N significant digits: the integer nearest to (p/q) * 10^(N-1-X).
  Integer mantissa = rounded_scaled_by_ten(p, q, n_digits - 1 - exponent);
  if (mantissa == times_power_of_ten(Integer(1), static_cast<unsigned long>(n_digits))) {  // rounded up to 10^N
    mantissa = power_of_ten(static_cast<unsigned long>(n_digits - 1));
    ++exponent;
  }
  digits = mantissa.str();  // exactly N characters
}

// The same computation in unsigned 128-bit integers for p, q < 2^64 (every coordinate of a
// refined PSLG: short dyadics over a power of ten): false when a product would not fit,
// then the Integer version runs. The comparisons 10^e <= p/q are decided even where the
// product overflows (it then exceeds the other side, which is below 2^64).
bool decimal_digits_u128(std::uint64_t p, std::uint64_t q, long n_digits, long& exponent, std::string& digits) {
  using u128 = unsigned __int128;
  constexpr long kMaxPower = 38;  // 10^38 < 2^128
  static constexpr auto kPowers = [] {
    std::array<u128, kMaxPower + 1> t{};
    t[0] = 1;
    for (std::size_t i = 1; i < t.size(); ++i) t[i] = t[i - 1] * 10;
    return t;
  }();
  const auto pow10 = [](long k) { return kPowers[static_cast<std::size_t>(k)]; };
  const auto at_most = [&](long e) {  // 10^e <= p / q
    u128 t;
    if (e >= 0) return e <= kMaxPower && !__builtin_mul_overflow(u128{q}, pow10(e), &t) && u128{p} >= t;
    return -e > kMaxPower || __builtin_mul_overflow(u128{p}, pow10(-e), &t) || t >= u128{q};
  };
  if (n_digits > kMaxPower) return false;
  const long e0 = static_cast<long>(bit_length_u64(p)) - static_cast<long>(bit_length_u64(q));
  exponent = floor_div((e0 - 1) * 30103, 100000);
  while (at_most(exponent + 1)) ++exponent;
  while (!at_most(exponent)) --exponent;
  const long s = n_digits - 1 - exponent;
  if (s > kMaxPower || -s > kMaxPower) return false;
  u128 num = p, den = q;
  if (__builtin_mul_overflow(s >= 0 ? num : den, pow10(s >= 0 ? s : -s), s >= 0 ? &num : &den)) return false;
  u128 mantissa = num / den;
  const u128 r = num % den;  // round half to even: compare r with den - r
  if (r > den - r || (r == den - r && (mantissa & 1) != 0)) ++mantissa;
  if (mantissa == pow10(n_digits)) {
    mantissa = pow10(n_digits - 1);
    ++exponent;
  }
  digits.assign(static_cast<std::size_t>(n_digits), '0');
  if (n_digits <= 19) {
    // mantissa < 10^19 < 2^64: 64-bit divisions by 10 are multiplications, 128-bit ones calls
    std::uint64_t m = static_cast<std::uint64_t>(mantissa);
    for (std::size_t i = digits.size(); i-- > 0; m /= 10) digits[i] = static_cast<char>('0' + static_cast<int>(m % 10));
    return true;
  }
  for (std::size_t i = digits.size(); i-- > 0; mantissa /= 10) digits[i] = static_cast<char>('0' + static_cast<int>(mantissa % 10));
  return true;
}

}  // namespace

std::string to_decimal(const Rational& r, int significant_digits) {
  if (significant_digits < 1) throw std::invalid_argument("to_decimal: need at least one digit");
  if (r.is_zero()) return "0";
  const long n_digits = significant_digits;
  long exponent = 0;
  std::string digits;
  const __mpz_struct* num = mpq_numref(r.backend().data());
  const __mpz_struct* den = mpq_denref(r.backend().data());
  if (!(mpz_size(num) == 1 && mpz_size(den) == 1 &&
        decimal_digits_u128(mpz_getlimbn(num, 0), mpz_getlimbn(den, 0), n_digits, exponent, digits)))
    decimal_digits(abs(numerator_of(r)), denominator_of(r), n_digits, exponent, digits);
  // Built in place (the sign, then the digits; stripping stops at the '.', which always has
  // a digit before it).
  std::string out;
  out.reserve(static_cast<std::size_t>(n_digits) + 8);
  if (r.sign() < 0) out += '-';
  if (exponent < -4 || exponent >= n_digits) {
    out += digits[0];
    out += '.';
    out.append(digits, 1);
    strip_trailing_fraction_zeros(out);
    out += exponent < 0 ? "e-" : "e+";
    out += std::to_string(exponent < 0 ? -exponent : exponent);
  } else if (exponent >= 0) {
    const std::size_t int_len = static_cast<std::size_t>(exponent) + 1;
    out.append(digits, 0, int_len);
    out += '.';
    out.append(digits, int_len);
    strip_trailing_fraction_zeros(out);
  } else {
    out += "0.";
    out.append(static_cast<std::size_t>(-exponent - 1), '0');
    out += digits;
    strip_trailing_fraction_zeros(out);
  }
  return out;
}

std::string to_fraction_string(const Rational& r) {
  // Printed from the mpq parts into one buffer (no Integer copies, no temporary strings):
  // mesh files hold hundreds of thousands of these. mpz_sizeinbase may exceed the digit
  // count by one, hence the trim.
  const __mpz_struct* num = mpq_numref(r.backend().data());
  const __mpz_struct* den = mpq_denref(r.backend().data());
  const bool whole = mpz_cmp_ui(den, 1) == 0;
  std::string s(mpz_sizeinbase(num, 10) + 2 + (whole ? 0 : mpz_sizeinbase(den, 10) + 1), '\0');
  mpz_get_str(s.data(), 10, num);
  std::size_t len = std::char_traits<char>::length(s.data());
  if (!whole) {
    s[len++] = '/';
    mpz_get_str(s.data() + len, 10, den);
    len += std::char_traits<char>::length(s.data() + len);
  }
  s.resize(len);
  return s;
}

}  // namespace certmesh
