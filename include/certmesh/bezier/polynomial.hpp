// certmesh/bezier/polynomial.hpp — exact univariate polynomials in the power basis, for
// the decisions that subdivision cannot reach: a common root of two polynomials in an
// interval (gcd + Sturm count), located to an exact rational or a rational bracket.
//
//   p = {a_0, a_1, ..., a_d}  means  a_0 + a_1 t + ... + a_d t^d   ({} is the zero polynomial;
//   results are trimmed: a_d != 0).
//
// Used for: cusps (common root of x'(t), y'(t), curve_regularity.hpp) and a curve end
// point lying on another curve at a non-dyadic parameter (T-contact,
// curve_intersection.hpp). Converted from Bernstein form with
//   a_k = C(n, k) sum_{i <= k} (-1)^(k-i) C(k, i) b_i.
#pragma once

#include "certmesh/exact/number.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace certmesh {

using PowerPolynomial = std::vector<Rational>;

PowerPolynomial power_from_bernstein(const std::vector<Rational>& b);
void trim(PowerPolynomial& p);
Rational evaluate_power(const PowerPolynomial& p, const Rational& t);
PowerPolynomial derivative(const PowerPolynomial& p);
PowerPolynomial multiply(const PowerPolynomial& a, const PowerPolynomial& b);
// Quotient and remainder of a / b (b nonzero, std::invalid_argument otherwise).
std::pair<PowerPolynomial, PowerPolynomial> divide(const PowerPolynomial& a, const PowerPolynomial& b);
// Monic greatest common divisor; {} only when both are zero.
PowerPolynomial polynomial_gcd(PowerPolynomial a, PowerPolynomial b);

// Number of distinct real roots of p (nonzero) in the half-open interval (lo, hi], lo < hi.
int count_roots(const PowerPolynomial& p, const Rational& lo, const Rational& hi);

// A root of p (nonzero) in [lo, hi]: the smallest one's bracket [r0, r1] with
// r1 - r0 <= width, or r0 == r1 when it is exactly known (linear factors, end points,
// bisection points). nullopt when p has no root in [lo, hi].
struct RootBracket {
  Rational lo, hi;
};
std::optional<RootBracket> first_root(const PowerPolynomial& p, const Rational& lo, const Rational& hi,
                                      const Rational& width);

// The rational with the smallest denominator (then numerator) in [lo, hi], lo <= hi
// (continued fractions).
Rational simplest_rational_between(const Rational& lo, const Rational& hi);

// All distinct roots of p (nonzero) in [lo, hi], increasing, each alone in its bracket:
// exact (lo == hi) when a bisection point or end hits it, otherwise in the open interval
// (lo, hi) where the squarefree part of p changes sign exactly once.
std::vector<RootBracket> isolate_roots(const PowerPolynomial& p, const Rational& lo, const Rational& hi);

// Halves an isolating bracket of a root of p (as returned by isolate_roots) until it is
// exact or at most `width` wide; then tries the simplest rational in the bracket, so that
// rational roots with small denominators (1/3, 2/7) come out exact.
RootBracket refine_root(const PowerPolynomial& p, RootBracket bracket, const Rational& width);

// Sign (-1, 0, +1) of h at the root of p isolated by `bracket` (exact: 0 only when h
// vanishes there, decided through gcd(p, h)). h may be any polynomial ({} gives 0).
int sign_at_root(const PowerPolynomial& p, const RootBracket& bracket, const PowerPolynomial& h);

}  // namespace certmesh
