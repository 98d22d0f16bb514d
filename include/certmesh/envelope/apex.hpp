// certmesh/envelope/apex.hpp — the apex point of a curve envelope triangle (paper
// Construction 4.1, Fig. 6; numerics Sec. 4.3).
//
//            o  (apex, Side::Left: left of the directed base line p0 -> pn)
//           / \          at p0: take the end tangent p1 - p0 if it points into the side
//          /   \                (left of the base line), else the base line pn - p0;
//         /     \               rotate it by phi further into the side (CCW for Left).
//       p0 ~~~~~ pn      at pn: the same with pn-1 - pn and p0 - pn, rotated by phi the
//        curve c                other way (CW for Left). apex = intersection of the two lines.
//
// Rotation by phi with t = tan(phi) rational is exact: (dx - t dy, t dx + dy) is d rotated
// CCW by phi (scaled by 1/cos phi), (dx + t dy, -t dx + dy) CW. The intersection is then
// rounded to a dyadic grid (grid_exponent_for(|pn - p0|^2, rounding_k): moved by at most
// 2^-k |pn - p0|, bounded bit growth) and the properties are re-checked exactly on the
// rounded point. To leave rounding room the construction rotates by phi' slightly larger
// than phi, tan phi' = tan phi * (1 + 2^-8) (about 0.09 degrees more for the default phi,
// far more than the <= 2^-20 |pn - p0| move of rounding), while validation uses phi itself.
// End tangents are the first/last NONZERO control vectors (bezier/curve_shape.hpp).
//
// Validity (Construction 4.1), all exact with RationalAngle (geom/angle.hpp):
//   angle(pn - o, p0 - o), angle(o - p0, p1 - p0), angle(pn-1 - pn, o - pn) in [phi, 180 - 2 phi],
//   o strictly on the side, and the tangents strictly outside the straight edges
//   (p1 - p0 clockwise of o - p0 for Left, etc.: the curved triangle is not folded).
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/envelope/params.hpp"
#include "certmesh/geom/point.hpp"

#include <optional>

namespace certmesh::envelope {

enum class Side { Left, Right };

inline Side opposite(Side s) { return s == Side::Left ? Side::Right : Side::Left; }

// The exact line intersection of the construction, rotating by atan(tan_rotation), no
// rounding and no validation; nullopt when the two lines are parallel or meet behind p0
// or pn, and for a closed curve (p0 == pn). InputError for a constant curve.
std::optional<Point2> apex_candidate(const BezierCurve& c, Side side, const Rational& tan_rotation);

// Exact validity check of a candidate apex o for curve c on `side` (see header), with
// the angle bound phi = atan(tan_phi).
bool apex_is_valid(const BezierCurve& c, Side side, const Point2& o, const Rational& tan_phi);

// The rounded, validated apex; nullopt when there is none (condition (2a): bisect c).
// Returns nullopt for a closed curve (p0 == pn).
std::optional<Point2> apex(const BezierCurve& c, Side side, const QualityParams& params);

}  // namespace certmesh::envelope
