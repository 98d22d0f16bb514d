// certmesh/bezier/curve_shape.hpp — control width and control angle of a Bézier curve
// (paper Sec. 3.1, Defs. 3.1 and 3.2), exact.
//
//        p_1                 p_{n-1}
//         \  a0         a1  /          a0 = angle(p_1 - p_0, p_n - p_0)
//          \.___________./             a1 = angle(p_{n-1} - p_n, p_0 - p_n)
//         p_0   base     p_n           control angle = max(a0, a1), in [0°, 180°]
//                                      width w = |p_n - p_0|  (we give w^2: rational)
//
// End tangents: when p_1 == p_0 (or p_{n-1} == p_n) the curve's tangent at that end is
// the first control point different from the end point (the lowest non-vanishing
// derivative points there), so that one is used. Angles are exact directions
// (geom/angle.hpp, RationalAngle), never computed numbers.
// Closed curves (p_n == p_0) have no base line: control_angle and control_angle_at_most
// throw InputError; width_squared is 0 for them.
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/geom/angle.hpp"

namespace certmesh {

// |p_n - p_0|^2 (Def. 3.2 squared). Needs >= 2 poles.
Rational width_squared(const BezierCurve& c);

// Tangent direction at c(0): first nonzero p_k - p_0 (k >= 1). InputError if constant.
Point2 start_tangent(const BezierCurve& c);
// Direction into the curve at c(1): first nonzero p_{n-k} - p_n. InputError if constant.
Point2 end_tangent(const BezierCurve& c);

// Unsigned end angles with the base line, a0 at p_0 and a1 at p_n (see diagram).
RationalAngle start_angle(const BezierCurve& c);
RationalAngle end_angle(const BezierCurve& c);

// The control angle max(a0, a1) of Def. 3.1 as an exact direction.
RationalAngle control_angle(const BezierCurve& c);

// control angle <= atan(tan_theta); tan_theta >= 0 (InputError otherwise).
bool control_angle_at_most(const BezierCurve& c, const Rational& tan_theta);

// The integral of x dy along c, exact (a product of Bernstein polynomials integrates in
// closed form). Summed over a closed chain of curves it is the signed area enclosed by
// the chain (Green's theorem): positive when the chain runs counter-clockwise.
Rational x_dy_integral(const BezierCurve& c);

}  // namespace certmesh
