// certmesh/io/vtk_vtu.hpp — VTK XML UnstructuredGrid (.vtu, ASCII) for ParaView.
//
// Two cell kinds, one order per file:
//  - Lagrange (default, `certmesh mesh`): VTK_LAGRANGE_TRIANGLE (69), the equispaced nodes
//    (io/lagrange_triangle.hpp), each distinct position once; meshio and ParaView read these
//    cells as they are.
//  - Bezier (`certmesh mesh --vtk-bezier`): VTK_BEZIER_TRIANGLE (76). The points are our
//    Bernstein control points (the poles), with point data "RationalWeights" (the
//    binary64 nearest to each point's Mesh::point_weights entry; all 1 for a polynomial
//    mesh) and cell data "HigherOrderDegrees" (n, n, n), which VTK needs to know the
//    degree. VTK finds both as attributes of the point/cell data (vtkDataSetAttributes
//    RATIONALWEIGHTS / HIGHERORDERDEGREES, named in the PointData/CellData tags);
//    vtkBezierTriangle::SetRationalWeightsFromPointData takes the weights from there and
//    evaluates sum w p B / sum w B with them, i.e. the rational triangle
//    of bezier/rational_triangle.hpp, up to the rounding of poles and weights.
//  - Lagrange cells of a rational mesh: nodes are the exact rational map's values at the
//    equispaced points, rounded (io/lagrange_triangle.hpp): they interpolate the exact
//    geometry, as the MSH nodes do.
// Coordinates (and the Float64 cell data) are the binary64 nearest to the exact value,
// printed as its shortest round-trip decimal (exact/binary64.hpp).
// Both use VTK's higher-order triangle point order, which for triangles is the Gmsh order
// (corners, edge nodes edge by edge, interior recursively): VTK's vtkHigherOrderTriangle
// ::BarycentricIndex gives point p the exponents (a, b, c) of (r, s, 1-r-s), i.e. our
// multi-index (i, j, k) = (c, a, b); see io/lagrange_triangle.hpp for the sources.
// Order 1 cells are written with the same types (VTK accepts degree-1 higher-order cells).
//
// Cell data: "tag" (0 corner, 1 curve, 2 free), "region", "sj_lower", "mips_upper" (the
// certified bounds; where none is certified, sj_lower is -1, which is vacuously true, and
// mips_upper is -1, which no MIPS value can be, MIPS >= 2 against the equilateral triangle).
// Output is deterministic.
#pragma once

#include "certmesh/model/mesh.hpp"

#include <iosfwd>
#include <string>

namespace certmesh::io {

enum class VtkCellKind { Bezier, Lagrange };

inline constexpr int kVtkLagrangeTriangle = 69;
inline constexpr int kVtkBezierTriangle = 76;

void write_vtu(std::ostream& out, const Mesh& mesh, VtkCellKind kind = VtkCellKind::Lagrange);
// Atomic (io/atomic_file.hpp); "-" is stdout.
void write_vtu_file(const std::string& path, const Mesh& mesh,
                    VtkCellKind kind = VtkCellKind::Lagrange);

}  // namespace certmesh::io
