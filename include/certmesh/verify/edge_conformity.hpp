// certmesh/verify/edge_conformity.hpp — whether the elements of a mesh fit together.
//
// Edges are keyed by their exact end points (not by node numbers, so that meshes from
// other writers, which may store a point twice, are judged by geometry). An edge used once
// is a boundary edge; used twice it is interior, and then the two elements must run it in
// opposite directions (both CCW, on either side) with identical control points, else
// there is a gap or an overlap; used more than twice it is non-manifold. In a rational
// mesh (Mesh::point_weights) the edge weights must be identical too: equal poles and equal
// weights, the simple sufficient form of "the same homogeneous curve up to scale and
// Möbius reparametrisation" (a reweighted edge is reported as mismatched).
#pragma once

#include "certmesh/model/mesh.hpp"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace certmesh::verify {

struct EdgeConformity {
  std::size_t interior = 0, boundary = 0;
  std::size_t mismatched = 0;      // shared end points, different control points
  std::size_t same_direction = 0;  // both elements on the same side: overlap or folded
  std::size_t non_manifold = 0;
  std::vector<std::string> problems;  // the first 20, in words
  std::vector<std::pair<std::size_t, int>> boundary_edges;  // (triangle, local edge), by end points

  bool conforming() const { return mismatched + same_direction + non_manifold == 0; }
};

EdgeConformity check_shared_edges(const Mesh& mesh);

}  // namespace certmesh::verify
