// exact/simplest_rational.hpp: floor the ends; an integer inside is the answer, otherwise
// both ends share the integer part f and the answer is f + 1 / (the simplest rational in
// [1 / (hi - f), 1 / (lo - f)]), one continued-fraction term per step.
#include "certmesh/exact/simplest_rational.hpp"

#include "certmesh/exact/error.hpp"

namespace certmesh {

namespace {

Integer floor_of(const Rational& r) {
  Integer q = numerator_of(r) / denominator_of(r);  // truncates towards zero
  if (r.sign() < 0 && Rational(q) != r) q -= 1;
  return q;
}

}  // namespace

Rational simplest_rational_in(const Rational& lo, const Rational& hi) {
  if (lo.sign() <= 0 || lo > hi)
    throw InputError("simplest_rational_in: needs 0 < lo <= hi, got [" + lo.str() + ", " + hi.str() + "]");
  const Integer f = floor_of(lo);
  if (Rational(f) == lo) return lo;
  if (Rational(f + 1) <= hi) return Rational(f + 1);
  const Rational a = lo - Rational(f), b = hi - Rational(f);  // 0 < a <= b < 1
  return Rational(f) + Rational(1) / simplest_rational_in(Rational(1) / b, Rational(1) / a);
}

}  // namespace certmesh
