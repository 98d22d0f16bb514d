// envelope/warp.hpp: envelope triangles, their warp maps (polynomial or homogeneous) and
// the certified checks (2c), (2d).
#include "certmesh/envelope/warp.hpp"

#include "certmesh/bezier/barycentric_extension.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/envelope/warp_quality.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/predicates.hpp"
#include "certmesh/quality/certified_tests.hpp"
#include "certmesh/quality/rational_certificate.hpp"

namespace certmesh::envelope {

bool EnvelopeTriangle::has_positive_weights() const {
  for (const Rational& w : weights.net)
    if (sign_of(w) <= 0) return false;
  return true;
}

namespace {

// The homogeneous components of a weighted edge as two plane curves: (w x, w y) and (w, 0)
// (weight 1 throughout for a polynomial edge). The extension is linear in the outer control
// points, so extending each and recombining is the homogeneous extension.
std::pair<BezierCurve, BezierCurve> homogeneous_parts(const WeightedCurve& e) {
  std::vector<Point2> xy, w;
  for (std::size_t i = 0; i < e.curve.poles.size(); ++i) {
    const Rational wi = e.is_rational() ? e.weights[i] : Rational(1);
    xy.push_back(wi * e.curve.poles[i]);
    w.emplace_back(wi, Rational(0));
  }
  return {BezierCurve(std::move(xy)), BezierCurve(std::move(w))};
}

}  // namespace

void set_warp(EnvelopeTriangle& t, const WeightedCurve& e0, const WeightedCurve& e1, const WeightedCurve& e2) {
  if (!e0.is_rational() && !e1.is_rational() && !e2.is_rational()) {
    t.warp = from_edges(e0.curve, e1.curve, e2.curve);
    t.weights = {0, {}};
    return;
  }
  const auto [x0, w0] = homogeneous_parts(e0);
  const auto [x1, w1] = homogeneous_parts(e1);
  const auto [x2, w2] = homogeneous_parts(e2);
  const BezierTriangle xy = from_edges(x0, x1, x2), w = from_edges(w0, w1, w2);
  t.warp = {xy.degree, {}};
  t.weights = {w.degree, {}};
  for (std::size_t g = 0; g < xy.net.size(); ++g) {
    const Rational& wg = w.net[g].x;
    // a weight <= 0 leaves the pole undefined: kept unprojected, and check_warp fails
    t.warp.net.push_back(sign_of(wg) > 0 ? Point2(xy.net[g].x / wg, xy.net[g].y / wg) : xy.net[g]);
    t.weights.net.push_back(wg);
  }
}

EnvelopeTriangle curve_envelope(const BezierCurve& c, Side side, const Point2& apex, const std::vector<Rational>& weights) {
  require_nondegenerate(c, "curve_envelope");
  const Point2& p0 = c.front();
  const Point2& pn = c.back();
  const int sg = side == Side::Left ? 1 : -1;
  if (sg * orient2d(p0, pn, apex) <= 0)
    throw InputError("curve_envelope: the apex is not strictly on the requested side of the base line");
  EnvelopeTriangle t;
  t.side = side;
  if (side == Side::Left) {
    t.domain = {p0, pn, apex};
    set_warp(t, {c, weights}, {BezierCurve({pn, apex}), {}}, {BezierCurve({apex, p0}), {}});
  } else {
    t.domain = {pn, p0, apex};
    set_warp(t, reversed(c, weights), {BezierCurve({p0, apex}), {}}, {BezierCurve({apex, pn}), {}});
  }
  return t;
}

WarpCheck check_warp(const EnvelopeTriangle& t, const QualityParams& params, const std::optional<Rational>& mips_limit) {
  const SubdivisionLimits limits{params.quality_depth, SubdivisionLimits{}.max_subnets};
  // The scaled Jacobian does not depend on the domain (an affine change of the domain
  // scales det J by a constant), so quality/'s reference map serves (2d) directly.
  if (t.is_rational()) {
    if (!t.has_positive_weights()) return {false, WarpCheck::ScaledJacobian};
    EnclosureOptions options;
    options.limits = limits;
    // D and w once for (2d) and (2c)
    const RationalJacobianFactors f = rational_jacobian_factors(t.rational());
    if (scaled_jacobian_at_least(f, params.rho, options).answer != Certainty::Holds)
      return {false, WarpCheck::ScaledJacobian};
    if (mips_limit && rational_warp_mips_at_most(f, t.domain, *mips_limit, params.quality_depth) != Certainty::Holds)
      return {false, WarpCheck::Mips};
    return {true, WarpCheck::None};
  }
  if (scaled_jacobian_at_least(t.warp, params.rho, limits).answer != Certainty::Holds)
    return {false, WarpCheck::ScaledJacobian};
  if (mips_limit && warp_mips_at_most(t.warp, t.domain, *mips_limit, params.quality_depth) != Certainty::Holds)
    return {false, WarpCheck::Mips};
  return {true, WarpCheck::None};
}

std::optional<Rational> warp_mips_bound(const EnvelopeTriangle& t, int depth) {
  if (!t.is_rational()) return warp_mips_upper(t.warp, t.domain, depth);
  if (!t.has_positive_weights()) return std::nullopt;
  return rational_warp_mips_upper(t.rational(), t.domain, depth);
}

}  // namespace certmesh::envelope
