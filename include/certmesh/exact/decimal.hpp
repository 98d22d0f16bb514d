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
// Every rejection of the syntax is an InputError quoting the text (shortened when long).
//
// Size limit (max_bits, LimitError with limit() "--max-bits"): the exact value p/q in
// lowest terms must have bit_length(|p|) <= max_bits and bit_length(q) <= max_bits.
// It is checked before any large number is formed, so a hostile "1e-999999999" costs
// nothing: with the mantissa's trailing zeros moved into the exponent, a net decimal
// exponent k with |k| >= max_bits needs more bits (10^k >= 2^k; for k < 0 the mantissa,
// having no factor 10, cancels only 2s or only 5s, so q >= 2^|k|), and so does a decimal
// with more than 2 max_bits + 1 significant digits (log2 m > 3.32 (digits - 1), at most
// |k| log2 5 < 2.33 max_bits of it cancelled). A fraction whose written numerator or
// denominator has more than 2 max_bits + 1 significant digits is refused unread too (only
// a common factor of thousands of digits could bring it under the limit). Within these
// bounds the value is formed exactly and its bit lengths compared.
//
// The default, kDefaultMaxBits = 4096 bits per numerator and denominator: real inputs are
// decimals of at most 17 significant digits (57 bits) times 10^e with e in binary64's range
// (about -324..308), i.e. numerator and denominator under 1130 bits; even a binary64 value
// written out exactly in decimal (up to 767 digits, 2^-1074 at the bottom) needs at most
// 1075 bits. 4096 allows all of these with room, while a parsed number stays below 1 KiB
// and a product of two below 2 KiB, so the exact predicates and subdivisions that follow
// start from bounded sizes (the mesher bounds its own constructed points; DESIGN.md "Bit
// growth is the enemy"). A square of side 1e-10000 is refused at once instead of running
// for minutes.
//
// Printing (to_decimal): N significant digits, round half to even, in the style of C's
// "%.Ng": fixed notation when the decimal exponent X of the rounded value satisfies
// -4 <= X < N, otherwise scientific "d.ddde-7" / "d.ddde+20" (exponent without zero
// padding); trailing zeros and a trailing '.' are removed; zero prints as "0".
// to_fraction_string gives "p" or "p/q" (lowest terms, q > 0), read back exactly by
// parse_rational.
#pragma once

#include "certmesh/exact/number.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace certmesh {

inline constexpr std::size_t kDefaultMaxBits = 4096;

// max_bits >= 1 (std::invalid_argument otherwise: a caller bug).
Rational parse_rational(std::string_view text, std::size_t max_bits = kDefaultMaxBits);
Integer parse_integer(std::string_view text, std::size_t max_bits = kDefaultMaxBits);

// `text` fit for an error message: control bytes as \xHH (a NUL would end what()), and
// when longer than 48 bytes its first 24 and last 12 bytes with its length.
std::string shorten_for_message(std::string_view text);

// significant_digits >= 1 (std::invalid_argument otherwise: a caller bug).
std::string to_decimal(const Rational& r, int significant_digits = 17);
std::string to_fraction_string(const Rational& r);

}  // namespace certmesh
