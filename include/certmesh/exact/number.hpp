// certmesh/exact/number.hpp — the exact number types of the whole project.
//
// Integer and Rational are GMP numbers (mpz_t, mpq_t) behind Boost.Multiprecision.
// This is the one place that names the representation: everything else says
// certmesh::Integer / certmesh::Rational, so a later change (dyadic or int64/__int128
// fast paths for the CDT predicates, see DESIGN.md) touches only this header.
//
// Conventions
//  - Expression templates are off (et_off): `auto x = a * b;` is a value, never a
//    dangling expression object. Cost is measured in bench/.
//  - A Rational is always canonical (lowest terms, positive denominator); GMP keeps it so.
//  - There is no floating point anywhere in certmesh; conversions to text go through
//    exact/decimal.hpp.
#pragma once

#include <boost/multiprecision/gmp.hpp>

namespace certmesh {

using Integer = boost::multiprecision::number<boost::multiprecision::gmp_int,
                                              boost::multiprecision::et_off>;
using Rational = boost::multiprecision::number<boost::multiprecision::gmp_rational,
                                               boost::multiprecision::et_off>;

inline Integer numerator_of(const Rational& r) { return boost::multiprecision::numerator(r); }
inline Integer denominator_of(const Rational& r) { return boost::multiprecision::denominator(r); }

// -1, 0 or +1.
inline int sign_of(const Rational& r) { return r.sign(); }
inline int sign_of(const Integer& z) { return z.sign(); }

inline Rational make_rational(const Integer& p, const Integer& q) { return Rational(p, q); }

// A closed interval [lo, hi] of rationals.
struct RationalInterval {
  Rational lo, hi;
  bool contains(const Rational& v) const { return lo <= v && v <= hi; }
};

}  // namespace certmesh
