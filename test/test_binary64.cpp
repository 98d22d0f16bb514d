// Tests of exact/binary64: nearest binary64 of a rational (ties to even, subnormals,
// overflow) and its shortest round-trip decimal. Known values are the IEEE 754 facts every
// C library prints; the property tests check the definitions exactly and independently:
// nearest means no other binary64 is closer (half an ulp, exact), and shortest means no
// correctly rounded decimal with fewer digits (to_decimal of exact/decimal) reads back as
// the same value.
#include <doctest/doctest.h>

#include "certmesh/exact/binary64.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"

#include <random>
#include <string>

using namespace certmesh;

namespace {

Rational two_to(long e) {
  Rational r = 1;
  for (long i = 0; i < (e >= 0 ? e : -e); ++i) r *= 2;
  return e >= 0 ? r : Rational(1) / r;
}

Binary64 nearest(const Rational& x) {
  const std::optional<Binary64> b = nearest_binary64(x);
  REQUIRE(b.has_value());
  return *b;
}

std::string printed(const Rational& x) { return shortest_decimal(nearest(x)); }

Rational abs_of(const Rational& r) { return r < 0 ? Rational(-r) : r; }

// Significant digits of a printed decimal (digits of the mantissa without leading zeros).
int significant_digits(const std::string& s) {
  std::string m = s.substr(0, s.find('e'));
  std::string digits;
  for (char c : m)
    if (c >= '0' && c <= '9') digits += c;
  digits.erase(0, digits.find_first_not_of('0'));
  while (!digits.empty() && digits.back() == '0') digits.pop_back();
  return static_cast<int>(digits.size());
}

Integer random_bits(std::mt19937_64& rng, int bits) {
  Integer z = 0;
  for (int i = 0; i < bits; i += 32) z = z * (Integer(1) << 32) + Integer(rng() & 0xffffffffu);
  return z % (Integer(1) << bits);
}

// x nearest-rounds to b: |x - b| is at most half the gap to each neighbour of b (a quarter
// ulp below a power of two), and a tie goes to the even significand. Exact, from the
// representation, not from the code under test.
void check_is_nearest(const Rational& x, const Binary64& b) {
  const Rational v = to_rational(b);
  const Rational ulp = two_to(b.exponent);
  const Rational err = abs_of(x - v);
  const bool toward_zero_side = abs_of(x) < abs_of(v);
  const bool narrow = b.significand == (std::uint64_t(1) << 52) && b.exponent > kBinary64MinExponent;
  const Rational half_gap = (toward_zero_side && narrow) ? ulp / 4 : ulp / 2;
  CHECK(err <= half_gap);
  if (err == half_gap) CHECK((b.significand & 1) == 0);
  if (b.significand != 0) CHECK((x < 0) == b.negative);
}

// The printed decimal reads back as b, and no correctly rounded decimal with fewer digits
// does (shortest), while the one with as many digits is the same number (correct rounding).
void check_shortest(const Binary64& b) {
  const std::string s = shortest_decimal(b);
  INFO("printed ", s);
  const Rational back = parse_rational(s);
  CHECK(nearest(back) == b);
  if (b.significand == 0) {
    CHECK(s == "0");
    return;
  }
  const int d = significant_digits(s);
  CHECK(d >= 1);
  CHECK(d <= 17);
  const Rational v = to_rational(b);
  for (int fewer = 1; fewer < d; ++fewer)  // (may be beyond the range: no value, not b)
    CHECK_FALSE(nearest_binary64(parse_rational(to_decimal(v, fewer))) == std::optional<Binary64>(b));
  CHECK(parse_rational(to_decimal(v, d)) == back);
}

}  // namespace

TEST_CASE("binary64: known values print as every C library prints them") {
  CHECK(printed(Rational(1, 10)) == "0.1");
  CHECK(printed(Rational(1, 3)) == "0.3333333333333333");
  CHECK(printed(Rational(2, 3)) == "0.6666666666666666");
  CHECK(printed(Rational(-13, 40000000)) == "-3.25e-07");
  CHECK(printed(Rational(0)) == "0");
  CHECK(printed(Rational(1)) == "1");
  CHECK(printed(Rational(-247, 2)) == "-123.5");
  CHECK(printed(Rational(1, 10000)) == "0.0001");
  CHECK(printed(Rational(1, 100000)) == "1e-05");
  CHECK(printed(Rational(Integer(10000000000000000LL))) == "1e+16");
  CHECK(printed(Rational(Integer(1) << 53)) == "9007199254740992");
  CHECK(printed(parse_rational("1e23")) == "1e+23");
  CHECK(printed(two_to(-1074)) == "5e-324");
  CHECK(printed(two_to(-1022)) == "2.2250738585072014e-308");
  CHECK(shortest_decimal(largest_binary64()) == "1.7976931348623157e+308");
  CHECK(shortest_decimal(smallest_binary64()) == "5e-324");
  CHECK(binary64_decimal(Rational(-1, 10)) == "-0.1");

  // 0.1 = 0x1.999999999999ap-4: significand 7205759403792794, exponent -56.
  const Binary64 tenth = nearest(Rational(1, 10));
  CHECK(tenth.significand == 7205759403792794ULL);
  CHECK(tenth.exponent == -56);
  CHECK_FALSE(tenth.negative);
  CHECK(nearest(Rational(-1, 10)).negative);
  CHECK(nearest(Rational(-1, 10)).significand == tenth.significand);
  CHECK(nearest(two_to(-1074)) == smallest_binary64());
  CHECK(to_rational(largest_binary64()) == (two_to(53) - 1) * two_to(971));
}

TEST_CASE("binary64: halfway cases round to the even significand, also subnormal") {
  const Rational one = 1;
  // 1 + 2^-53 lies halfway between 1 (even) and 1 + 2^-52 (odd significand).
  CHECK(nearest(one + two_to(-53)) == nearest(one));
  CHECK(nearest(one + two_to(-53) + two_to(-200)) == nearest(one + two_to(-52)));
  // 1 + 3 2^-53 lies halfway between 1 + 2^-52 (odd) and 1 + 2^-51 (even).
  CHECK(nearest(one + 3 * two_to(-53)) == nearest(one + two_to(-51)));
  // Below a power of two the gap is half: 1 - 2^-54 is halfway between 1 - 2^-53 (odd) and 1.
  CHECK(nearest(one - two_to(-54)) == nearest(one));
  CHECK(nearest(one - two_to(-54) - two_to(-300)) == nearest(one - two_to(-53)));
  // Subnormal: 2^-1075 is halfway between 0 and the smallest subnormal: 0 (even).
  CHECK(nearest(two_to(-1075)).significand == 0);
  CHECK(nearest(two_to(-1075) + two_to(-1200)) == smallest_binary64());
  CHECK(nearest(3 * two_to(-1075)).significand == 2);
  CHECK(nearest(5 * two_to(-1075)).significand == 2);
  CHECK(nearest(two_to(-5000)).significand == 0);
  // Subnormal to normal: (2^52 - 1/2) 2^-1074 rounds up to 2^-1022 (even 2^52).
  const Binary64 up = nearest((two_to(52) - Rational(1, 2)) * two_to(-1074));
  CHECK(to_rational(up) == two_to(-1022));
  CHECK(up.significand == (std::uint64_t(1) << 52));
}

TEST_CASE("binary64: beyond the largest finite value there is no value") {
  const Rational max = to_rational(largest_binary64());
  const Rational threshold = (two_to(53) - Rational(1, 2)) * two_to(971);  // IEEE: rounds to infinity
  CHECK(nearest(max) == largest_binary64());
  CHECK(nearest(threshold - two_to(900)) == largest_binary64());
  CHECK_FALSE(nearest_binary64(threshold).has_value());
  CHECK_FALSE(nearest_binary64(-threshold).has_value());
  CHECK_FALSE(nearest_binary64(two_to(1024)).has_value());
  CHECK_FALSE(nearest_binary64(two_to(5000)).has_value());
  CHECK(nearest(-max).negative);
  CHECK_THROWS_AS(binary64_decimal(two_to(1100)), InputError);
}

TEST_CASE("binary64: random rationals: nearest within half an ulp, shortest decimal reads back") {
  std::mt19937_64 rng(20260611);
  for (int k = 0; k < 1500; ++k) {
    const int bits_p = 1 + static_cast<int>(rng() % 120), bits_q = 1 + static_cast<int>(rng() % 120);
    Rational x(random_bits(rng, bits_p), random_bits(rng, bits_q) + 1);
    if (x == 0) continue;
    // Spread over the whole range, subnormals included, some just beyond.
    const long shift = static_cast<long>(rng() % 2160) - 1140;
    x *= two_to(shift);
    if (rng() & 1) x = -x;
    INFO("x = ", to_fraction_string(x));
    const std::optional<Binary64> b = nearest_binary64(x);
    if (!b) {
      CHECK(abs_of(x) >= (two_to(53) - Rational(1, 2)) * two_to(971));
      continue;
    }
    check_is_nearest(x, *b);
    check_shortest(*b);
    CHECK(nearest(to_rational(*b)) == *b);
  }
}

TEST_CASE("binary64: every kind of binary64 prints shortest and reads back") {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 1500; ++k) {
    Binary64 b;
    b.negative = (rng() & 1) != 0;
    if (k % 5 == 0) {  // subnormal
      b.exponent = kBinary64MinExponent;
      b.significand = 1 + rng() % ((std::uint64_t(1) << 52) - 1);
    } else {
      b.exponent = kBinary64MinExponent + static_cast<int>(rng() % 2046);
      b.significand = (std::uint64_t(1) << 52) | (rng() & ((std::uint64_t(1) << 52) - 1));
      if (k % 7 == 0) b.significand = std::uint64_t(1) << 52;  // powers of two: narrow below
    }
    INFO("significand ", b.significand, " exponent ", b.exponent);
    check_shortest(b);
  }
  // Decimals with at most 15 significant digits (in the normal range) are their own
  // shortest form; below the normal range fewer digits survive.
  for (const char* s : {"0.3", "2.5e-300", "123456789", "0.000123", "1e+300", "-7.25e+21"})
    CHECK(printed(parse_rational(s)) == s);
  CHECK(printed(parse_rational("4.9e-324")) == "5e-324");
}

TEST_CASE("binary64: rounding intervals: known ends, and exactly the reals that round to the value") {
  const auto interval = [](const Rational& x) { return rounding_interval(nearest(x)); };
  const RationalInterval one = interval(1), minus_one = interval(-1), zero = interval(0);
  CHECK(one.lo == 1 - two_to(-54));  // narrow below a power of two
  CHECK(one.hi == 1 + two_to(-53));
  CHECK(minus_one.lo == -1 - two_to(-53));
  CHECK(minus_one.hi == -1 + two_to(-54));
  CHECK(interval(Rational(3, 2)).lo == Rational(3, 2) - two_to(-53));
  CHECK(interval(Rational(3, 2)).hi == Rational(3, 2) + two_to(-53));
  CHECK(zero.lo == -two_to(-1075));
  CHECK(zero.hi == two_to(-1075));
  const RationalInterval tiny = rounding_interval(smallest_binary64());
  CHECK(tiny.lo == two_to(-1075));
  CHECK(tiny.hi == 3 * two_to(-1075));
  CHECK(rounding_interval(largest_binary64()).hi == (two_to(53) - Rational(1, 2)) * two_to(971));
  // Property: x is in the interval of its nearest binary64; just inside either end rounds to
  // that value, just outside to another one (the ends are ties or the overflow threshold).
  std::mt19937_64 rng(20261217);
  for (int k = 0; k < 600; ++k) {
    Rational x(random_bits(rng, 1 + static_cast<int>(rng() % 100)), random_bits(rng, 1 + static_cast<int>(rng() % 100)) + 1);
    x *= two_to(static_cast<long>(rng() % 2100) - 1100);
    if (rng() & 1) x = -x;
    const std::optional<Binary64> b = nearest_binary64(x);
    if (!b) continue;
    INFO("x = ", to_fraction_string(x));
    const RationalInterval r = rounding_interval(*b);
    CHECK(r.contains(x));
    const Rational eps = (r.hi - r.lo) / 1024;
    CHECK(nearest(r.lo + eps) == *b);
    CHECK(nearest(r.hi - eps) == *b);
    CHECK(nearest(r.lo - eps) != *b);
    const std::optional<Binary64> above = nearest_binary64(r.hi + eps);
    CHECK((!above || *above != *b));
  }
}
