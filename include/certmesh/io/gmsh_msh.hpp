// certmesh/io/gmsh_msh.hpp — Gmsh MSH files (ASCII 4.1, and 2.2 on request): writing our
// meshes as Lagrange triangles and reading anyone's triangle meshes back exactly.
//
// Writing (src/io/gmsh_msh_model.cpp, gmsh_msh_write.cpp). Each element of order n = 1..6
// becomes a Lagrange triangle, Gmsh type 2, 9, 21, 23, 25, 42 for n = 1..6, whose nodes are
// the values of the Bézier map at the equispaced points (io/lagrange_triangle.hpp has the
// order and its sources). Control points are never written as nodes: Gmsh would
// interpolate them and draw another geometry. One element order per file. Rational
// elements (Mesh::is_rational): the nodes are the exact rational map F = X / w at those
// points, so the Lagrange triangles interpolate the exact geometry (README "Rational meshes
// in Gmsh MSH and VTU").
//  - Nodes: each distinct exact position once. Coordinates: the binary64 nearest to the
//    exact value (ties to even), printed as its shortest round-trip decimal
//    (exact/binary64.hpp), so every reader gets exactly that binary64.
//  - Triangles: element tag t + 1 for mesh triangle t.
//  - Line elements (types 1, 8, 26, 27, 28, 62): every mesh edge on an input curve
//    (Mesh::curve_edges) exactly once, also where two regions share it, its nodes in the
//    direction of the lowest-index input curve it lies on. Tags follow the triangles'.
//  - Edge kinds: "boundary" (one element has the edge), "interface" (two elements of
//    different regions), "embedded" (two elements of the same region: a feature curve
//    inside a region).
//  - Physical groups (tags unique across dimensions; C = 1 + the largest input curve index
//    in curve_edges, i.e. the number of input curves for meshes of `certmesh mesh`; K = the
//    number of distinct regions):
//      1D  tag c + 1     "curve c KIND"   the edges of input curve c, KIND its edge kind;
//      2D  tag C + 1 + s "region R"       the triangles of the s-th distinct region id R
//                                         (s = R for certmesh meshes, regions 0..K-1);
//      1D  tag C + K + j "curve c KIND"   j = 1, 2, ...: only for a curve whose edges are of
//                                         several kinds (adjacent polygons sharing part of a
//                                         side): its second and further kinds, in the order
//                                         boundary, interface, embedded, by curve.
//    So a solver selects e.g. every group whose name ends in " boundary" for Dirichlet
//    conditions, or "curve 7 interface" for an integral over that interface.
//  - Coinciding input curves (the same mesh edge listed in curve_edges for several curves):
//    one line element all the same. MSH 4.1: its curve entity carries the physical tags of
//    all those curves, so it is in each curve's group. MSH 2.2 gives an element a single
//    physical tag: it is in the group of the lowest-index curve only (listing it once per
//    group, as Gmsh writes 2.2, makes `gmsh -check` report duplicate elements).
//  - Elementary entities: a curve entity per (edge kind, set of input curves), a surface
//    entity per region. Entity tags equal the physical tags (so they too are unique across
//    dimensions: getfem 5.4 takes the entity tags of a 4.1 file as its region numbers);
//    only where coinciding curves make a second entity of the same lowest-curve group does
//    it get a fresh tag after all physical tags. 4.1 $Entities give exact bounding boxes
//    (rounded as the nodes) and, per surface, the signed boundary and interface curve
//    entities bordering it (+ where the line runs counter-clockwise around the surface);
//    embedded curves are not listed as bounding. No point entities. 4.1 nodes lie in
//    blocks per entity: a node belongs to the first curve entity using it, else to its
//    first surface.
//
// Reading (src/io/gmsh_msh_read.cpp): MSH 2.2 or 4.1 ASCII (binary files are refused).
// Triangles of types 2, 9, 21, 23, 25, 42 are kept (one order per file), line elements of
// types 1, 8, 26, 27, 28, 62 are returned separately (MshContents::lines), points and
// higher-order lines (63..66) are skipped, other surface types are an error. Coordinates
// are parsed exactly as decimals and each element is converted exactly to Bernstein form;
// z must be 0. The element's region is its first physical tag (2.2) / the physical tag
// of its entity (4.1), else its entity tag. Counts in section and block headers must
// match what follows (node tags one per line, coordinates one node per line, as Gmsh
// writes them). A file without triangles is refused. Errors are InputError "FILE:LINE: ...".
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/model/mesh.hpp"

#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace certmesh::io {

struct MshWriteOptions {
  int version = 4;  // 4 (writes 4.1) or 2 (writes 2.2)
};

// Gmsh element type of a Lagrange triangle / line of order n (1..6).
int gmsh_triangle_type(int order);
int gmsh_line_type(int order);

void write_msh(std::ostream& out, const Mesh& mesh, const MshWriteOptions& options = {});
// Atomic (io/atomic_file.hpp); "-" is stdout.
void write_msh_file(const std::string& path, const Mesh& mesh, const MshWriteOptions& options = {});

// A line element of an MSH file.
struct MshLineElement {
  long long tag = 0;        // element tag in the file
  std::size_t line = 0;     // line of the file where it is listed (first listing in 2.2)
  int entity = 0;           // elementary curve entity tag
  // Physical groups: 4.1: those of its entity; 2.2: its first tag, one per listing of the
  // same nodes (Gmsh lists an element once per group). Names from $PhysicalNames, "" when
  // the group has none; same length as physical_tags.
  std::vector<int> physical_tags;
  std::vector<std::string> physical_names;
  BezierCurve curve;        // exact Bernstein control points, from its first node to its second
};

struct MshContents {
  Mesh mesh;                          // the triangles (Bernstein form), regions
  std::vector<MshLineElement> lines;  // in file order
};

// The input curve that a physical group name of ours names: "curve C" or "curve C KIND"
// (KIND any word) gives C; any other name nothing.
std::optional<std::size_t> curve_of_group_name(const std::string& name);

MshContents parse_msh_contents(std::string_view text, const std::string& source_name);
Mesh parse_msh(std::string_view text, const std::string& source_name);  // .mesh of the above
Mesh read_msh(const std::string& path);

}  // namespace certmesh::io
