// certmesh/io/gmsh_msh.hpp — Gmsh MSH files (ASCII 4.1, and 2.2 on request): writing our
// meshes as Lagrange triangles and reading anyone's triangle meshes back exactly.
//
// Writing: each element of order n = 1..6 becomes a Lagrange triangle, Gmsh
// element type 2, 9, 21, 23, 25, 42 for n = 1..6, whose nodes are the values of the
// Bézier map at the equispaced points (io/lagrange_triangle.hpp gives the order and the
// sources it was looked up in). Bézier control points are never written as nodes: Gmsh
// would interpolate them and draw another geometry. Nodes are shared by exact position
// (each distinct point once) and printed as correctly rounded 17-digit decimals
// (to_decimal). Element edges on input curves (Mesh::curve_edges) become order-n line
// elements (types 1, 8, 26, 27, 28, 62) through the same node ids.
// Entities and physical groups:
//   surface entity s+1  <->  the s-th distinct region id (sorted),  physical 2D group
//                            of the same tag, named "region R";
//   curve entity c+1    <->  input curve c (index in the input array), physical 1D
//                            group c+1, named "curve c".
// One element order per file (Gmsh's quality plugin refuses mixed orders).
//
// Reading: MSH 2.2 or 4.1 ASCII (binary files are refused). Triangles of types 2, 9, 21,
// 23, 25, 42 are kept (one order per file), other elements (points, lines) are skipped,
// other surface types are an error. Coordinates are parsed exactly as decimals and each
// element is converted exactly to Bernstein form; z must be 0. The element's region is its
// first physical tag (2.2) / the physical tag of its entity (4.1), else its entity tag.
// Errors are InputError "FILE:LINE: ...".
#pragma once

#include "certmesh/model/mesh.hpp"

#include <iosfwd>
#include <string>
#include <string_view>

namespace certmesh::io {

struct MshWriteOptions {
  int version = 4;  // 4 (writes 4.1) or 2 (writes 2.2)
  int digits = 17;  // significant digits of node coordinates
};

// Gmsh element type of a Lagrange triangle / line of order n (1..6).
int gmsh_triangle_type(int order);
int gmsh_line_type(int order);

void write_msh(std::ostream& out, const Mesh& mesh, const MshWriteOptions& options = {});
// Atomic (io/atomic_file.hpp); "-" is stdout.
void write_msh_file(const std::string& path, const Mesh& mesh, const MshWriteOptions& options = {});

Mesh parse_msh(std::string_view text, const std::string& source_name);
Mesh read_msh(const std::string& path);

}  // namespace certmesh::io
