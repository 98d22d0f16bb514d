// certmesh/bezier/curve_ray.hpp — exact crossings of a ray with a Bézier curve, for
// point-in-loop decisions (pipeline/domain_sides.hpp: which side of a curve is the domain).
//
//        p ------------------------>  dir          crossings are the roots t in [0, 1] of
//                 \        /                          f(t) = cross(dir, c(t) - p)
//                  \  c   /                        where s(t) = dot(dir, c(t) - p) > 0
//
// Only transversal crossings in the open curve are answered: a ray that passes through an
// end point of c, touches c (a multiple root of f) or runs along c is "degenerate" and the
// caller picks another ray; there are finitely many such directions from p.
#pragma once

#include "certmesh/bezier/curve.hpp"

#include <optional>

namespace certmesh {

// Number of crossings of the ray {p + s dir : s > 0} with c; nullopt when degenerate
// (including p on c). dir must be nonzero.
std::optional<int> ray_crossings(const Point2& p, const Point2& dir, const BezierCurve& c);

// p lies on c: x(t) - p.x and y(t) - p.y have a common root in [0, 1] (exact, gcd + Sturm).
bool point_on_curve(const Point2& p, const BezierCurve& c);

}  // namespace certmesh
