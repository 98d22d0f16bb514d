// Tests of the exact kernel: decimal parse/print, bit lengths, dyadic rounding,
// square-root brackets. Random data from fixed seeds; every check is an exact
// property computed independently of the code under test.
#include <doctest/doctest.h>

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/fixed_int.hpp"
#include "certmesh/exact/gmp_pool.hpp"
#include "certmesh/exact/parallel.hpp"
#include "certmesh/exact/simplest_rational.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"

#include <random>
#include <string>
#include <vector>

using namespace certmesh;

namespace {

// Uniform-ish integer with up to `bits` bits, random sign when `signed_`.
Integer random_integer(std::mt19937& rng, int bits, bool signed_ = true) {
  Integer z = 0;
  const int used = std::uniform_int_distribution<int>(1, bits)(rng);
  for (int i = 0; i < used; i += 16) z = z * 65536 + Integer(rng() & 0xffffu);
  z = z % (Integer(1) << used);
  if (signed_ && (rng() & 1u)) z = -z;
  return z;
}

Rational random_rational(std::mt19937& rng, int bits) {
  const Integer q = random_integer(rng, bits, false) + 1;
  return Rational(random_integer(rng, bits), q);
}

Rational ten_to(long e) {
  Rational r = 1;
  for (long i = 0; i < (e >= 0 ? e : -e); ++i) r *= 10;
  return e >= 0 ? r : Rational(1) / r;
}

Rational two_to(long e) {
  Rational r = 1;
  for (long i = 0; i < (e >= 0 ? e : -e); ++i) r *= 2;
  return e >= 0 ? r : Rational(1) / r;
}

// floor(log10 |x|) by repeated multiplication, x != 0.
long naive_decimal_exponent(const Rational& x) {
  Rational a = abs(x);
  long e = 0;
  while (a >= 10) { a /= 10; ++e; }
  while (a < 1) { a *= 10; --e; }
  return e;
}

bool is_integer(const Rational& r) { return denominator_of(r) == 1; }

}  // namespace

TEST_CASE("parse_rational reads every accepted form exactly") {
  CHECK(parse_rational("12") == Rational(12));
  CHECK(parse_rational("-3/7") == Rational(-3, 7));
  CHECK(parse_rational("+2") == Rational(2));
  CHECK(parse_rational("0.125") == Rational(1, 8));
  CHECK(parse_rational("-.5") == Rational(-1, 2));
  CHECK(parse_rational("5.") == Rational(5));
  CHECK(parse_rational("1e-3") == Rational(1, 1000));
  CHECK(parse_rational("1.5E+10") == Rational(15000000000LL));
  CHECK(parse_rational("-2.5e3") == Rational(-2500));
  CHECK(parse_rational("6/4") == Rational(3, 2));
  CHECK(parse_rational("-0") == Rational(0));
  CHECK(parse_rational("0/5") == Rational(0));
  CHECK(parse_rational("007.50") == Rational(15, 2));
  CHECK(parse_rational("1e0000000000000000000000005") == Rational(100000));
  CHECK(parse_rational("0.1") == Rational(1, 10));
  CHECK(parse_integer("-123") == Integer(-123));
  CHECK(parse_integer("+0") == Integer(0));
}

TEST_CASE("malformed numbers are InputErrors that quote the text") {
  const std::vector<std::string> bad = {"",     " 1",   "1 ",    "abc", "1.2.3", "0x10", "inf",
                                        "nan",  "1e",   "1e+",   "--1", "+-1",   "1/2/3", "1.5/2",
                                        "1/0",  "1/-2", "/2",    "1/",  ".",     "-",     "e5",
                                        "1e5.", "1,5",  "1e1e1", "٣",   "1/0x2"};
  for (const auto& s : bad) {
    CAPTURE(s);
    bool thrown = false;
    try {
      parse_rational(s);
    } catch (const InputError& e) {
      thrown = true;
      CHECK(std::string(e.what()).find("\"" + s + "\"") != std::string::npos);
    }
    CHECK(thrown);
  }
  for (const std::string s : {"1.5", "1e3", "1/2", "", "x", "--2"}) {
    CAPTURE(s);
    CHECK_THROWS_AS(parse_integer(s), InputError);
  }
}

TEST_CASE("huge values parse exactly") {
  std::mt19937 rng(11);
  std::string digits = "9";
  for (int i = 0; i < 400; ++i) digits += static_cast<char>('0' + rng() % 10);
  CHECK(parse_rational(digits) == Rational(Integer(digits)));
  CHECK(parse_rational("-" + digits + "/" + digits + "0") == Rational(-1, 10));
  // beyond the default bit limit only with an explicit max_bits (10^100000: 332193 bits)
  CHECK(parse_rational("1e100000", 400000) == Rational(pow(Integer(10), 100000)));
  CHECK(parse_rational("-3e-100000", 400000) == Rational(Integer(-3), pow(Integer(10), 100000)));
  CHECK(parse_rational("1." + digits + "e401") == Rational(Integer("1" + digits)));  // 401 fraction digits
}

TEST_CASE("to_fraction_string round trips and is canonical") {
  std::mt19937 rng(1);
  for (int i = 0; i < 2000; ++i) {
    const Rational x = random_rational(rng, 1 + i % 300);
    const std::string s = to_fraction_string(x);
    CAPTURE(s);
    CHECK(parse_rational(s) == x);
    const auto slash = s.find('/');
    if (slash == std::string::npos) {
      CHECK(is_integer(x));
    } else {
      const Integer p = parse_integer(s.substr(0, slash)), q = parse_integer(s.substr(slash + 1));
      CHECK(q > 1);
      CHECK(gcd(p, q) == 1);
    }
  }
  CHECK(to_fraction_string(Rational(-6, 4)) == "-3/2");
  CHECK(to_fraction_string(Rational(0)) == "0");
}

TEST_CASE("to_decimal known values") {
  CHECK(to_decimal(Rational(0)) == "0");
  CHECK(to_decimal(Rational(1, 8)) == "0.125");
  CHECK(to_decimal(Rational(-3)) == "-3");
  CHECK(to_decimal(Rational(100)) == "100");
  CHECK(to_decimal(Rational(1, 3)) == "0.33333333333333333");
  CHECK(to_decimal(Rational(2, 3), 5) == "0.66667");
  CHECK(to_decimal(Rational(-2, 3), 1) == "-0.7");
  CHECK(to_decimal(Rational(1, 10000)) == "0.0001");
  CHECK(to_decimal(Rational(1, 100000)) == "1e-5");
  CHECK(to_decimal(Rational(1, 10000000)) == "1e-7");
  CHECK(to_decimal(ten_to(20)) == "1e+20");
  CHECK(to_decimal(Rational(123456), 3) == "1.23e+5");
  CHECK(to_decimal(Rational(12345), 5) == "12345");
  CHECK(to_decimal(Rational(-15, 1000), 17) == "-0.015");
  // Round half to even.
  CHECK(to_decimal(Rational(1, 8), 2) == "0.12");
  CHECK(to_decimal(Rational(3, 8), 2) == "0.38");
  CHECK(to_decimal(Rational(5, 2), 1) == "2");
  CHECK(to_decimal(Rational(7, 2), 1) == "4");
  CHECK(to_decimal(Rational(19, 2), 1) == "1e+1");  // 9.5 rounds up to the next decade
  CHECK(to_decimal(Rational(99999), 3) == "1e+5");
  CHECK(to_decimal(Rational(-999, 1000), 2) == "-1");
  CHECK_THROWS_AS(to_decimal(Rational(1), 0), std::invalid_argument);
}

TEST_CASE("to_decimal with 40 digits prints dyadic values p/2^k exactly") {
  std::mt19937 rng(2);
  for (int i = 0; i < 2000; ++i) {
    const Rational x = Rational(random_integer(rng, 20)) * two_to(-static_cast<long>(rng() % 21));
    const std::string s = to_decimal(x, 40);
    CAPTURE(s);
    CHECK(parse_rational(s) == x);
  }
}

TEST_CASE("to_decimal is correctly rounded and formatted like %g") {
  std::mt19937 rng(3);
  for (int i = 0; i < 3000; ++i) {
    Rational x = random_rational(rng, 1 + i % 120);
    if (x.is_zero()) continue;
    if (i % 3 == 0) x *= ten_to(static_cast<long>(rng() % 61) - 30);
    const int n = 1 + static_cast<int>(rng() % 25);
    const std::string s = to_decimal(x, n);
    CAPTURE(x);
    CAPTURE(n);
    CAPTURE(s);
    const Rational y = parse_rational(s);
    REQUIRE(!y.is_zero());
    CHECK(sign_of(y) == sign_of(x));
    const long ex = naive_decimal_exponent(x), ey = naive_decimal_exponent(y);
    CHECK((ey == ex || ey == ex + 1));
    // y has at most n significant digits...
    CHECK(is_integer(y * ten_to(n - 1 - ey)));
    // ...and is the nearest such number (ties to even): the candidates one unit
    // of the last place away are not closer.
    const Rational ulp = ten_to(ex - n + 1);
    const Rational err = abs(x - y);
    CHECK(2 * err <= ulp);
    CHECK(abs(x - (y + ulp)) >= err);
    CHECK(abs(x - (y - ulp)) >= err);
    if (2 * err == ulp) {
      const Integer last = numerator_of(abs(y) / ulp);  // integer: y is on the ulp grid
      CHECK(last % 2 == 0);
    }
    // %g layout: scientific exactly when the exponent is < -4 or >= n.
    const bool scientific = s.find('e') != std::string::npos;
    CHECK(scientific == (ey < -4 || ey >= n));
    const std::string mantissa = scientific ? s.substr(0, s.find('e')) : s;
    if (mantissa.find('.') != std::string::npos) {
      CHECK(mantissa.back() != '0');
      CHECK(mantissa.back() != '.');
    }
  }
}

TEST_CASE("bit lengths") {
  CHECK(bit_length(Integer(0)) == 0);
  CHECK(bit_length(Integer(1)) == 1);
  CHECK(bit_length(Integer(255)) == 8);
  CHECK(bit_length(Integer(256)) == 9);
  CHECK(bit_length(Integer(-256)) == 9);
  CHECK(bit_length(Rational(3, 1024)) == 11);
  CHECK(bit_length(Rational(-1000, 3)) == 10);
  std::mt19937 rng(4);
  for (int i = 0; i < 1000; ++i) {
    const Integer z = random_integer(rng, 500);
    if (z.is_zero()) continue;
    const std::size_t b = bit_length(z);
    CHECK(Rational(abs(z)) >= two_to(static_cast<long>(b) - 1));
    CHECK(Rational(abs(z)) < two_to(static_cast<long>(b)));
  }
}

TEST_CASE("floor, ceil and dyadic rounding are exact and nearest") {
  std::mt19937 rng(5);
  for (int i = 0; i < 2000; ++i) {
    const Rational x = random_rational(rng, 1 + i % 200);
    const Rational f(floor_to_integer(x)), c(ceil_to_integer(x));
    CHECK(f <= x);
    CHECK(x < f + 1);
    CHECK(c >= x);
    CHECK(c - 1 < x);
    const long m = static_cast<long>(rng() % 71) - 20;
    const Rational y = round_to_dyadic(x, m);
    const Rational step = two_to(-m);
    CAPTURE(x);
    CAPTURE(m);
    const Rational k = y / step;
    CHECK(is_integer(k));
    const Rational err = abs(x - y);
    CHECK(abs(x - (y + step)) >= err);
    CHECK(abs(x - (y - step)) >= err);
    if (2 * err == step) CHECK(numerator_of(k) % 2 == 0);
    const Integer fl = floor_times_power_of_two(x, m), ce = ceil_times_power_of_two(x, m);
    CHECK(Rational(fl) <= x * two_to(m));
    CHECK(x * two_to(m) < Rational(fl + 1));
    CHECK(Rational(ce) >= x * two_to(m));
    CHECK(x * two_to(m) > Rational(ce - 1));
    const Rational lo = floor_to_dyadic(x, m), hi = ceil_to_dyadic(x, m);
    CHECK(is_integer(lo / step));
    CHECK(is_integer(hi / step));
    CHECK(lo <= x);
    CHECK(x < lo + step);
    CHECK(hi >= x);
    CHECK(hi - step < x);
    CHECK(power_of_two(m) == two_to(m));
  }
  CHECK(round_to_dyadic(Rational(3, 2), 0) == 2);
  CHECK(round_to_dyadic(Rational(5, 2), 0) == 2);
  CHECK(round_to_dyadic(Rational(-5, 2), 0) == -2);
  CHECK(round_to_dyadic(Rational(6), -2) == 8);  // grid 4Z: 6 is a tie between 4 and 8
  CHECK(round_to_dyadic(Rational(10), -2) == 8);
  CHECK(floor_to_integer(Rational(-7, 2)) == -4);
  CHECK(ceil_to_integer(Rational(-7, 2)) == -3);
}

TEST_CASE("floor_log2 is exact") {
  CHECK(floor_log2(Rational(1)) == 0);
  CHECK(floor_log2(Rational(1, 2)) == -1);
  CHECK(floor_log2(Rational(3, 4)) == -1);
  CHECK(floor_log2(Rational(1024)) == 10);
  CHECK(floor_log2(Rational(1023)) == 9);
  CHECK_THROWS_AS(floor_log2(Rational(0)), std::invalid_argument);
  CHECK_THROWS_AS(floor_log2(Rational(-1)), std::invalid_argument);
  std::mt19937 rng(6);
  for (int i = 0; i < 2000; ++i) {
    const Rational x = abs(random_rational(rng, 1 + i % 150));
    if (x.is_zero()) continue;
    const long e = floor_log2(x);
    CHECK(two_to(e) <= x);
    CHECK(x < two_to(e + 1));
  }
}

TEST_CASE("integer square roots and square-root brackets") {
  std::mt19937 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const Integer n = random_integer(rng, 400, false);
    const Integer r = isqrt_floor(n);
    CHECK(r * r <= n);
    CHECK(n < (r + 1) * (r + 1));
  }
  CHECK_THROWS_AS(isqrt_floor(Integer(-1)), std::invalid_argument);
  CHECK_THROWS_AS(sqrt_bounds(Rational(-1, 3), 10), std::invalid_argument);
  for (int i = 0; i < 1500; ++i) {
    Rational x = abs(random_rational(rng, 1 + i % 100));
    if (i % 4 == 0) x = x * x;  // perfect squares of rationals
    const int bits = static_cast<int>(rng() % 80) - 10;
    const SqrtBounds b = sqrt_bounds(x, bits);
    CAPTURE(x);
    CAPTURE(bits);
    CHECK(b.lower.sign() >= 0);
    CHECK(b.lower * b.lower <= x);
    CHECK(x <= b.upper * b.upper);
    const Rational width = b.upper - b.lower;
    const Rational tol = two_to(-bits);
    if (x <= 1) {
      CHECK(width <= tol);
    } else {
      CHECK(width * width <= tol * tol * x);
    }
    CHECK(sqrt_lower(x, bits) == b.lower);
    CHECK(sqrt_upper(x, bits) == b.upper);
    // one bracket on the grid: a point exactly when the root is on it
    CHECK((b.lower == b.upper) == (b.lower * b.lower == x));
  }
  CHECK(sqrt_bounds(Rational(9, 4), 5).lower == Rational(3, 2));
  CHECK(sqrt_bounds(Rational(9, 4), 5).upper == Rational(3, 2));
  CHECK(sqrt_bounds(Rational(0), 5).upper == 0);
  // sqrt(2) to 30 bits, and the bracket is tight: it is one grid step wide.
  const SqrtBounds s2 = sqrt_bounds(Rational(2), 30);
  CHECK(s2.upper - s2.lower == two_to(-30));
}

namespace {

// The LimitError of parse_rational(text, max_bits), or an empty string when none is thrown.
std::string limit_message(const std::string& text, std::size_t max_bits = kDefaultMaxBits) {
  try {
    parse_rational(text, max_bits);
  } catch (const LimitError& e) {
    CHECK(e.limit() == "--max-bits");
    return e.what();
  }
  return {};
}

}  // namespace

// ---- FixedInt (exact/fixed_int.hpp): every operation against GMP on random operands whose
// true results fit, at each width used by the predicates.
namespace {

Integer random_bits_exactly(std::mt19937& rng, int bits) {
  if (bits == 0) return Integer(0);
  Integer z = 1;
  for (int i = 1; i < bits; ++i) z = 2 * z + Integer(rng() & 1u);
  return (rng() & 1u) ? Integer(-z) : z;
}

template <int N>
void check_fixed_width(std::mt19937& rng) {
  const int max_bits = 64 * N - 2;  // sums of two stay representable
  for (int iter = 0; iter < 300; ++iter) {
    const int ba = std::uniform_int_distribution<int>(0, max_bits)(rng);
    const int bb = std::uniform_int_distribution<int>(0, max_bits)(rng);
    const Integer a = random_bits_exactly(rng, ba), b = random_bits_exactly(rng, bb);
    FixedInt<N> fa{}, fb{};
    REQUIRE(to_fixed(a, fa));
    REQUIRE(to_fixed(b, fb));
    CHECK(to_integer(fa) == a);
    CHECK(to_integer(fa + fb) == a + b);
    CHECK(to_integer(fa - fb) == a - b);
    CHECK(to_integer(-fa) == -a);
    CHECK(to_integer(mul(fa, fb)) == a * b);
    CHECK(to_integer(mul(fa, FixedInt<1>{{7}})) == 7 * a);
    CHECK(sign_of(fa) == a.sign());
    CHECK(compare(fa, fb) == (a < b ? -1 : (a > b ? 1 : 0)));
    CHECK(bit_length(fa) == static_cast<int>(bit_length(a)));
    CHECK(to_integer(widen<N + 2>(fa)) == a);
    const int s = std::uniform_int_distribution<int>(0, 64 * N - 2 - ba)(rng);
    CHECK(to_integer(shifted_left(fa, s)) == (a << static_cast<unsigned>(s)));
    if (a != 0 && b != 0) {
      const Integer pa = abs(a), pb = abs(b);
      FixedInt<N> fpa{}, fpb{};
      REQUIRE(to_fixed(pa, fpa));
      REQUIRE(to_fixed(pb, fpb));
      CHECK(floor_log2_ratio<N + 1>(fpa, fpb) == floor_log2(Rational(pa, pb)));
    }
  }
  // Range ends: 2^(64N-1) - 1 fits, 2^(64N-1) does not.
  FixedInt<N> f{};
  const Integer top = (Integer(1) << (64 * N - 1)) - 1;
  CHECK(to_fixed(top, f));
  CHECK(to_integer(f) == top);
  CHECK(to_fixed(Integer(-top), f));
  CHECK(to_integer(f) == -top);
  CHECK_FALSE(to_fixed(Integer(top + 1), f));
}

}  // namespace

TEST_CASE("numbers over the bit limit are LimitErrors naming --max-bits and the value") {
  // the number of a square of side 1e-10000 (10^10000 is 33220 bits), and exponents that
  // would take gigabytes: refused from the text alone
  for (const std::string s : {"1e-10000", "1e10000", "1e100001", "-3e-999999999999", "1e99999999999999999999999",
                              "7.5e-4097", "1e4096", "0.1e-4095"}) {
    CAPTURE(s);
    const std::string m = limit_message(s);
    CHECK(m.find("\"" + s + "\"") != std::string::npos);
    CHECK(m.find("exponent") != std::string::npos);
  }
  // just inside and just outside: 2^4095 has 4096 bits, 2^4096 has 4097
  const std::string two_4095 = pow(Integer(2), 4095).str(), two_4096 = pow(Integer(2), 4096).str();
  CHECK(parse_rational(two_4095) == Rational(pow(Integer(2), 4095)));
  CHECK(parse_rational("1/" + two_4095) == Rational(Integer(1), pow(Integer(2), 4095)));
  CHECK(limit_message(two_4096).find("4097 bits") != std::string::npos);
  CHECK(limit_message("-1/" + two_4096).find("denominator of 4097 bits") != std::string::npos);
  CHECK_THROWS_AS(parse_integer(two_4096), LimitError);
  CHECK(parse_integer(two_4095) == pow(Integer(2), 4095));
  // 2^-1233 written as a decimal: 1233 fraction digits, numerator 5^1233 (2863 bits)
  const std::string five = pow(Integer(5), 1233).str();
  const std::string half_power = "0." + std::string(1233 - five.size(), '0') + five;
  CHECK(parse_rational(half_power) == Rational(Integer(1), pow(Integer(2), 1233)));
  // a smaller limit is honoured; long texts are shortened in the message
  CHECK(limit_message("65536", 16).find("17 bits") != std::string::npos);
  CHECK(parse_rational("65535", 16) == Rational(65535));
  const std::string long_digits(50000, '7');
  const std::string m = limit_message(long_digits);
  CHECK(m.find("50000 characters") != std::string::npos);
  CHECK(m.size() < 400);
  CHECK(limit_message("1/" + long_digits).find("significant digits") != std::string::npos);
  CHECK_THROWS_AS(parse_rational("1", 0), std::invalid_argument);
}

TEST_CASE("zeros and trailing zeros never count against the bit limit") {
  CHECK(parse_rational("0e999999999999999") == Rational(0));
  CHECK(parse_rational("-0.000e-99999999") == Rational(0));
  CHECK(parse_rational("0000000000000000000000000000000000000000000000000000000000000000000000/7") == Rational(0));
  // trailing zeros of the mantissa move into the exponent: 1000...0e-20000 is 1
  CHECK(parse_rational("1" + std::string(20000, '0') + "e-20000") == Rational(1));
  CHECK(parse_rational("0." + std::string(20000, '0') + "e20000") == Rational(0));
  CHECK(parse_rational(std::string(30000, '0') + "12.5") == Rational(25, 2));
}

TEST_CASE("17-digit decimals with exponents in binary64's range are within the default limit") {
  std::mt19937 rng(17);
  for (int i = 0; i < 400; ++i) {
    std::string mantissa = std::to_string(1 + rng() % 9) + ".";
    for (int k = 0; k < 16; ++k) mantissa += static_cast<char>('0' + rng() % 10);
    const long e = static_cast<long>(rng() % 633) - 324;  // -324 .. 308
    const std::string s = (rng() & 1u ? "-" : "") + mantissa + "e" + std::to_string(e);
    CAPTURE(s);
    const Rational x = parse_rational(s);
    CHECK(x == (s[0] == '-' ? Rational(-1) : Rational(1)) * Rational(Integer(mantissa.substr(0, 1) + mantissa.substr(2))) * ten_to(e - 16));
    CHECK(bit_length(numerator_of(x)) < 1130);
    CHECK(bit_length(denominator_of(x)) < 1130);
  }
  // the extremes of binary64: the largest finite value and the smallest subnormal written
  // out exactly (2^-1074 has 751 significant digits)
  CHECK(parse_rational("1.7976931348623157e308") == Rational(Integer("17976931348623157")) * ten_to(292));
  const std::string tiny = pow(Integer(5), 1074).str();
  const std::string exact_tiny = "0." + std::string(1074 - tiny.size(), '0') + tiny;
  CHECK(parse_rational(exact_tiny) == Rational(Integer(1), pow(Integer(2), 1074)));
  CHECK(parse_rational("4.9406564584124654e-324") != 0);
}

TEST_CASE("messages show control bytes escaped, never raw") {
  bool thrown = false;
  try {
    parse_rational(std::string("1\0" "2", 3));
  } catch (const InputError& e) {
    thrown = true;
    CHECK(std::string(e.what()).find("\"1\\x002\"") != std::string::npos);
  }
  CHECK(thrown);
  CHECK(shorten_for_message(std::string("a\x1f\x7f", 3)) == "a\\x1f\\x7f");
  CHECK(shorten_for_message(std::string(100, 'x')).find("100 characters") != std::string::npos);
}

TEST_CASE("FixedInt arithmetic equals GMP's on values that fit (1, 2, 3, 4, 8 limbs)") {
  std::mt19937 rng(4242);
  check_fixed_width<1>(rng);
  check_fixed_width<2>(rng);
  check_fixed_width<3>(rng);
  check_fixed_width<4>(rng);
  check_fixed_width<8>(rng);
}

TEST_CASE("short bounds: exact when short, else 64 significant bits on the safe side, never past keep") {
  const Rational small(355, 113);
  CHECK(short_lower_bound(small) == small);
  CHECK(short_upper_bound(small, Rational(3)) == small);
  std::mt19937 rng(17);
  for (int i = 0; i < 300; ++i) {
    // a long value: a ratio of two random integers of about 1,200 bits, either sign
    Integer p = 1, q = 1;
    for (int k = 0; k < 40; ++k) p = p * Integer(static_cast<long>(rng() % 1000000007)) + 1, q = q * Integer(static_cast<long>(rng() % 1000000009)) + 3;
    const Rational x = Rational(p, q) * (i % 2 ? 1 : -1);
    REQUIRE(bit_length(x) > kShortBoundBits);
    const Rational lo = short_lower_bound(x), hi = short_upper_bound(x);
    CHECK(lo <= x);
    CHECK(hi >= x);
    CHECK(bit_length(lo) <= 64 + 64);  // a dyadic with 64 significant bits (x is near 1)
    CHECK(is_integer(hi * power_of_two(63 - floor_log2(abs(x)))));
    CHECK(abs(x - lo) <= abs(x) * power_of_two(-62));
    CHECK(abs(hi - x) <= abs(x) * power_of_two(-62));
    // a threshold just inside x is kept, never crossed
    const Rational below = x - abs(x) * power_of_two(-80), above = x + abs(x) * power_of_two(-80);
    CHECK(short_lower_bound(x, below) == std::max(lo, below));
    CHECK(short_lower_bound(x, below) <= x);
    CHECK(short_upper_bound(x, above) == std::min(hi, above));
    // a threshold on the wrong side is ignored (the bound still holds, the threshold does not)
    CHECK(short_lower_bound(x, above) == lo);
    CHECK(short_upper_bound(x, below) == hi);
  }
}

TEST_CASE("denominator_split, scaled_numerator and dyadic_rational") {
  std::uint64_t odd = 0;
  int twos = 0;
  REQUIRE(denominator_split(Rational(3, 80), odd, twos));
  CHECK(odd == 5);
  CHECK(twos == 4);
  REQUIRE(denominator_split(Rational(7), odd, twos));
  CHECK(odd == 1);
  CHECK(twos == 0);
  // 2^70 * 5^20 (odd part of 47 bits, above one limb of twos).
  const Integer big_den = (Integer(1) << 70) * Integer(95367431640625LL);
  REQUIRE(denominator_split(Rational(Integer(1), big_den), odd, twos));
  CHECK(odd == 95367431640625ULL);
  CHECK(twos == 70);
  CHECK_FALSE(denominator_split(Rational(Integer(1), (Integer(1) << 63) + 1), odd, twos));
  FixedInt<2> m{};
  int bits = 0;
  REQUIRE(scaled_numerator(Rational(-5, 8), 3, 10, 125, m, bits));
  CHECK(to_integer(m) == -15 * 1024);
  CHECK(bits == static_cast<int>(bit_length(Integer(15 * 1024))));
  CHECK_FALSE(scaled_numerator(Rational(Integer(1) << 120), 1, 10, 125, m, bits));
  CHECK(dyadic_rational(Integer(12), 4) == Rational(3, 4));
  CHECK(dyadic_rational(Integer(-3), -5) == Rational(-96));
  CHECK(dyadic_rational(Integer(0), 7) == Rational(0));
}

TEST_CASE("parallel_for: every index once, on any number of threads") {
  for (const unsigned threads : {1u, 2u, 4u, 7u})
    for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{5}, std::size_t{1000}, std::size_t{5003}}) {
      CAPTURE(threads);
      CAPTURE(n);
      std::vector<int> calls(n, 0);
      // slot i written only by f(i): no race, and the result is the sequential one
      parallel_for(threads, n, [&](std::size_t i) { calls[i] += static_cast<int>(i % 7) + 1; });
      bool each_once = true;
      for (std::size_t i = 0; i < n; ++i) each_once = each_once && calls[i] == static_cast<int>(i % 7) + 1;
      CHECK(each_once);
    }
  CHECK(default_thread_count() >= 1);
  CHECK_THROWS_AS(parallel_for(0, 10, [](std::size_t) {}), std::invalid_argument);
}

TEST_CASE("parallel_for: the exception of the smallest failing index, after every smaller index ran") {
  for (const unsigned threads : {1u, 2u, 4u}) {
    CAPTURE(threads);
    const std::size_t n = 4000;
    std::vector<char> ran(n, 0);
    std::string what;
    try {
      parallel_for(threads, n, [&](std::size_t i) {
        ran[i] = 1;
        if (i == 3001 || i == 1234 || i == 2500) throw LimitError("stopped at " + std::to_string(i), "--test");
      });
    } catch (const LimitError& e) {
      what = e.what();
      CHECK(std::string(e.limit()) == "--test");
    }
    CHECK(what == "stopped at 1234");
    bool below_all_ran = true;
    for (std::size_t i = 0; i < 1234; ++i) below_all_ran = below_all_ran && ran[i];
    CHECK(below_all_ran);
  }
}

TEST_CASE("parallel_for: nested calls run inline, with the same results") {
  std::vector<std::size_t> sums(50, 0);
  parallel_for(4, sums.size(), [&](std::size_t i) {
    std::vector<std::size_t> inner(i + 1, 0);
    parallel_for(4, inner.size(), [&](std::size_t j) { inner[j] = j; });
    for (std::size_t v : inner) sums[i] += v;
  });
  bool all = true;
  for (std::size_t i = 0; i < sums.size(); ++i) all = all && sums[i] == i * (i + 1) / 2;
  CHECK(all);
}

TEST_CASE("pooled GMP allocation: the same values before and after it is installed") {
  // Values made with GMP's default allocator, kept alive across the switch: they are later
  // grown (realloc of a block the pool did not make) and freed by the pool's functions.
  auto value = [](int k) {
    return Rational(boost::multiprecision::pow(Integer(3), static_cast<unsigned>(k)) + k,
                    (Integer(1) << k) * 7 + 1);
  };
  std::vector<Rational> before;
  std::vector<std::string> text;
  for (int k = 1; k <= 300; ++k) {
    before.push_back(value(k));
    text.push_back(before.back().str());
  }
  Integer grown_before = 1;
  for (int i = 0; i < 3000; ++i) grown_before = grown_before * 3 + i;  // past the pool's largest class
  if (!install_gmp_pool()) {
    MESSAGE("skipped: no address range could be reserved for the pool");
    return;
  }
  CHECK(install_gmp_pool());  // idempotent
  for (int k = 1; k <= 300; ++k) {
    CHECK(value(k).str() == text[static_cast<std::size_t>(k - 1)]);
    CHECK(value(k) == before[static_cast<std::size_t>(k - 1)]);
  }
  Integer grown = 1;
  for (int i = 0; i < 3000; ++i) grown = grown * 3 + i;
  CHECK(grown == grown_before);
  for (std::size_t i = 0; i < before.size(); ++i) {
    before[i] *= before[i];  // reallocates the pre-pool limbs
    CHECK(before[i] == value(static_cast<int>(i) + 1) * value(static_cast<int>(i) + 1));
  }
  before.clear();
  // Blocks made on worker threads and freed on this one (and the other way round).
  std::vector<Integer> made(400);
  parallel_for(4, made.size(), [&](std::size_t i) { made[i] = boost::multiprecision::pow(Integer(7), static_cast<unsigned>(i)); });
  Integer check = 1;
  for (std::size_t i = 0; i < made.size(); ++i, check *= 7) CHECK(made[i] == check);
  parallel_for(4, made.size(), [&](std::size_t i) { made[i] = Integer(static_cast<long>(i)); });
  for (std::size_t i = 0; i < made.size(); ++i) CHECK(made[i] == static_cast<long>(i));
}

TEST_CASE("simplest_rational_in: known answers, inside, and no smaller denominator fits") {
  CHECK(simplest_rational_in(Rational(1, 3), Rational(1, 2)) == Rational(1, 2));
  CHECK(simplest_rational_in(Rational(3), Rational(5)) == 3);
  CHECK(simplest_rational_in(Rational(5, 2), Rational(27, 10)) == Rational(5, 2));
  CHECK(simplest_rational_in(Rational(696, 1000), Rational(718, 1000)) == Rational(5, 7));  // near 1/sqrt 2
  CHECK(simplest_rational_in(Rational(22, 7), Rational(22, 7)) == Rational(22, 7));
  CHECK_THROWS_AS(simplest_rational_in(Rational(0), Rational(1)), InputError);
  CHECK_THROWS_AS(simplest_rational_in(Rational(2), Rational(1)), InputError);
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> num(1, 2000), den(1, 300);
  for (int trial = 0; trial < 300; ++trial) {
    Rational a(num(rng), den(rng)), b(num(rng), den(rng));
    if (a > b) std::swap(a, b);
    const Rational s = simplest_rational_in(a, b);
    CAPTURE(a.str());
    CAPTURE(b.str());
    CHECK(a <= s);
    CHECK(s <= b);
    // no denominator below s's has a numerator in [a, b]: ceil(a d) > b d
    const long q = denominator_of(s).convert_to<long>();
    for (long d = 1; d < q; ++d) {
      const Rational ad = a * d;
      Integer c = numerator_of(ad) / denominator_of(ad);
      if (Rational(c) < ad) c += 1;
      CHECK(Rational(c) > b * d);
    }
  }
}
