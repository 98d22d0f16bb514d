// certmesh/geom/angle.hpp — exact angles without computing any angle.
//
// DESIGN.md: angles are never computed. An angle in [0°, 180°] is held as a direction
// vector (c, s) with s >= 0, not both zero; the angle is atan2(s, c). Only the direction
// matters, so (c, s) and (2c, 2s) are the same angle (comparisons are scale-invariant).
//
//        s ^
//          |   . (c, s)           from tan(phi) = t:   (1, t)
//          |  /                   90°:                 (0, 1)
//          | / angle              180° - a:            (-c, s)
//   -------+------> c             a + b:               complex product (checked <= 180°)
//
// So phi, 2 phi, 3 phi, 180° - 2 phi, ... are exact whenever tan(phi) is rational.
// Corners at joints can exceed 180°: compare_ccw_angle handles the counter-clockwise
// angle from u to v in [0°, 360°) against an angle in [0°, 180°].
//
// Triangle angle test (Sec. 5.1 / step (3), DESIGN.md): for a CCW triangle with doubled
// area D and dot products d_a, d_b, d_c of the two edge vectors at each vertex, all angles
// are >= phi (0 < phi < 90°, t = tan phi) iff t * max(d_a, d_b, d_c) <= D.
//
// Default tan(phi) = 109/200: phi = 28.59°, just below the 28.6° of the paper (Sec. 5.1),
// so that the paper's angle guarantee (and mu_phi < 3.5, Appendix B) still holds for it.
#pragma once

#include "certmesh/exact/number.hpp"
#include "certmesh/geom/point.hpp"

#include <optional>

namespace certmesh {

inline const Rational kDefaultTanPhi{109, 200};

struct RationalAngle {
  Rational c;  // cosine direction
  Rational s;  // sine direction, >= 0
};

// The angle whose tangent is t >= 0 (std::invalid_argument for t < 0).
RationalAngle angle_from_tan(const Rational& t);
RationalAngle right_angle();
// 180° - a.
RationalAngle supplement(const RationalAngle& a);
// a + b; std::logic_error when the sum exceeds 180°.
RationalAngle add_angles(const RationalAngle& a, const RationalAngle& b);
// k * a for k >= 0 (k = 0 gives 0°); std::logic_error when the result exceeds 180°.
RationalAngle multiply_angle(const RationalAngle& a, int k);

// Unsigned angle in [0°, 180°] between nonzero vectors u and v: direction (u.v, |u x v|),
// as a positive multiple of it (integers over the common denominator of u and v).
// std::invalid_argument for a zero vector.
RationalAngle angle_between(const Point2& u, const Point2& v);

// -1, 0, +1 as angle a is smaller than, equal to, larger than angle b (exact).
int compare_angles(const RationalAngle& a, const RationalAngle& b);

bool angle_at_least(const Point2& u, const Point2& v, const RationalAngle& a);
bool angle_at_most(const Point2& u, const Point2& v, const RationalAngle& a);

// Compares the counter-clockwise angle from u to v, in [0°, 360°), with a in [0°, 180°].
int compare_ccw_angle(const Point2& u, const Point2& v, const RationalAngle& a);

// True iff triangle (a, b, c) is CCW (positive area) and all its angles are >= atan(t);
// false for CW and degenerate triangles. Requires t > 0 (std::invalid_argument).
bool triangle_all_angles_at_least(const Point2& a, const Point2& b, const Point2& c,
                                  const Rational& tan_phi);

// tan of the smallest angle of a CCW triangle, exactly: D / max(d_a, d_b, d_c) (the cross
// product of the two edge vectors at every vertex is the same D, and the smallest angle has
// the largest dot product, which is > 0). nullopt for CW and degenerate triangles.
std::optional<Rational> tan_of_smallest_angle(const Point2& a, const Point2& b, const Point2& c);

}  // namespace certmesh
