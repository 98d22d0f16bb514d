// certmesh/exact/binary64.hpp — the IEEE 754 binary64 value nearest to an exact rational, and
// the shortest decimal that reads back as exactly that value; integer arithmetic only.
//
// Output files for other programs (Gmsh MSH, VTK) carry binary64 coordinates: every reader
// parses a decimal into the nearest binary64 (strtod, Python, numpy). Printing a
// rational with some fixed number of digits can land 1 ulp away from the binary64 nearest to
// the exact value; printing the nearest binary64's shortest round-trip decimal cannot.
//
// Representation (unique for every finite value, so == is value equality):
//   value = (-1)^negative * significand * 2^exponent,
//   normal:    2^52 <= significand < 2^53,  -1074 <= exponent <= 971;
//   subnormal: 1 <= significand < 2^52,    exponent == -1074;
//   zero:      significand == 0, exponent == -1074, negative == false (a Rational has no -0).
//
// Rounding (nearest_binary64): round to nearest, ties to the even significand, over the whole
// normal and subnormal range. A value whose rounding would exceed the largest finite binary64
// (|x| >= (2^53 - 1/2) 2^971, where IEEE 754 rounds to infinity) gives no value (nullopt);
// the caller reports it.
//
// Printing (shortest_decimal): for d = 1, 2, ..., 17 the decimal with d significant digits
// correctly rounded (half to even) from the exact binary64 value; the first whose own nearest
// binary64 is the same value is printed (d = 17 always is). All decisions are exact: the
// round-trip test compares the candidate with the exact rounding interval of the value (its
// end points belong to it when the significand is even, as ties go to even). This is the
// shortest round-trip decimal except at some powers of two, whose interval is narrower
// below: there the correctly rounded d digits may miss while the other neighbour fits, and
// one digit more is printed (e.g. Python's repr gives 4.887898181599368e-150 for 2^-495,
// this gives 4.8878981815993675e-150; both read back as 2^-495).
// Form, with X the decimal exponent of the leading digit (Python's repr without ".0"):
//   -4 <= X < 16   fixed:       "0.1", "-123.5", "0.00012", "9007199254740992"
//   otherwise      scientific:  "-3.25e-07", "1e+16", "5e-324", "1.7976931348623157e+308"
// (exponent signed and at least two digits); zero prints as "0".
#pragma once

#include "certmesh/exact/number.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace certmesh {

struct Binary64 {
  bool negative = false;
  std::uint64_t significand = 0;
  int exponent = -1074;
  bool operator==(const Binary64&) const = default;
};

inline constexpr int kBinary64MinExponent = -1074;  // of the significand's unit (subnormals)
inline constexpr int kBinary64MaxExponent = 971;    // largest finite: (2^53 - 1) 2^971

std::optional<Binary64> nearest_binary64(const Rational& x);

// The exact value of b.
Rational to_rational(const Binary64& b);

// The largest finite binary64 and the smallest positive (subnormal) one.
Binary64 largest_binary64();
Binary64 smallest_binary64();

std::string shortest_decimal(const Binary64& b);

// The closed rounding interval of b: the reals whose nearest binary64 is b, with both end
// points (ties) included, [b - g_below / 2, b + g_above / 2] where g is the gap to the
// neighbouring binary64 on that side (halved below a positive power of two, i.e. toward
// zero; 2^-1074 around zero and among subnormals). A reader of the decimal of x gets b
// exactly when x lies in it (ties: when also b is the even neighbour). For the largest
// finite magnitude the outer end is where IEEE 754 starts rounding to infinity.
RationalInterval rounding_interval(const Binary64& b);

// shortest_decimal of the nearest binary64; InputError naming the value (6 digits) when it
// is beyond the binary64 range (callers add which point of which file).
std::string binary64_decimal(const Rational& x);

}  // namespace certmesh
