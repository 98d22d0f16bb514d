// certmesh/model/curve_input.hpp — the input: a list of Bézier curves (FORMATS.md).
//
// The curves as read, in file order (the index is what the output's curve_edges and
// messages refer to; `id` is the user's curve_id, or the index when none was given).
// Validation of the domain (regularity, intersections, joints) is domain/'s job.
//
// Rational curves (curve JSON "RationalBezier", exact SVG circles, ellipses and arcs) carry
// one positive weight per pole in `weights`; the curve is then
// sum w_i p_i B_i / sum w_i B_i (bezier/rational_curve.hpp). A curve whose weights are all
// equal is exactly the polynomial one and is stored with `weights` empty. The mesher handles
// them (README "Rational curves"); require_polynomial_curves is for the commands that do not.
//
// Contour groups say how a drawing fills (SVG paths, font glyphs): each curve belongs to
// one group; a filled group's closed contours bound the domain by its fill rule (the
// winding number of a point with respect to the group's oriented curves: nonzero, or odd
// for evenodd), and the domain is the union over filled groups; the curves of a group that
// is not filled (stroke only) are feature curves. Without groups (curve JSON) the domain
// follows the nesting rule of domain/domain_sides.hpp.
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/bezier/rational_curve.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace certmesh {

enum class FillRule { EvenOdd, NonZero };

const char* to_string(FillRule rule);  // "evenodd", "nonzero" (the SVG names)

struct ContourGroup {
  std::string name;                    // e.g. "path#logo (line 12)", for messages
  FillRule fill_rule = FillRule::NonZero;
  bool filled = true;                  // false: stroke only, its curves are feature curves
};

struct InputCurve {
  long long id = 0;        // curve_id from the file, else the index
  BezierCurve curve;
  int source_line = 0;     // 1-based line in the input file where the curve starts (0: unknown)
  std::size_t group = 0;   // index into CurveInput::groups (when there are groups)
  std::vector<Rational> weights{};  // empty: polynomial; else one per pole, all > 0, not all equal

  bool is_rational() const { return !weights.empty(); }
  RationalBezierCurve rational() const;  // the curve with its weights (1 when polynomial)
};

struct CurveInput {
  std::string source_name;  // file name, for messages
  std::vector<InputCurve> curves;
  std::vector<ContourGroup> groups;  // empty: no fill information (the nesting rule)
};

// The mesh order when none is asked for: the largest degree, a rational curve's counting
// one more (its envelope pieces are normalised to end weights 1 one degree up, README
// "Rational curves"); at least 1.
int default_order(const CurveInput& input);

// InputError (exit 2) naming the file and the first rational curve ("curve 3 (curve_id 7)")
// when `input` has one: for the commands that do not take rational curves yet (`render
// --curves`, `--repair-handles`, `verify` of an MSH file).
void require_polynomial_curves(const CurveInput& input);

}  // namespace certmesh
