// certmesh/exact/bits.hpp — sizes, integer parts and dyadic rounding of exact numbers.
//
// DESIGN.md "Bit growth is the enemy": every point the mesher is free to move is
// rounded to a dyadic grid 2^-m Z whose m comes from the local size (floor_log2 of a
// squared radius). These functions are that machinery, in exact integer arithmetic.
//
// Conventions
//  - bit_length(z) is the number of bits of |z| (0 for z = 0); for a Rational it is the
//    larger of the numerator's and the denominator's bit lengths (a cost measure).
//  - Dyadic grid of exponent m: the points k * 2^-m, k integer; m may be negative
//    (coarse grids 2^|m| Z). Rounding goes to the nearest grid point, ties to the one
//    with even k (so rounding never drifts in one direction).
//  - floor_log2(x) for x > 0 is the largest integer e with 2^e <= x.
// Preconditions violated by a caller (non-positive argument to floor_log2) are bugs,
// reported with std::invalid_argument.
#pragma once

#include "certmesh/exact/number.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace certmesh {

std::size_t bit_length(const Integer& z);
std::size_t bit_length(const Rational& r);

// Exact 2^e for any integer e (negative e gives 1/2^|e|).
Rational power_of_two(long e);

Integer floor_to_integer(const Rational& x);
Integer ceil_to_integer(const Rational& x);
// Nearest integer, ties to even.
Integer round_half_even(const Rational& x);
// The same for num / den with den > 0, on integers (one division with remainder).
Integer round_half_even_quotient(const Integer& num, const Integer& den);

// Nearest point of 2^-m Z, ties to even multiples.
Rational round_to_dyadic(const Rational& x, long m);
// floor(x 2^m) and ceil(x 2^m) for any integer m, from the numerator and denominator.
Integer floor_times_power_of_two(const Rational& x, long m);
Integer ceil_times_power_of_two(const Rational& x, long m);
// Directed versions, for rational substitutes on a known safe side (DESIGN.md):
// the largest grid point <= x and the smallest grid point >= x.
Rational floor_to_dyadic(const Rational& x, long m);
Rational ceil_to_dyadic(const Rational& x, long m);

// Short bounds on the safe side, for certified claims written to files: x itself when it
// has at most kShortBoundBits bits (bit_length; high enough that ordinary meshes keep their
// exact claims and bytes), else x rounded to 64 significant bits,
// down for a lower bound and up for an upper one. `keep`, when x is on its safe side of it
// (a threshold the claim must still meet: rho, mu, an inherited bound), is never crossed:
// the result is then max(rounded, keep) (resp. min), which still bounds x.
inline constexpr std::size_t kShortBoundBits = 1024;
Rational short_lower_bound(const Rational& x, const std::optional<Rational>& keep = std::nullopt);
Rational short_upper_bound(const Rational& x, const std::optional<Rational>& keep = std::nullopt);

// k * 2^-m as a canonical Rational, for any integer m (cheaper than k * power_of_two(-m):
// only common factors 2 are removed, no gcd).
Rational dyadic_rational(const Integer& k, long m);

// A hash of the exact value (from the canonical numerator and denominator, so equal values
// hash equally), for hash maps keyed by exact points.
std::size_t hash_of(const Rational& r);

// Least common multiple of positive integers (denominators).
Integer lcm_of(const Integer& a, const Integer& b);

// Values over one common denominator: value_i = num[i] / den with den > 0 the lcm of the
// denominators (for exact arithmetic on many rationals without a gcd per operation).
struct CommonDenominator {
  std::vector<Integer> num;
  Integer den;
};
CommonDenominator common_denominator_of(const std::vector<const Rational*>& values);

// p q - r s for Rationals of denominator 1, on their numerators (no Rational, no gcd).
Integer integer_product_difference(const Rational& p, const Rational& q, const Rational& r, const Rational& s);

// out = w[0] a + w[1] b + w[2] c, accumulated in place (no temporaries).
void assign_weighted_sum(Integer& out, const Integer (&w)[3], const Integer& a, const Integer& b,
                         const Integer& c);

// Largest e with 2^e <= x; x must be > 0.
long floor_log2(const Rational& x);

}  // namespace certmesh
