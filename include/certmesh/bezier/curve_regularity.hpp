// certmesh/bezier/curve_regularity.hpp — certify that a Bézier curve is regular, i.e. its
// derivative never vanishes on [0, 1] (input assumption of paper Sec. 3.1).
//
// Certificate: c'(t) = sum_i B_i(t) h_i with h_i the hodograph's Bernstein coefficients
// (non-negative weights summing to 1). If all h_i lie in one open half plane (their
// direction cone is < 180°, direction_cone.hpp), c'(t) != 0 on the whole interval.
// Otherwise the hodograph is halved at 1/2 and each half is tested again; the end
// coefficients of every piece are exact derivative values, so a zero there is an exact
// witness of failure. Converges for every regular curve. When max_depth is reached
// first (a derivative vanishing at a non-dyadic parameter, or a nearly singular curve),
// the answer is decided exactly instead: c'(t) = 0 iff t is a common root of x'(t) and
// y'(t), i.e. a root of gcd(x', y') (polynomial.hpp: Euclid, then a Sturm count on
// [0, 1]). So the result is always Holds or Fails.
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
  // Holds: [0, 1]. Fails: c' vanishes at t0 when t0 == t1 (exact), else somewhere in
  // [t0, t1] (an irrational root bracketed to width <= 2^-max_depth, first root).
  Rational t0{0};
  Rational t1{1};
};

// Needs >= 2 poles (InputError). A constant curve Fails at t = 0. max_depth bounds the
// subdivision fast path and the width of a root bracket.
RegularityResult regularity(const BezierCurve& c, int max_depth = 16);

}  // namespace certmesh
