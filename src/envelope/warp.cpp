#include "certmesh/envelope/warp.hpp"

#include "certmesh/bezier/barycentric_extension.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/envelope/warp_quality.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/predicates.hpp"
#include "certmesh/quality/certified_tests.hpp"

namespace certmesh::envelope {

EnvelopeTriangle curve_envelope(const BezierCurve& c, Side side, const Point2& apex) {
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
    t.warp = from_edges(c, BezierCurve({pn, apex}), BezierCurve({apex, p0}));
  } else {
    t.domain = {pn, p0, apex};
    t.warp = from_edges(reversed(c), BezierCurve({p0, apex}), BezierCurve({apex, pn}));
  }
  return t;
}

WarpCheck check_warp(const EnvelopeTriangle& t, const QualityParams& params, const Rational& mu_g) {
  const SubdivisionLimits limits{params.quality_depth, SubdivisionLimits{}.max_subnets};
  // The scaled Jacobian does not depend on the domain (an affine change of the domain
  // scales det J by a constant), so quality/'s reference map serves (2d) directly.
  if (scaled_jacobian_at_least(t.warp, params.rho, limits).answer != Certainty::Holds)
    return {false, WarpCheck::ScaledJacobian};
  if (warp_mips_at_most(t.warp, t.domain, mu_g, params.quality_depth) != Certainty::Holds)
    return {false, WarpCheck::Mips};
  return {true, WarpCheck::None};
}

}  // namespace certmesh::envelope
