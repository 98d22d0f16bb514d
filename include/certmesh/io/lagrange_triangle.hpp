// certmesh/io/lagrange_triangle.hpp — exact conversion between our Bézier triangles and the
// Lagrange (equispaced node) triangles of Gmsh and VTK, in their node order.
//
// Node order of a Lagrange triangle of order n (Gmsh and VTK agree):
//   1. the corners v0, v1, v2;
//   2. the n-1 inner nodes of each edge, edge by edge (v0->v1, v1->v2, v2->v0), each
//      in the direction of its edge;
//   3. the interior nodes, recursively as a triangle of order n-3 whose corners are the
//      interior nodes next to v0, v1, v2 (order 0: one centre node).
//
//   order 3 (Gmsh type 21, VTK 69 with 10 points):
//        2
//        | `.
//        7   6
//        |     `.
//        8   9   5
//        |         `.
//        0---3---4---1
//
// Sources (looked up, not guessed): Gmsh Numeric/pointsGenerators.cpp,
// gmshGenerateMonomialsTriangle: corners (0,0), (n,0), (0,n), then edges by
// MTriangle::edges_tri = {0,1},{1,2},{2,0} stepping from the first vertex, then the
// order n-3 monomials shifted by (1,1); Gmsh manual "node ordering": "the numbering for
// face ... internal nodes is recursive". VTK Common/DataModel/vtkHigherOrderTriangle.cxx,
// SetParametricCoords / BarycentricIndex: the same corners, edges and recursion
// (ord -= 3), with a centre point when the recursion ends at order 0.
// A Gmsh/VTK reference point (a/n, b/n) is our multi-index (i, j, k) = (n-a-b, a, b).
//
// Line elements (Gmsh types 1, 8, 26, 27, 28, 62): end points first, then the inner
// nodes from the first end point to the second (gmshGenerateMonomialsLine: 0, n, 1..n-1).
//
// Lagrange nodes are values of the Bézier map at the barycentric points (i/n, j/n, k/n);
// the inverse solves the exact Bernstein collocation system (its inverse computed once
// per order). Paper Sec. 3.2 (Bézier triangles). Nodes are computed as integer dot products
// over a common denominator of the net (one normalisation per node coordinate): writing
// large meshes is dominated by printing, not by this.
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/bezier/rational_triangle.hpp"
#include "certmesh/bezier/triangle.hpp"
#include "certmesh/model/mesh.hpp"

#include <array>
#include <vector>

namespace certmesh::io {

// Orders supported by the Gmsh element types we write and read.
inline constexpr int kMaxLagrangeOrder = 6;

// The multi-indices (i, j, k), i + j + k = n, in Gmsh/VTK node order (n >= 1).
std::vector<std::array<int, 3>> lagrange_node_order(int n);

// Curve parameters numerators t (node at t/n) in Gmsh line node order: 0, n, 1, ..., n-1.
std::vector<int> lagrange_line_order(int n);

// The equispaced nodes of a Bézier triangle, in Gmsh/VTK order.
std::vector<Point2> lagrange_nodes(const BezierTriangle& t);
// The same for a rational one: the exact values F = X / w at the same points (X and w
// collocated over the homogeneous net, then projected). Rational elements have no exact
// Lagrange form: a Lagrange triangle through these nodes interpolates the exact geometry
// (its nodes lie on it, e.g. on the circle of a circular edge), it does not reproduce it.
std::vector<Point2> lagrange_nodes(const RationalBezierTriangle& t);

// The Bézier triangle of order n through the given nodes (Gmsh/VTK order); exact.
// InputError when the node count does not match the order or the order is unsupported.
BezierTriangle bernstein_from_lagrange(int n, const std::vector<Point2>& nodes);

// The Bézier curve of order n through the nodes of a Gmsh line element (Gmsh line order:
// end points, then the inner nodes from the first end point on); exact. The curve runs
// from the first node to the second. InputError as above.
BezierCurve bernstein_from_lagrange_line(int n, const std::vector<Point2>& nodes);

// The Lagrange view of a whole mesh: distinct node positions (exact; first use order) and,
// per element, its node ids in Gmsh/VTK order. Shared edges share nodes because equal
// edge control points (and weights) give equal edge nodes. A rational mesh
// (Mesh::is_rational) gives every element the rational nodes above.
struct LagrangeMesh {
  std::vector<Point2> nodes;
  std::vector<std::vector<std::size_t>> elements;
};
LagrangeMesh lagrange_mesh(const Mesh& mesh);

}  // namespace certmesh::io
