// certmesh/bezier/triangle_product.hpp — exact products of Bernstein triangle polynomials.
//
// With B^m_r = C(m; r) u0^r0 u1^r1 u2^r2 and C(m; r) = m! / (r0! r1! r2!) (multinomial),
//     B^m1_r * B^m2_s = C(m1; r) C(m2; s) / C(m1+m2; r+s) * B^(m1+m2)_(r+s),
// so the product of a (degree m1) and b (degree m2) has the degree m1+m2 coefficients
//     c_g = sum_{r+s=g} C(m1; r) C(m2; s) / C(m1+m2; g) * a_r b_s.
// The pairs (r, s) and their integer weights C(m1; r) C(m2; s) depend only on the degrees:
// they are tabulated once per degree pair (thread-safe cache). `f` combines the two
// factors' values (a plain product, a dot or cross product of vectors, ...), which lets
// det J and Q be assembled in one pass (bezier/jacobian.hpp; paper Appendix D).
#pragma once

#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/error.hpp"

#include <cstdint>
#include <string>
#include <type_traits>

namespace certmesh {

// C(d; i, j, d-i-j) = d! / (i! j! (d-i-j)!); 0 outside the simplex.
Integer triangle_multinomial(int d, int i, int j);

struct ProductTerm {
  std::uint32_t r;  // storage index in the degree-m1 net
  std::uint32_t s;  // storage index in the degree-m2 net
  std::uint32_t g;  // storage index in the degree-(m1+m2) net
  Integer weight;   // C(m1; r) C(m2; s)
  long small_weight;  // the same when it fits in 62 bits, else 0 (integer fast paths)
};

// The storage indices of one term without its weight.
struct TermIndices {
  std::uint32_t r, s, g;
};

struct ProductTable {
  int m1 = 0, m2 = 0;
  std::vector<ProductTerm> terms;          // grouped by g, in storage order of g
  std::vector<TermIndices> upper, diagonal;  // m1 == m2 only: the terms with r < s, r == s
  std::vector<Integer> result_multinomial;  // C(m1+m2; g) by storage index of g
  Integer common_multiple;                  // lcm of all C(m1+m2; g)
  std::vector<Integer> cofactor;            // common_multiple / C(m1+m2; g)
  std::vector<long> small_cofactor;         // the same when they fit in 62 bits, else 0
  std::size_t weight_bits = 0, cofactor_bits = 0;  // largest bit lengths of the above
};

// The table for degrees m1, m2 >= 0 (InputError otherwise); built once, then shared.
const ProductTable& product_table(int m1, int m2);

// raw_g = sum_{r+s=g} C(m1; r) C(m2; s) f(a_r, b_s): the product coefficients times
// C(m1+m2; g). S is the value type of f (Rational or Integer).
template <class S, class A, class B, class F>
std::vector<S> bernstein_product_raw(const BernsteinTriangle<A>& a, const BernsteinTriangle<B>& b, F f) {
  require_triangle_net(a, "bernstein_product");
  require_triangle_net(b, "bernstein_product");
  const ProductTable& table = product_table(a.degree, b.degree);
  std::vector<S> raw(triangle_net_size(a.degree + b.degree));
  for (const ProductTerm& t : table.terms) raw[t.g] += t.weight * f(a.net[t.r], b.net[t.s]);
  return raw;
}

// out_g += sum_{r+s=g} f(r, s) for a symmetric f (f(r, s) = f(s, r), a table of one degree
// with itself, e.g. a square): each unordered pair {r, s} is taken once and doubled, then
// the diagonal added; about half the work of all ordered pairs. add(out_g, r, s) adds
// f(r, s) to out_g (storage indices). `out` starts at zero (its terms are doubled); T is
// Integer or a type with + (exact/fixed_int.hpp).
template <class T, class Add>
void add_symmetric_products(const ProductTable& square, std::vector<T>& out, Add add) {
  if (square.m1 != square.m2)
    throw InputError("add_symmetric_products: the table of degrees " + std::to_string(square.m1) + ", " +
                     std::to_string(square.m2) + " is not a square's");
  for (const TermIndices& t : square.upper) add(out[t.g], t.r, t.s);
  for (T& v : out) {
    if constexpr (std::is_same_v<T, Integer>) mpz_mul_2exp(v.backend().data(), v.backend().data(), 1);
    else v = v + v;
  }
  for (const TermIndices& t : square.diagonal) add(out[t.g], t.r, t.r);
}

// The exact product polynomial (degree m1 + m2); f as above, returning a Rational.
template <class A, class B, class F>
BernsteinTriangle<Rational> bernstein_product(const BernsteinTriangle<A>& a, const BernsteinTriangle<B>& b, F f) {
  std::vector<Rational> raw = bernstein_product_raw<Rational>(a, b, f);
  const ProductTable& table = product_table(a.degree, b.degree);
  for (std::size_t g = 0; g < raw.size(); ++g) raw[g] /= Rational(table.result_multinomial[g]);
  return {a.degree + b.degree, std::move(raw)};
}

// The plain product of two scalar polynomials.
inline BernsteinTriangle<Rational> bernstein_product(const BernsteinTriangle<Rational>& a,
                                                     const BernsteinTriangle<Rational>& b) {
  return bernstein_product(a, b, [](const Rational& x, const Rational& y) { return x * y; });
}

}  // namespace certmesh
