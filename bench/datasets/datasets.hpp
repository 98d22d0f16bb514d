// bench/datasets/datasets.hpp — random curve inputs like the four datasets of the paper's
// Sec. 6 (from Mandad and Campen 2020, "Bézier Guarding"), valid by construction.
//
//   A  C0 domains: star-shaped loops of straight, quadratic and cubic curves with random
//      corners, some of them sharp (spikes); from about 24 curves on, an outer loop around a
//      grid of hole loops.
//   B  C1 domains: the same layout, every loop a closed C1 cubic spline (exactly C1).
//   C  isolated curves: open curves of degree 1-4, one per cell of a jittered grid, meshed in
//      the padded box (no loop).
//   D  curve networks: per cell a wheel (a loop with spokes from its centre: corners of
//      degree 3 and more), an island loop in one wedge, sometimes a chord inside the island
//      (a nested face) and a dangling curve.
//
// Valid by construction means: every instance passed domain::prepare_domain (Sec. 3.1:
// regular curves meeting only at end points, no zero angle inside the domain) on exactly
// the coordinates that are written. Each piece is checked alone (with its neighbours) and
// redrawn on failure, then the whole instance once more. For D the geometric check uses
// all_faces (every face inside a loop is domain), because the default nesting rule refuses
// curves inside holes (the chord inside an island); whether the default rule accepts the
// instance is recorded in Instance::default_rule_refusal, never hidden by a redraw.
#pragma once

#include "shapes.hpp"

#include "certmesh/model/curve_input.hpp"

#include <cstdint>
#include <string>

namespace certmesh::datasets {

enum class Kind { A, B, C, D };

struct Instance {
  CurveInput input;
  int redraws = 0;                   // pieces redrawn because the check refused them
  std::string default_rule_refusal;  // D: the message of prepare_domain with default options
};

// About `curves` curves (at least 3; the last piece takes what remains). The same
// (kind, curves, seed, grid) gives the same instance.
Instance make_instance(Kind kind, int curves, std::uint64_t seed, const Grid& grid);

// The largest |coordinate| an instance of this size can have (for the 17-digit grid).
Rational coordinate_bound(Kind kind, int curves);

// prepare_domain's InputError message, or empty when the curves are a valid input.
std::string domain_refusal(const std::vector<BezierCurve>& curves, bool all_faces);

}  // namespace certmesh::datasets
