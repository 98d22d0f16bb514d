// certmesh/bezier/rational_triangle.hpp — rational Bézier triangles of any degree, exact:
//
//   F(u) = X(u) / w(u),  X = sum w_ijk p_ijk B^n_ijk(u),  w = sum w_ijk B^n_ijk(u),
//
// stored as a point net (poles p_ijk) plus a weight net of the same degree, every weight > 0
// (net order, corners and barycentrics as in bezier/triangle.hpp and triangle_ops.hpp). All
// operations act on the homogeneous net (w p, w) (bezier/homogeneous.hpp) with the polynomial
// templates of triangle_ops.hpp / triangle_subdivision.hpp, then project. A polynomial
// triangle is the rational one with all weights 1. Edges are rational Bézier curves
// (rational_curve.hpp), so an element edge can reproduce a circular arc exactly.
//
// Jacobian and quality quotients: bezier/rational_jacobian.hpp. This project's extension of
// paper Sec. 3.2 (README "Rational curves").
#pragma once

#include "certmesh/bezier/homogeneous.hpp"
#include "certmesh/bezier/rational_curve.hpp"
#include "certmesh/bezier/triangle_ops.hpp"

#include <array>
#include <string>

namespace certmesh {

struct RationalBezierTriangle {
  BezierTriangle poles;                 // degree n
  BernsteinTriangle<Rational> weights;  // degree n, each > 0

  int degree() const { return poles.degree; }
};

// InputError naming `what` unless both nets are well formed, of one degree, weights > 0.
void require_rational_triangle(const RationalBezierTriangle& t, const std::string& what);

BernsteinTriangle<HomogeneousPoint> homogeneous_net(const RationalBezierTriangle& t);
RationalBezierTriangle from_homogeneous(const BernsteinTriangle<HomogeneousPoint>& h);

// F(u) exactly (w(u) != 0, always inside the domain); InputError otherwise.
Point2 evaluate(const RationalBezierTriangle& t, const Bary& u);

// The same map over the degree-`degree` basis (>= current degree).
RationalBezierTriangle elevate_to(const RationalBezierTriangle& t, int degree);

// The map over the sub-triangle with barycentric corners (a, b, c) inside the domain
// (homogeneous blossom, triangle_subdivision.hpp's subtriangle).
RationalBezierTriangle subtriangle(const RationalBezierTriangle& t, const std::array<Bary, 3>& corners);

// Local edge l (v_l -> v_(l+1)) as a rational Bézier curve.
RationalBezierCurve edge_curve(const RationalBezierTriangle& t, int l);

// The same map with every weight times the smallest positive integer that makes the
// homogeneous points (w p, w) integers. Quotients of homogeneous degree 0 (det J = D / w^3,
// MIPS = Qn / (w D)) do not change; their nets are then products of short integers.
RationalBezierTriangle with_integer_homogeneous_net(const RationalBezierTriangle& t);

// The homogeneous net of with_integer_homogeneous_net(t) itself, as integer x, y and w nets:
// t's homogeneous net (w p, w) times `scale`, the least common multiple of its denominators
// (InputError as require_rational_triangle).
using HomogeneousIntegers = std::array<BernsteinTriangle<Integer>, 3>;
struct IntegerHomogeneousNet {
  HomogeneousIntegers components;  // x, y, w
  Integer scale;
};
IntegerHomogeneousNet integer_homogeneous_net(const RationalBezierTriangle& t);

// The straight triangle a, b, c with corner weights wa, wb, wc > 0 (a projective map: edges
// straight, each the rational segment of its end weights) over the degree-n basis.
RationalBezierTriangle projective_triangle(const std::array<Point2, 3>& corners, const std::array<Rational, 3>& weights,
                                           int n);

// A polynomial triangle as the rational one with all weights 1.
RationalBezierTriangle with_unit_weights(const BezierTriangle& t);

}  // namespace certmesh
