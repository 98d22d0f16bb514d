#include "certmesh/envelope/apex.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/geom/circumcenter.hpp"
#include "certmesh/geom/predicates.hpp"

namespace certmesh::envelope {

namespace {

// +1 for Left: "into the side" means cross(pn - p0, w) has this sign.
int side_sign(Side s) { return s == Side::Left ? 1 : -1; }

// d rotated by atan(t), counter-clockwise or clockwise (scaled by 1/cos: exact).
Point2 rotated(const Point2& d, const Rational& t, bool ccw) {
  return ccw ? Point2{d.x - t * d.y, t * d.x + d.y} : Point2{d.x + t * d.y, -t * d.x + d.y};
}

// Enlargement of the rotation that leaves room for rounding the apex (see header).
const Rational kRotationSlack{257, 256};

}  // namespace

std::optional<Point2> apex_candidate(const BezierCurve& c, Side side, const Rational& tan_rotation) {
  require_nondegenerate(c, "apex");
  const Point2& p0 = c.front();
  const Point2& pn = c.back();
  if (p0 == pn) return std::nullopt;
  const int sg = side_sign(side);
  const Point2 base = pn - p0;
  const Point2 d0 = start_tangent(c);
  const Point2 dn = end_tangent(c);
  // At each end, the direction further into the side: the tangent if it points into the
  // side, else the base line; then rotate further into the side (Fig. 6).
  const Point2 from0 = sg * sign_of(cross(base, d0)) > 0 ? d0 : base;
  const Point2 fromn = sg * sign_of(cross(base, dn)) > 0 ? dn : Point2(-base);
  const Point2 a0 = rotated(from0, tan_rotation, sg > 0);
  const Point2 an = rotated(fromn, tan_rotation, sg < 0);
  const Rational den = cross(a0, an);
  if (den.sign() == 0) return std::nullopt;
  // p0 + s a0 = pn + u an.
  const Rational s = cross(base, an) / den;
  const Rational u = cross(base, a0) / den;
  if (s.sign() <= 0 || u.sign() <= 0) return std::nullopt;
  return p0 + s * a0;
}

bool apex_is_valid(const BezierCurve& c, Side side, const Point2& o, const Rational& tan_phi) {
  require_nondegenerate(c, "apex_is_valid");
  const Point2& p0 = c.front();
  const Point2& pn = c.back();
  if (p0 == pn) return false;
  const int sg = side_sign(side);
  if (sg * orient2d(p0, pn, o) <= 0) return false;
  const Point2 d0 = start_tangent(c);
  const Point2 dn = end_tangent(c);
  // The curve must leave each end on the outer side of the straight edge there, else
  // the curved triangle is folded (its "inner angle" would be a reflex or negative one).
  if (sg * sign_of(cross(d0, o - p0)) <= 0) return false;
  if (sg * sign_of(cross(dn, o - pn)) >= 0) return false;
  if (tan_phi * tan_phi > 3) return false;  // phi > 60 degrees: [phi, 180 - 2 phi] is empty
  const RationalAngle lo = angle_from_tan(tan_phi);
  const RationalAngle hi = supplement(multiply_angle(lo, 2));
  const auto in_range = [&](const Point2& u, const Point2& v) {
    return angle_at_least(u, v, lo) && angle_at_most(u, v, hi);
  };
  return in_range(pn - o, p0 - o) && in_range(o - p0, d0) && in_range(dn, o - pn);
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
