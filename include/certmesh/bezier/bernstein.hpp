// certmesh/bezier/bernstein.hpp — univariate Bernstein polynomials of any degree, exact.
//
// A polynomial of degree n in the Bernstein basis over [0, 1] is held as its n+1
// coefficients b_0..b_n:   f(t) = sum_i C(n, i) (1-t)^(n-i) t^i b_i,   f(0) = b_0, f(1) = b_n.
// The value type T is Rational (scalar polynomials: hodograph components, det J) or
// Point2 (curves); it needs T + T and Rational * T.
//
// de Casteljau triangle for n = 3 at parameter t (each entry (1-t) * left + t * right):
//
//   b0     b1     b2     b3          left half  (over [0, t]):  b0, b01, b012, b0123
//     b01    b12    b23              right half (over [t, 1]):  b0123, b123, b23, b3
//        b012   b123
//            b0123 = f(t)
//
// Paper Sec. 3 ("We represent all polynomials ... in the Bernstein basis").
#pragma once

#include "certmesh/exact/error.hpp"
#include "certmesh/exact/number.hpp"

#include <string>
#include <utility>
#include <vector>

namespace certmesh {

// C(n, k) exactly, from a cached Pascal triangle; 0 outside 0 <= k <= n. n < 0 throws
// InputError. Thread-safe.
const Integer& binomial(int n, int k);

namespace bernstein_detail {
inline void require_coefficients(std::size_t count, const char* what) {
  if (count == 0) throw InputError(std::string(what) + ": a Bernstein polynomial needs at least one coefficient");
}
}  // namespace bernstein_detail

// f(t) by de Casteljau (any rational t, also outside [0, 1]).
template <class T>
T bernstein_evaluate(std::vector<T> b, const Rational& t) {
  bernstein_detail::require_coefficients(b.size(), "bernstein_evaluate");
  const Rational u = Rational(1) - t;
  for (std::size_t level = b.size() - 1; level > 0; --level)
    for (std::size_t i = 0; i < level; ++i) b[i] = u * b[i] + t * b[i + 1];
  return b[0];
}

// Coefficients of f restricted to [0, t] and to [t, 1], both reparameterised over [0, 1].
// Works for any rational t (t outside [0, 1] extrapolates), the caller restricts.
template <class T>
std::pair<std::vector<T>, std::vector<T>> bernstein_split(std::vector<T> b, const Rational& t) {
  bernstein_detail::require_coefficients(b.size(), "bernstein_split");
  const std::size_t m = b.size();
  const Rational u = Rational(1) - t;
  std::vector<T> left(m), right(m);
  left[0] = b[0];
  right[m - 1] = b[m - 1];
  for (std::size_t level = 1; level < m; ++level) {
    for (std::size_t i = 0; i + level < m; ++i) b[i] = u * b[i] + t * b[i + 1];
    left[level] = b[0];
    right[m - 1 - level] = b[m - 1 - level];
  }
  return {std::move(left), std::move(right)};
}

// The same polynomial in the basis of degree n+1:
//   b'_i = (i / (n+1)) b_{i-1} + (1 - i / (n+1)) b_i.
template <class T>
std::vector<T> bernstein_elevate(const std::vector<T>& b) {
  bernstein_detail::require_coefficients(b.size(), "bernstein_elevate");
  const std::size_t n1 = b.size();  // n + 1
  std::vector<T> e(n1 + 1);
  e[0] = b[0];
  e[n1] = b[n1 - 1];
  for (std::size_t i = 1; i < n1; ++i) {
    const Rational w(static_cast<long>(i), static_cast<long>(n1));
    e[i] = w * b[i - 1] + (Rational(1) - w) * b[i];
  }
  return e;
}

// The same polynomial in the basis of degree `degree` (>= current degree, else InputError),
// in one step:  b'_j = sum_i C(n, i) C(m-n, j-i) / C(m, j) b_i.
template <class T>
std::vector<T> bernstein_elevate_to(const std::vector<T>& b, int degree) {
  bernstein_detail::require_coefficients(b.size(), "bernstein_elevate_to");
  const int n = static_cast<int>(b.size()) - 1;
  if (degree < n)
    throw InputError("bernstein_elevate_to: target degree " + std::to_string(degree) +
                     " is below the current degree " + std::to_string(n));
  if (degree == n) return b;
  const int m = degree;
  std::vector<T> e(static_cast<std::size_t>(m) + 1);
  for (int j = 0; j <= m; ++j) {
    const int lo = j - (m - n) > 0 ? j - (m - n) : 0;
    const int hi = j < n ? j : n;
    T sum = Rational(binomial(n, lo) * binomial(m - n, j - lo), binomial(m, j)) * b[lo];
    for (int i = lo + 1; i <= hi; ++i)
      sum = sum + Rational(binomial(n, i) * binomial(m - n, j - i), binomial(m, j)) * b[i];
    e[static_cast<std::size_t>(j)] = std::move(sum);
  }
  return e;
}

// Coefficients of f' (degree n-1):  n (b_{i+1} - b_i). A constant (one coefficient) has
// the zero polynomial of degree 0 as derivative: {b_0 - b_0}.
template <class T>
std::vector<T> bernstein_derivative(const std::vector<T>& b) {
  bernstein_detail::require_coefficients(b.size(), "bernstein_derivative");
  if (b.size() == 1) return {b[0] + Rational(-1) * b[0]};
  const Rational n(static_cast<long>(b.size() - 1));
  std::vector<T> d;
  d.reserve(b.size() - 1);
  for (std::size_t i = 0; i + 1 < b.size(); ++i) d.push_back(n * (b[i + 1] + Rational(-1) * b[i]));
  return d;
}

}  // namespace certmesh
