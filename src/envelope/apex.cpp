#include "certmesh/envelope/apex.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/geom/circumcenter.hpp"
#include "certmesh/geom/predicates.hpp"

namespace certmesh::envelope {

namespace {

// +1 for Left: "into the side" means cross(pn - p0, w) has this sign.
int side_sign(Side s) { return s == Side::Left ? 1 : -1; }

// Enlargement of the rotation that leaves room for rounding the apex (see header).
const Rational kRotationSlack{257, 256};

// The direction of b - a as a vector of integers: (b - a) times the positive product of
// the four denominators, formed without the gcds of Rational subtraction. Every test below
// reads only signs and angles of such differences, which a positive factor leaves alone.
// The coordinates of b - a as numerator over positive denominator, without gcds.
void difference_parts(const Point2& a, const Point2& b, Integer& nx, Integer& dx, Integer& ny, Integer& dy) {
  // read in place: numerator_of / denominator_of would copy
  const auto num = [](const Rational& r) { return mpq_numref(r.backend().data()); };
  const auto den = [](const Rational& r) { return mpq_denref(r.backend().data()); };
  const auto coordinate = [&](const Rational& from, const Rational& to, Integer& n, Integer& d) {
    mpz_mul(n.backend().data(), num(to), den(from));
    mpz_submul(n.backend().data(), num(from), den(to));
    mpz_mul(d.backend().data(), den(from), den(to));
  };
  coordinate(a.x, b.x, nx, dx);
  coordinate(a.y, b.y, ny, dy);
}

Point2 direction(const Point2& a, const Point2& b) {
  Integer nx, dx, ny, dy;
  difference_parts(a, b, nx, dx, ny, dy);
  mpz_mul(nx.backend().data(), nx.backend().data(), dy.backend().data());
  mpz_mul(ny.backend().data(), ny.backend().data(), dx.backend().data());
  return {Rational(nx), Rational(ny)};
}

// With the positive factor itself: b - a = direction / scale.
std::pair<Point2, Integer> scaled_direction(const Point2& a, const Point2& b) {
  Integer nx, dx, ny, dy;
  difference_parts(a, b, nx, dx, ny, dy);
  mpz_mul(nx.backend().data(), nx.backend().data(), dy.backend().data());
  mpz_mul(ny.backend().data(), ny.backend().data(), dx.backend().data());
  mpz_mul(dx.backend().data(), dx.backend().data(), dy.backend().data());
  return {{Rational(nx), Rational(ny)}, std::move(dx)};
}

// cross(u, v) of integer directions, on the numerators.
Integer integer_cross(const Point2& u, const Point2& v) { return integer_product_difference(u.x, v.y, u.y, v.x); }

int cross_sign(const Point2& u, const Point2& v) { return integer_cross(u, v).sign(); }

// The integer direction d rotated by atan(p / q), q > 0: (q d.x - p d.y, p d.x + q d.y)
// counter-clockwise (q times `rotated`), clockwise with -p.
Point2 rotated_direction(const Point2& d, const Integer& p, const Integer& q, bool ccw) {
  const Integer sp = ccw ? p : Integer(-p);
  Integer x, y;
  mpz_mul(x.backend().data(), q.backend().data(), mpq_numref(d.x.backend().data()));
  mpz_submul(x.backend().data(), sp.backend().data(), mpq_numref(d.y.backend().data()));
  mpz_mul(y.backend().data(), sp.backend().data(), mpq_numref(d.x.backend().data()));
  mpz_addmul(y.backend().data(), q.backend().data(), mpq_numref(d.y.backend().data()));
  return {Rational(x), Rational(y)};
}

// The first control vector leaving each end (start_tangent, end_tangent of curve_shape.hpp)
// as directions.
Point2 start_direction(const BezierCurve& c) {
  for (std::size_t k = 1; k < c.poles.size(); ++k)
    if (c.poles[k] != c.front()) return direction(c.front(), c.poles[k]);
  return {};  // unreachable: the callers require a non-degenerate curve
}
Point2 end_direction(const BezierCurve& c) {
  for (std::size_t k = c.poles.size() - 1; k-- > 0;)
    if (c.poles[k] != c.back()) return direction(c.back(), c.poles[k]);
  return {};
}

// The same angle with integer c and s (a positive multiple).
RationalAngle integer_direction(const RationalAngle& a) {
  const Integer dc = denominator_of(a.c), ds = denominator_of(a.s);
  return {a.c * Rational(dc * ds), a.s * Rational(dc * ds)};
}

// [phi, 180 - 2 phi] for tan phi, computed once per tan phi and thread.
struct AngleRange {
  Rational tan_phi{-1};
  bool empty = true;
  RationalAngle lo, hi;
};
const AngleRange& inner_angle_range(const Rational& tan_phi) {
  thread_local AngleRange range;
  if (range.tan_phi != tan_phi) {
    range.tan_phi = tan_phi;
    range.empty = tan_phi * tan_phi > 3;
    if (range.empty) return range;
    // as integer directions, so that comparing with them multiplies integers only
    range.lo = integer_direction(angle_from_tan(tan_phi));
    range.hi = integer_direction(supplement(multiply_angle(angle_from_tan(tan_phi), 2)));
  }
  return range;
}

}  // namespace

std::optional<Point2> apex_candidate(const BezierCurve& c, Side side, const Rational& tan_rotation) {
  require_nondegenerate(c, "apex");
  const Point2& p0 = c.front();
  const Point2& pn = c.back();
  if (p0 == pn) return std::nullopt;
  const int sg = side_sign(side);
  // On integer directions (rotated by tan = p / q as q times the rotation): every vector below
  // is a positive multiple of the one on exact differences, and s scales inversely with a0,
  // so the candidate p0 + s a0 is the same point.
  const auto [base, scale] = scaled_direction(p0, pn);  // pn - p0 = base / scale
  const Point2 d0 = start_direction(c);
  const Point2 dn = end_direction(c);
  // At each end, the direction further into the side: the tangent if it points into the
  // side, else the base line; then rotate further into the side (Fig. 6).
  const Point2 from0 = sg * cross_sign(base, d0) > 0 ? d0 : base;
  const Point2 fromn = sg * cross_sign(base, dn) > 0 ? dn : Point2(-base);
  const Integer p = numerator_of(tan_rotation), q = denominator_of(tan_rotation);
  const Point2 a0 = rotated_direction(from0, p, q, sg > 0);
  const Point2 an = rotated_direction(fromn, p, q, sg < 0);
  const Integer den = integer_cross(a0, an);
  if (den.sign() == 0) return std::nullopt;
  // p0 + s a0 = pn + u an, s = cross(pn - p0, an) / den, u = cross(pn - p0, a0) / den.
  const Integer s_num = integer_cross(base, an);
  if (s_num.sign() * den.sign() <= 0 || integer_cross(base, a0).sign() * den.sign() <= 0) return std::nullopt;
  const Rational s(s_num, den * scale);  // s for the directions: pn - p0 = base / scale
  return p0 + s * a0;
}

bool apex_is_valid(const BezierCurve& c, Side side, const Point2& o, const Rational& tan_phi) {
  require_nondegenerate(c, "apex_is_valid");
  const Point2& p0 = c.front();
  const Point2& pn = c.back();
  if (p0 == pn) return false;
  const int sg = side_sign(side);
  const Point2 to_o0 = direction(p0, o), to_on = direction(pn, o);
  if (sg * cross_sign(direction(p0, pn), to_o0) <= 0) return false;  // orient2d(p0, pn, o)
  const Point2 d0 = start_direction(c);
  const Point2 dn = end_direction(c);
  // The curve must leave each end on the outer side of the straight edge there, else
  // the curved triangle is folded (its "inner angle" would be a reflex or negative one).
  if (sg * cross_sign(d0, to_o0) <= 0) return false;
  if (sg * cross_sign(dn, to_on) >= 0) return false;
  const AngleRange& range = inner_angle_range(tan_phi);
  if (range.empty) return false;  // phi > 60 degrees: [phi, 180 - 2 phi] is empty
  const auto in_range = [&](const Point2& u, const Point2& v) {
    const RationalAngle a = angle_between(u, v);
    return compare_angles(a, range.lo) >= 0 && compare_angles(a, range.hi) <= 0;
  };
  return in_range(-to_on, -to_o0) && in_range(to_o0, d0) && in_range(dn, to_on);
}

std::optional<Point2> apex(const BezierCurve& c, Side side, const QualityParams& params) {
  require_nondegenerate(c, "apex");
  if (c.front() == c.back()) return std::nullopt;
  const auto candidate = apex_candidate(c, side, params.tan_phi * kRotationSlack);
  if (!candidate) return std::nullopt;
  const long m = grid_exponent_for(width_squared(c), params.rounding_k);
  const Point2 o = round_to_dyadic_grid(*candidate, m);
  if (!apex_is_valid(c, side, o, params.tan_phi)) return std::nullopt;
  return o;
}

}  // namespace certmesh::envelope
