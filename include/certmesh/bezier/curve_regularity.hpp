// certmesh/bezier/curve_regularity.hpp — certify that a Bézier curve is regular, i.e. its
// derivative never vanishes on [0, 1] (input assumption of paper Sec. 3.1).
//
// Certificate: c'(t) = sum_i B_i(t) h_i with h_i the hodograph's Bernstein coefficients
// (non-negative weights summing to 1). If all h_i lie in one open half plane (their
// direction cone is < 180°, direction_cone.hpp), c'(t) != 0 on the whole interval.
// Otherwise the hodograph is halved at 1/2 and each half is tested again; the end
// coefficients of every piece are exact derivative values, so a zero there is an exact
// witness of failure. Converges for every regular curve; a derivative vanishing at a
// non-dyadic parameter ends Undecided at the depth limit (with the interval).
//
//   hodograph:   h_0      h_1      h_2          h_0 = c'(0), h_{n-1} = c'(1)
//   pieces:      [0, 1/2] [1/2, 1] -> [0, 1/4] ... (dyadic parameters, exact)
//
// Collinear poles that backtrack (0, 2, 1, 3 on a line) have opposite h_i and are
// handled like any other case: subdivision decides.
#pragma once

#include "certmesh/bezier/certainty.hpp"
#include "certmesh/bezier/curve.hpp"

namespace certmesh {

struct RegularityResult {
  Certainty status = Certainty::Undecided;
  // Holds: [0, 1]. Fails: t0 == t1, a parameter with c'(t0) = 0 exactly.
  // Undecided: the first parameter interval left unresolved at the depth limit.
  Rational t0{0};
  Rational t1{1};
};

// Needs >= 2 poles (InputError). A constant curve Fails at t = 0.
RegularityResult regularity(const BezierCurve& c, int max_depth = 16);

}  // namespace certmesh
