// certmesh/bezier/barycentric_extension.hpp — inner control points of a Bézier triangle
// from its outer ones (paper Construction 3.1, Fig. 4; Fig. 7 for the corner-average rule).
//
// Outer order (the 3n boundary control points, counter-clockwise, each edge without its
// end corner):
//     edge 0, v0 -> v1: (n-t, t, 0)    t = 0..n-1
//     edge 1, v1 -> v2: (0, n-t, t)    t = 0..n-1
//     edge 2, v2 -> v0: (t, 0, n-t)    t = 0..n-1
//
// Cotan weights. Each inner control point (i,j,k), i,j,k >= 1, is the affine combination
// of the outer ones whose weights are the discrete harmonic (cotan, Pinkall-Polthier 1993)
// coordinates of the grid point (i,j,k)/n of the equilateral degree-n control grid with
// respect to the boundary polygon of 3n grid points:
//     w_m = cot(angle at v_(m-1) in triangle x, v_(m-1), v_m)
//         + cot(angle at v_(m+1) in triangle x, v_m, v_(m+1)),   lambda_m = w_m / sum w,
// i.e. the cotangents of the two angles opposite the spoke x-v_m. Every cotangent in the
// equilateral grid is (rational) / sqrt3, so the lambdas are rational; they sum to 1 and
// reproduce affine maps (sum lambda_m v_m = x). Degree 3: the centre is -1/9 of each corner
// plus 2/9 of each edge point (DESIGN.md). The variant that divides by |x - v_m|^2 with
// the angles at v_m (Meyer et al. 2002) is Wachspress' and degenerates on straight
// edges (weights only on the corners): not the one meant.
//
// Paper Sec. 3.2, Construction 3.1; Def. 4.1 (warp maps) uses from_edges.
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/bezier/triangle.hpp"

#include <vector>

namespace certmesh {

// Multi-index (i, j, k) of outer position m (0 .. 3n-1) in the order above.
std::array<int, 3> outer_multi_index(int n, int m);

// Weights of inner point (i, j, k) over the 3n outer positions; n >= 3, i, j, k >= 1.
// Thread-safe cache per degree; the reference stays valid for the program's lifetime.
const std::vector<Rational>& cotan_weights(int n, int i, int j);

// Bézier triangle of degree n >= 1 with the given 3n outer control points (order above)
// and cotan inner points. InputError when outer.size() != 3n.
BezierTriangle barycentric_extension(int n, const std::vector<Point2>& outer);

// The same from three edge curves end to end (e0: v0 -> v1, e1: v1 -> v2, e2: v2 -> v0);
// InputError when consecutive edges do not share their end points exactly. Edges of lower
// degree (a straight edge given as degree 1) are elevated to the highest degree.
BezierTriangle from_edges(const BezierCurve& e0, const BezierCurve& e1, const BezierCurve& e2);

// The rule of Fig. 7 left, for comparison: inner p_ijk = (i v0 + j v1 + k v2) / n from the
// corners only (outer points as given).
BezierTriangle corner_average_extension(int n, const std::vector<Point2>& outer);

// The 3n outer control points of p in the order above.
std::vector<Point2> outer_control_points(const BezierTriangle& p);

}  // namespace certmesh
