// certmesh/exact/decimal.hpp — exact conversion between text and Rational.
//
// Input numbers are read exactly as written (FORMATS.md): "0.1" is 1/10, "1e-3" is
// 1/1000, "-3/7" is a fraction. Output decimals are correctly rounded with integer
// arithmetic only (there is no floating point in certmesh, DESIGN.md).
//
// Accepted grammar (no spaces, no hex, no inf/nan):
//   integer  := [+-] digits
//   decimal  := [+-] (digits [. [digits]] | . digits) [(e|E) [+-] digits]
//   fraction := [+-] digits / digits          (denominator unsigned and non-zero;
//                                              "6/4" is read as 3/2)
// Exponents are limited to |e| <= kMaxDecimalExponent (beyond: InputError, because
// 10^e would take megabytes). Every rejection is an InputError quoting the text.
//
// Printing (to_decimal): N significant digits, round half to even, in the style of C's
// "%.Ng": fixed notation when the decimal exponent X of the rounded value satisfies
// -4 <= X < N, otherwise scientific "d.ddde-7" / "d.ddde+20" (exponent without zero
// padding); trailing zeros and a trailing '.' are removed; zero prints as "0".
// to_fraction_string gives "p" or "p/q" (lowest terms, q > 0), read back exactly by
// parse_rational.
#pragma once

#include "certmesh/exact/number.hpp"

#include <string>
#include <string_view>

namespace certmesh {

inline constexpr long kMaxDecimalExponent = 100000;

Rational parse_rational(std::string_view text);
Integer parse_integer(std::string_view text);

// significant_digits >= 1 (std::invalid_argument otherwise: a caller bug).
std::string to_decimal(const Rational& r, int significant_digits = 17);
std::string to_fraction_string(const Rational& r);

}  // namespace certmesh
