#include "certmesh/envelope/warp.hpp"

#include "certmesh/bezier/barycentric_extension.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/predicates.hpp"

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

}  // namespace certmesh::envelope
