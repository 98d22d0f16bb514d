// certmesh/cdt/regions.hpp — domain regions of a constrained triangulation.
//
// Paper Sec. 5.2 step 3 (mesh the domain only) and FORMATS.md `region`: the triangles are
// grouped into components by flood fill across unconstrained edges (constrained edges are the
// input curves/segments: boundaries, holes, interfaces). The component touching the box is the
// exterior. Which other components are holes:
//
//    +--box------------------------+   depth = fewest constrained edges crossed from the box
//    |  exterior (depth 0)         |   HoleRule::Parity: odd depth = domain, even = hole
//    |   +--outer loop---------+   |     (nested loops alternate: domain, hole, island, ...)
//    |   |  domain (1)         |   |   HoleRule::SeedsOnly (Triangle's rule): every
//    |   |   +--hole loop--+   |   |     non-exterior component is domain
//    |   |   |  hole (2)   |   |   |   In both rules a component containing a hole seed
//    |   |   |  +island-+  |   |   |   point is a hole.
//    |   |   |  |  (3)  |  |   |   |
//
// Domain components get region ids 0, 1, ... in the order of their smallest triangle id
// (deterministic); exterior and holes get -1. An interface curve inside the domain separates
// two regions of equal depth.
#pragma once

#include "certmesh/cdt/triangulation.hpp"

#include <span>
#include <vector>

namespace certmesh::cdt {

enum class HoleRule { Parity, SeedsOnly };

struct RegionLabels {
  std::vector<int> region_of_triangle;  // by TriangleId value; -1 = exterior, hole, dead slot
  int region_count = 0;
  bool in_domain(TriangleId t) const {
    return t.value < region_of_triangle.size() && region_of_triangle[t.value] >= 0;
  }
};

RegionLabels classify_regions(const Triangulation& t, std::span<const Point2> hole_seeds = {},
                              HoleRule rule = HoleRule::Parity);

// Writes the labels into the triangles' region tags (-1 outside the domain), so that later
// refinement keeps them on the new triangles.
void apply_region_tags(Triangulation& t, const RegionLabels& labels);

}  // namespace certmesh::cdt
