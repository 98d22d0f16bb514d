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
//
// require_regular is the check of an input curve as given, before anything else looks at
// its tangents: a curve that goes out and back (poles symmetric, [[0,0],[1,0],[0,0]]) has
// c'(1/2) = 0, and the halves a closed curve is split into at t = 1/2 (Def. 3.2 needs a
// base line) would start with a zero derivative, where tangent orders and bendings at
// joints (tangent_joint.hpp) have no meaning.
#pragma once

#include "certmesh/bezier/certainty.hpp"
#include "certmesh/bezier/curve.hpp"
#include "certmesh/exact/error.hpp"

#include <string>
#include <vector>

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

// The same decision for any vector-valued Bernstein polynomial h (>= 1 coefficient) over
// [0, 1]: Holds when h(t) != 0 for every t in [0, 1]. regularity(c) is this for the
// hodograph; rational curves use it on the numerator of c'(t) (rational_curve.hpp).
RegularityResult nonvanishing(const std::vector<Point2>& h, int max_depth = 16);

// The failure message of require_regular for a result that does not hold; `p` is the
// curve point at r.t0. Shared with the rational curves' require_regular.
[[noreturn]] void throw_not_regular(const RegularityResult& r, const Point2& p, const std::string& what,
                                    ErrorSite site);

// InputError unless regularity(c, max_depth) Holds: "WHAT is not regular: its derivative
// vanishes at t = T, point (X, Y)" (or "could not be certified near t in [T0, T1]"), with
// `site` completed by that point. `what` names the curve, e.g. "in.json: curve 3 (curve_id 7)".
void require_regular(const BezierCurve& c, const std::string& what, ErrorSite site = {}, int max_depth = 20);

}  // namespace certmesh
