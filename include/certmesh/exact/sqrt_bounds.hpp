// certmesh/exact/sqrt_bounds.hpp — rational brackets around square (and k-th) roots.
//
// DESIGN.md: irrational quantities (mu_g and mu_phi of Sec. 5.4.1, lengths) never appear;
// the mesher substitutes a rational on the safe side and proves the property on it.
// These functions give that substitute from integer square roots:
//
//        L            sqrt(x)          U
//   -----|---------------*-------------|-----   U - L <= 2^-bits * max(1, sqrt x)
//        grid 2^-m Z (dyadic), L = U when x is a perfect square on that grid
//
// Preconditions (bugs if violated, std::invalid_argument): x >= 0.
#pragma once

#include "certmesh/exact/number.hpp"

#include <optional>

namespace certmesh {

// floor(sqrt(n)) for n >= 0.
Integer isqrt_floor(const Integer& n);

struct SqrtBounds {
  Rational lower;  // L <= sqrt(x), L >= 0
  Rational upper;  // U >= sqrt(x)
};

// Dyadic L <= sqrt(x) <= U with U - L <= 2^-bits * max(1, sqrt(x)); `bits` may be
// negative (a coarse bracket). L and U lie on a common grid 2^-m Z, and L = U exactly
// when sqrt(x) is on that grid.
SqrtBounds sqrt_bounds(const Rational& x, int bits);
Rational sqrt_lower(const Rational& x, int bits);
Rational sqrt_upper(const Rational& x, int bits);

// The same for k-th roots (k >= 1), on the grid 2^-m: L <= x^(1/k) <= U, U - L <= 2^-m,
// L = U when the root is on the grid; x >= 0.
SqrtBounds root_bounds(const Rational& x, int k, long m);
// x^(1/k) when it is rational (numerator and denominator perfect k-th powers), else nullopt;
// x > 0.
std::optional<Rational> exact_root(const Rational& x, int k);

}  // namespace certmesh
