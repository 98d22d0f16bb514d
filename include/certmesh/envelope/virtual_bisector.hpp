// certmesh/envelope/virtual_bisector.hpp — rational directions of the virtual bisecting
// curves that split wide corners (paper Sec. 4.2 "Obtuse Corners", Fig. 10).
//
//          u2                 For a sector swept CCW from u1 to u2 with angle theta in
//           \     w           [180 - 2 phi, 4 phi) (non-empty only for phi > 30 degrees),
//            \   /            w is a rational direction strictly inside, near the true
//             \ /  theta/2    bisector u1 |u2| + u2 |u1| (lengths replaced by rational
//              +------- u1    square-root bounds, refined until the halves pass), with
//                             both halves > phi and < 180 - 2 phi (checked exactly).
#pragma once

#include "certmesh/geom/point.hpp"
#include "certmesh/exact/number.hpp"

#include <optional>

namespace certmesh::envelope {

// A direction w (any rational length) with both CCW angles u1 -> w and w -> u2 in
// (phi, 180 - 2 phi); nullopt when no such split exists (theta outside (2 phi, 360 - 4 phi)).
// Works for any CCW angle theta in (0, 360); std::invalid_argument for zero vectors.
std::optional<Point2> virtual_bisector(const Point2& u1, const Point2& u2, const Rational& tan_phi);

}  // namespace certmesh::envelope
