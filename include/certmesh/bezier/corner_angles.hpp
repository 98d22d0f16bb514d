// certmesh/bezier/corner_angles.hpp — the interior angles of a curved Bézier triangle at its
// corners, exactly (paper Appendix E: the angle a warp leaves at a corner).
//
// The angle of a curved triangle at a corner is the angle between its two edge curves there,
// i.e. between their tangents, which are differences of control points (a Bézier edge
// leaves its end point along its first control leg):
//
//            v2 = (0,0,n)
//             |  `.                at v0:  a = p(n-1,1,0) - p(n,0,0)   (towards v1)
//     p(n-1,0,1)   `.                      b = p(n-1,0,1) - p(n,0,0)   (towards v2)
//             b      `.            at v1:  a = p(0,n-1,1) - p(0,n,0)   (towards v2)
//             |        `.                  b = p(1,n-1,0) - p(0,n,0)   (towards v0)
//            v0 --a-- p(n-1,1,0) .. v1     at v2:  a = p(1,0,n-1) - p(0,0,n), b = p(0,1,n-1) - p(0,0,n)
//
// det J at a corner is n^2 cross(a, b) (bezier/jacobian.hpp), so a valid element has
// cross(a, b) > 0 at every corner and its interior angle there is in (0°, 180°), given
// exactly by cot = dot(a, b) / cross(a, b) (cot falls strictly as the angle grows; a curved
// triangle's angles need not sum to 180°, all three may be obtuse). The smallest corner angle
// has the largest cotangent. For order 1 these are the angles of the straight triangle.
#pragma once

#include "certmesh/bezier/triangle.hpp"
#include "certmesh/exact/number.hpp"

#include <array>
#include <optional>

namespace certmesh {

// cot of the interior angle at corners v0, v1, v2; nullopt at a corner where cross(a, b) <= 0
// (a zero tangent, a cusp or a fold: no interior angle in (0°, 180°)). Degree >= 1.
std::array<std::optional<Rational>, 3> corner_angle_cots(const BezierTriangle& t);

// cot of the smallest corner angle (the largest of the three); nullopt when some corner has
// none (see corner_angle_cots).
std::optional<Rational> smallest_corner_angle_cot(const BezierTriangle& t);
// The same for the straight triangle a, b, c at any degree (its legs are its edges / n).
std::optional<Rational> smallest_corner_angle_cot(const Point2& a, const Point2& b, const Point2& c);

}  // namespace certmesh
