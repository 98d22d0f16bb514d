// src/io/gmsh_msh_model.hpp (private to io) — our mesh as Gmsh sees it: Lagrange nodes,
// elementary entities, physical groups and the element and line lists of an MSH file.
// The rules (which edge is a line element, which group and entity it belongs to, tags and
// names) are stated in include/certmesh/io/gmsh_msh.hpp; this is their one implementation,
// shared by the 4.1 and 2.2 printers (gmsh_msh_write.cpp).
#pragma once

#include "certmesh/model/mesh.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace certmesh::io::msh {

// Gmsh element types, index = order (GmshDefines.h: MSH_TRI_3, _6, _10, _15, _21, _28 and
// MSH_LIN_2, _3, _4, _5, _6, _7).
inline constexpr int kTriangleTypes[] = {0, 2, 9, 21, 23, 25, 42};
inline constexpr int kLineTypes[] = {0, 1, 8, 26, 27, 28, 62};

// What lies on each side of a mesh edge on an input curve.
enum class EdgeKind { Boundary, Interface, Embedded };  // 1 element; 2 regions; 1 region twice
const char* to_string(EdgeKind k);                       // "boundary", "interface", "embedded"

struct PhysicalGroup {
  int dim = 1;  // 1 curve groups, 2 region groups
  int tag = 0;
  std::string name;
};

struct CurveEntity {
  int tag = 0;
  EdgeKind kind = EdgeKind::Boundary;
  std::vector<std::size_t> curves;  // input curves (sorted) whose edges these are
  std::vector<int> physical_tags;   // one per curve, same order
  std::vector<std::size_t> lines;   // indices into Model::lines
};

struct SurfaceEntity {
  int tag = 0;
  int region = 0;
  int physical_tag = 0;
  std::vector<std::size_t> triangles;  // indices into Mesh::triangles
  std::vector<int> bounding_curves;    // signed curve entity tags, sorted by tag
};

struct NodeBlock {
  int dim = 0, tag = 0;
  std::size_t begin = 0, end = 0;  // node range (output numbering, 0-based)
};

struct Model {
  int order = 1;
  std::vector<Point2> nodes;                           // output numbering (0-based)
  std::vector<NodeBlock> node_blocks;                  // contiguous, curves then surfaces
  std::vector<std::vector<std::size_t>> triangle_nodes;  // per triangle, Gmsh node order
  std::vector<std::vector<std::size_t>> lines;         // per line element, Gmsh line order
  std::vector<std::size_t> line_entity;                // index into curves
  std::vector<CurveEntity> curves;                     // by (lowest curve, kind, curves)
  std::vector<SurfaceEntity> surfaces;                 // by region id
  std::vector<PhysicalGroup> groups;                   // sorted by (dim, tag)
};

// InputError when the order is outside 1..6 or curve_edges refer to missing triangles.
Model build_model(const Mesh& mesh);

}  // namespace certmesh::io::msh
