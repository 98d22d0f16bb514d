// certmesh/geom/bounding_box.hpp — exact axis-aligned bounding boxes, and the candidate
// pairs of many boxes that may overlap (a hierarchy of uniform grids).
//
// Boxes are closed: boxes that touch at a point are not disjoint.
// overlapping_pairs: a box lives at the level whose cell side (a power of two) is the
// first >= its size, so it touches at most 2 x 2 cells there, and looks for partners at its
// own and all coarser levels (a finer partner finds it from its side). A sweep along one
// axis degenerates on long parallel boundaries (nested squares); the grids do not.
//
//    level k+1: |       |       |      a box of size s in (2^(k-1), 2^k] sits at level k;
//    level k:   |   |   |   |   |      cells are [i 2^k, (i+1) 2^k) in units of the finest
#pragma once

#include "certmesh/geom/point.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace certmesh {

struct BoundingBox {
  Point2 lo;  // (min x, min y)
  Point2 hi;  // (max x, max y)
};

// Needs a non-empty point list (InputError otherwise).
BoundingBox bounding_box(const std::vector<Point2>& points);
// No common point (closed boxes).
bool boxes_disjoint(const BoundingBox& a, const BoundingBox& b);
// The box grown by d on every side.
BoundingBox grown(const BoundingBox& b, const Rational& d);
// The squared distance between the closed boxes (0 when they meet): a lower bound on the
// squared distance of anything inside them.
Rational squared_distance(const BoundingBox& a, const BoundingBox& b);

// Every pair (i, j), i < j, of boxes that are not disjoint and not both `old` (pairs among
// old boxes were looked at before: incremental use), sorted, each once.
std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(const std::vector<BoundingBox>& boxes,
                                                                   const std::vector<bool>& old);

}  // namespace certmesh
