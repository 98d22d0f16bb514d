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

}  // namespace certmesh
