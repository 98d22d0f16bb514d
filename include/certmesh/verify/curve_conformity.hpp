// certmesh/verify/curve_conformity.hpp — whether a mesh reproduces its input curves exactly.
//
// Every curve_edge (FORMATS.md) must have exactly the control points of its input curve
// restricted to [t0, t1] and elevated to the mesh order, and every input curve must be
// covered over all of [0, 1] by the curve_edges of its two sides together. Elements are
// CCW, so an edge with t0 < t1 has its element on the Left of the curve (side 0), else on
// the Right (side 1):
//
//        element (side 0)           Per side the parameter intervals must not overlap
//     c(t0) ------> c(t1)           (two elements on one side of a curve would overlap).
//        element (side 1)           A side may be covered only in part (a side that
//                                   borders the domain partly): `partial_sides` counts them.
// A (triangle, edge) pair appears once per input curve lying along it (coincident input
// curves each get their entry); the same pair twice for one curve is a duplicate, and a
// pair listed for some curves but not for a straight input curve (degree 1) that contains
// the edge is a missing entry (coincident sides of adjacent polygons, the case the mesher
// merges; curved input curves that coincide along a stretch are refused by the mesher and
// not searched for here).
#pragma once

#include "certmesh/model/curve_input.hpp"
#include "certmesh/model/mesh.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace certmesh::verify {

struct CurveConformity {
  std::size_t exact = 0;             // curve_edges equal to their curve's restriction
  std::size_t mismatched = 0;        // not (or not fitting: parameters, degree, index)
  std::size_t duplicates = 0;        // the same (triangle, edge, curve) listed twice
  std::size_t missing_coincident = 0;  // a listed (triangle, edge) without the entry of a straight curve along it
  std::size_t uncovered_curves = 0;  // curves not covered over [0, 1] by both sides together
  std::size_t overlapping_sides = 0;  // a side with overlapping parameter intervals
  std::size_t covered_sides = 0;     // (curve, side) pairs with at least one curve_edge
  std::size_t partial_sides = 0;     // of those, the ones not covered over all of [0, 1]
  std::size_t not_required = 0;      // curves (partly) left out by the domain rules, not fully covered
  std::vector<std::string> problems;  // the first 20, in words

  bool conforming() const { return mismatched + duplicates + missing_coincident + uncovered_curves + overlapping_sides == 0; }
};

// not_required (may be empty): input curves whose cover is not asked (counted apart).
CurveConformity check_curve_edges(const Mesh& mesh, const CurveInput& input, const std::vector<bool>& not_required = {});

}  // namespace certmesh::verify
