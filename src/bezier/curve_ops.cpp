// Curve operations on top of the generic Bernstein algorithms of bernstein.hpp.
#include "certmesh/bezier/curve_ops.hpp"

#include "certmesh/bezier/bernstein.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"

#include <algorithm>
#include <sstream>
#include <string>

namespace certmesh {

namespace {

std::string describe(const Rational& r) {
  std::ostringstream os;
  os << r;
  return os.str();
}

// The poles' x (axis 0) or y (axis 1) over one common denominator.
CommonDenominator axis_over_common_denominator(const BezierCurve& c, int axis) {
  std::vector<const Rational*> v;
  v.reserve(c.poles.size());
  for (const Point2& q : c.poles) v.push_back(axis == 0 ? &q.x : &q.y);
  return common_denominator_of(v);
}

// sum_i B_i^m(t) b_i / den for t = p / q (q > 0), de Casteljau on integers:
// b_i <- (q - p) b_i + p b_(i+1) needs no division, and the value is b_0 / (den q^m), reduced
// once (the Rational recurrence takes a gcd per operation). b is used up.
Rational integer_de_casteljau(std::vector<Integer>& b, const Integer& den, const Integer& p, const Integer& q) {
  const Integer s = q - p;
  Integer scale = den;
  for (std::size_t level = b.size() - 1; level > 0; --level) {
    for (std::size_t i = 0; i < level; ++i) {
      mpz_mul(b[i].backend().data(), b[i].backend().data(), s.backend().data());
      mpz_addmul(b[i].backend().data(), p.backend().data(), b[i + 1].backend().data());
    }
    scale *= q;
  }
  return Rational(b[0], scale);
}

// The poles, or with `derivative` the hodograph's vectors m (p_(i+1) - p_i), evaluated at t.
Point2 evaluate_on_integers(const BezierCurve& c, const Rational& t, bool derivative) {
  const Integer p = numerator_of(t), q = denominator_of(t);
  const auto axis = [&](int a) {
    CommonDenominator cd = axis_over_common_denominator(c, a);
    if (derivative) {
      const Integer m(static_cast<long>(c.degree()));
      for (std::size_t i = 0; i + 1 < cd.num.size(); ++i) cd.num[i] = (cd.num[i + 1] - cd.num[i]) * m;
      cd.num.pop_back();
    }
    return integer_de_casteljau(cd.num, cd.den, p, q);
  };
  Rational x = axis(0);
  return {std::move(x), axis(1)};
}

}  // namespace

void require_poles(const BezierCurve& c, std::size_t min_poles, const char* operation) {
  if (c.poles.size() < min_poles)
    throw InputError(std::string(operation) + ": curve has " + std::to_string(c.poles.size()) +
                     " poles, needs at least " + std::to_string(min_poles));
}

bool is_constant(const BezierCurve& c) {
  if (c.poles.empty()) return false;
  return std::all_of(c.poles.begin(), c.poles.end(),
                     [&](const Point2& p) { return p == c.poles.front(); });
}

void require_nondegenerate(const BezierCurve& c, const char* operation) {
  require_poles(c, 2, operation);
  if (is_constant(c)) {
    std::ostringstream os;
    os << operation << ": zero-length curve (all " << c.poles.size() << " poles equal "
       << c.poles.front() << ")";
    throw InputError(os.str());
  }
}

Point2 evaluate(const BezierCurve& c, const Rational& t) {
  require_poles(c, 1, "evaluate");
  if (c.poles.size() == 1 || t.is_zero()) return c.poles.front();
  if (t == 1) return c.poles.back();
  return evaluate_on_integers(c, t, false);
}

std::pair<BezierCurve, BezierCurve> split(const BezierCurve& c, const Rational& t) {
  require_poles(c, 1, "split");
  if (sign_of(t) <= 0 || t >= 1)
    throw InputError("split: parameter " + describe(t) + " is not strictly between 0 and 1");
  auto halves = bernstein_split(c.poles, t);
  return {BezierCurve(std::move(halves.first)), BezierCurve(std::move(halves.second))};
}

BezierCurve restrict_to(const BezierCurve& c, const Rational& t0, const Rational& t1) {
  require_poles(c, 1, "restrict_to");
  for (const Rational* t : {&t0, &t1})
    if (sign_of(*t) < 0 || *t > 1)
      throw InputError("restrict_to: parameter " + describe(*t) + " is outside [0, 1]");
  if (t0 == t1) throw InputError("restrict_to: empty interval [" + describe(t0) + ", " + describe(t1) + "]");
  if (t0 > t1) return reversed(restrict_to(c, t1, t0));
  // Cut at t1 first, then the left piece (over [0, t1]) at t0 / t1.
  std::vector<Point2> poles = c.poles;
  if (t1 < 1) poles = bernstein_split(std::move(poles), t1).first;
  if (sign_of(t0) > 0) poles = bernstein_split(std::move(poles), t0 / t1).second;
  return BezierCurve(std::move(poles));
}

BezierCurve reversed(const BezierCurve& c) {
  return BezierCurve(std::vector<Point2>(c.poles.rbegin(), c.poles.rend()));
}

namespace {

// The segment a -> b at degree n: ((n - i) a + i b) / n, on integers over one denominator
// per axis (one canonicalisation per coordinate instead of a Rational product and sum).
BezierCurve elevated_segment(const Point2& a, const Point2& b, int n) {
  const CommonDenominator cx = common_denominator_of({&a.x, &b.x}), cy = common_denominator_of({&a.y, &b.y});
  const Integer dx = cx.den * n, dy = cy.den * n;
  std::vector<Point2> poles;
  poles.reserve(static_cast<std::size_t>(n) + 1);
  poles.push_back(a);
  for (int i = 1; i < n; ++i)
    poles.emplace_back(Rational(cx.num[0] * (n - i) + cx.num[1] * i, dx), Rational(cy.num[0] * (n - i) + cy.num[1] * i, dy));
  poles.push_back(b);
  return BezierCurve(std::move(poles));
}

}  // namespace

BezierCurve elevate(const BezierCurve& c, int n) {
  require_poles(c, 1, "elevate");
  if (c.degree() == 1 && n > 1) return elevated_segment(c.front(), c.back(), n);
  return BezierCurve(bernstein_elevate_to(c.poles, n));
}

BezierCurve hodograph(const BezierCurve& c) {
  require_poles(c, 2, "hodograph");
  return BezierCurve(bernstein_derivative(c.poles));
}

Point2 derivative_at(const BezierCurve& c, const Rational& t) {
  require_poles(c, 2, "derivative_at");
  if (c.poles.size() == 2) return c.poles[1] - c.poles[0];  // a segment: constant
  return evaluate_on_integers(c, t, true);
}

}  // namespace certmesh
