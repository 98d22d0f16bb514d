// envelope/warp.hpp: envelope triangles, their warp maps (polynomial or homogeneous) and
// the certified checks (2c), (2d).
#include "certmesh/envelope/warp.hpp"

#include "certmesh/bezier/barycentric_extension.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/envelope/warp_quality.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/predicates.hpp"
#include "certmesh/quality/certified_tests.hpp"
#include "certmesh/quality/rational_certificate.hpp"

#include <array>
#include <stdexcept>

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
  const std::array<const WeightedCurve*, 3> edges{&e0, &e1, &e2};
  // corner k, where edge k starts: the weight a rational edge has there, else 1
  std::array<Rational, 3> corner{};
  for (int k = 0; k < 3; ++k) {
    const WeightedCurve& next = *edges[k];
    const WeightedCurve& prev = *edges[(k + 2) % 3];
    corner[k] = next.is_rational() ? next.weights.front() : prev.is_rational() ? prev.weights.back() : Rational(1);
  }
  std::array<std::pair<BezierCurve, BezierCurve>, 3> parts;
  for (int k = 0; k < 3; ++k) {
    const WeightedCurve& e = *edges[k];
    const Rational& wa = corner[k];
    const Rational& wb = corner[(k + 1) % 3];
    if (e.is_rational() || (wa == 1 && wb == 1)) {
      parts[k] = homogeneous_parts(e);
      continue;
    }
    // a straight edge between weighted corners: the rational segment of those end weights
    if (e.curve.degree() != 1) throw std::logic_error("set_warp: a polynomial curved edge meets a corner of weight != 1");
    parts[k] = homogeneous_parts({e.curve, {wa, wb}});
  }
  const BezierTriangle xy = from_edges(parts[0].first, parts[1].first, parts[2].first);
  const BezierTriangle w = from_edges(parts[0].second, parts[1].second, parts[2].second);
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
  // The apex takes the mean of the end weights (1 when both are 1): as bisection shrinks a
  // piece whose end weights tend to each other (pieces near unit ends), its warp tends to an
  // affine map; an apex of weight 1 would leave it a projective one of weight ratio up to
  // 1 + 2^-7, whose scaled Jacobian and MIPS no bisection improves.
  const Rational w0 = weights.empty() ? Rational(1) : weights.front(), wn = weights.empty() ? Rational(1) : weights.back();
  const Rational wo = (w0 + wn) / 2;
  const auto side_edge = [&](const Point2& a, const Rational& wa, const Point2& b, const Rational& wb) {
    return WeightedCurve{BezierCurve({a, b}), wo == 1 ? std::vector<Rational>{} : std::vector<Rational>{wa, wb}};
  };
  if (side == Side::Left) {
    t.domain = {p0, pn, apex};
    set_warp(t, {c, weights}, side_edge(pn, wn, apex, wo), side_edge(apex, wo, p0, w0));
  } else {
    t.domain = {pn, p0, apex};
    set_warp(t, reversed(c, weights), side_edge(p0, w0, apex, wo), side_edge(apex, wo, pn, wn));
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
  // The identity (a straight piece's envelope) on a CCW domain has scaled Jacobian 1 and
  // MIPS 2, the least MIPS there is (geom/mips.hpp), everywhere: nothing to subdivide.
  if (is_identity_on(t.warp, t.domain) && orient2d(t.domain[0], t.domain[1], t.domain[2]) > 0 && params.rho <= 1 &&
      (!mips_limit || *mips_limit >= 2))
    return {true, WarpCheck::None};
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
