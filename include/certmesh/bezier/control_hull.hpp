// certmesh/bezier/control_hull.hpp — exact convex hulls of control points (bounding boxes:
// geom/bounding_box.hpp), and the separation tests that make curve intersection cheap to
// refute.
//
// A Bézier curve lies in the convex hull of its poles, hence in their bounding box.
// convex_hull: counter-clockwise vertices, collinear and repeated points dropped
// (Andrew's monotone chain on orient2d); 1 vertex for a single point, 2 for a segment.
//
//   lower chain left -> right, upper chain right -> left:   3 ----- 2
//                                                           |       |
//                                                           0 ----- 1
// Lives in bezier/ (only curve algorithms need it so far).
#pragma once

#include "certmesh/geom/bounding_box.hpp"
#include "certmesh/geom/point.hpp"

#include <vector>

namespace certmesh {

std::vector<Point2> convex_hull(std::vector<Point2> points);

// The closed convex polygons with these vertex lists (as returned by convex_hull) have no
// common point: some edge normal or (for segment hulls) edge direction separates their
// projections strictly.
bool hulls_disjoint(const std::vector<Point2>& hull_a, const std::vector<Point2>& hull_b);

}  // namespace certmesh
