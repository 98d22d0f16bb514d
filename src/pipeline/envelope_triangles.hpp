// src/pipeline/envelope_triangles.hpp — (internal) the envelope triangles of step 2 as the
// checks 2b and 2e see them, and the marks those checks leave: which pieces to bisect and
// which joints' corner radii to halve (Sec. 5.2 step 2).
//
// A curve envelope (p0, pn, apex) has its base edge 0 on the curve, so vertices 0 and 1
// lie on it; a corner triangle (p0, q_i, q_j) has all three vertices on curves and edges 0
// and 2 on them (envelope_set.hpp).
#pragma once

#include "envelope_set.hpp"

#include <array>
#include <cstddef>
#include <set>
#include <vector>

namespace certmesh::pipeline {

struct EnvelopeTriangleView {
  std::array<Point2, 3> v;
  std::array<bool, 3> on_curve;         // vertex l lies on a curve
  std::array<bool, 3> exterior_beyond;  // edge l (v_l -> v_l+1) is a curve with the exterior beyond
  bool is_corner = false;
  std::size_t index = 0;       // piece index (curve envelope) or corner index
  int side = 0;                // curve envelope side
  std::size_t generation = 0;  // of a corner triangle
};

// Every envelope triangle alive: curve envelopes of alive pieces, then corner triangles.
std::vector<EnvelopeTriangleView> envelope_triangles(const EnvelopeSet& set);

// A corner triangle, or the curve envelope of a corner piece (neither can be bisected).
bool is_corner_element(const EnvelopeSet& set, const EnvelopeTriangleView& t);

// What one pass of step 2 asks to refine.
struct RefinementMarks {
  std::set<std::size_t> pieces, joints;

  bool empty() const { return pieces.empty() && joints.empty(); }
  // A corner piece is refined through its joint's radius.
  void mark_piece(const EnvelopeSet& set, std::size_t piece);
  void mark(const EnvelopeSet& set, const EnvelopeTriangleView& t);
  bool is_marked(const EnvelopeSet& set, const EnvelopeTriangleView& t) const;
};

}  // namespace certmesh::pipeline
