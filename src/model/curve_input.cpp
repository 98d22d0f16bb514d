// model/curve_input.hpp: the rational curves' accessors and the pipeline's refusal of them.
#include "certmesh/model/curve_input.hpp"

#include "certmesh/exact/error.hpp"

#include <algorithm>

namespace certmesh {

RationalBezierCurve InputCurve::rational() const {
  if (!is_rational()) return with_unit_weights(curve);
  return RationalBezierCurve(curve.poles, weights);
}

int default_order(const CurveInput& input) {
  int order = 1;
  for (const InputCurve& c : input.curves) order = std::max(order, c.curve.degree() + (c.is_rational() ? 1 : 0));
  return order;
}

void require_polynomial_curves(const CurveInput& input) {
  for (std::size_t i = 0; i < input.curves.size(); ++i) {
    if (!input.curves[i].is_rational()) continue;
    ErrorSite site = file_site(input.source_name, static_cast<std::size_t>(input.curves[i].source_line));
    site.curves = {i};
    throw InputError(input.source_name + ": curve " + std::to_string(i) + " (curve_id " +
                         std::to_string(input.curves[i].id) +
                         ") is a rational Bézier curve: not supported yet here (the curve is read exactly; "
                         "`--repair-handles` and `verify` of an MSH file refuse rational curves, `mesh`, `render` and "
                         "`verify` of an exact mesh JSON take them); SVG circles, ellipses and arcs can be approximated by "
                         "cubic Béziers with --arcs-to-cubics",
                     std::move(site));
  }
}

}  // namespace certmesh
