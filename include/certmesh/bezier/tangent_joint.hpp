// certmesh/bezier/tangent_joint.hpp — two curves leaving a joint in the same direction
// (a zero angle, allowed outside a bounded domain: paper Sec. 3.1).
//
// In the frame of the common tangent u at the joint J (X along u, Y to its left),
//
//        Y                            X(t) = dot(u, c(t) - J) = t x~(t),    x~(0) > 0
//        |     a  .-''                Y(t) = cross(u, c(t) - J) = t^2 y~(t)
//        |   .-''    .-- b            K = y~(0) / x~(0)^2: near J, Y = K X^2 + O(X^3)
//        J=========-'------> X  (u)
//
// a curve with larger K lies to the left of (counter-clockwise from) the other near J, and
// g(t) = Y / X^2 = y~(t) / x~(t)^2 tends to K: when the ranges of g over a[0, ha] and b[0, hb]
// are disjoint, the two pieces meet only at J (a common point would have equal g).
// Equal K (same second-order behaviour) is not decided here.
//
// A rational curve c = H / w (H = sum w_i p_i B_i, bezier/rational_curve.hpp) has
// X = X^ / w and Y = Y^ / w with X^, Y^ the same products on the homogeneous net
// (w_i (p_i - J)); so g = Y^ w / X^^2 = y^~ w / x^~^2, a quotient of polynomials again, and
// K = y^~(0) w(0) / x^~(0)^2. Weights left empty mean a polynomial curve (w = 1).
#pragma once

#include "certmesh/bezier/curve.hpp"

#include <optional>

namespace certmesh {

// K of c, which starts at c(0) in the direction of u (u parallel to c'(0), same sense);
// c regular at 0 (std::invalid_argument otherwise); weights one per pole, or empty.
Rational bending_at_start(const BezierCurve& c, const Point2& u, const std::vector<Rational>& weights = {});

// Parameters ha, hb (powers of 1/2, at most 1/4) such that a[0, ha] and b[0, hb] have only
// their common start point; a and b start at the same point in the same direction. nullopt
// when their K are equal or no such h >= 2^-max_depth is found.
struct TangentSeparation {
  Rational ha, hb;
};
std::optional<TangentSeparation> separate_at_tangent_start(const BezierCurve& a, const BezierCurve& b,
                                                           const std::vector<Rational>& a_weights = {},
                                                           const std::vector<Rational>& b_weights = {},
                                                           int max_depth = 48);

}  // namespace certmesh
