// Envelope triangles and refinement marks (src/pipeline/envelope_triangles.hpp).
#include "envelope_triangles.hpp"

namespace certmesh::pipeline {

namespace {

bool exterior_beyond(const EnvelopeSet& set, const std::optional<EdgeOnCurve>& oc) {
  return oc && !set.sides.borders_domain(oc->curve, side_beyond(*oc));
}

}  // namespace

std::vector<EnvelopeTriangleView> envelope_triangles(const EnvelopeSet& set) {
  std::vector<EnvelopeTriangleView> out;
  for (std::size_t pi = 0; pi < set.pieces.size(); ++pi) {
    const Piece& p = set.pieces[pi];
    if (!p.alive) continue;
    for (int s = 0; s < 2; ++s) {
      if (!p.env[s]) continue;
      out.push_back({p.env[s]->domain, {true, true, false}, {exterior_beyond(set, base_edge(p, s)), false, false},
                     false, pi, s, 0});
    }
  }
  for (std::size_t ci = 0; ci < set.corners.size(); ++ci) {
    const CornerTriangle& c = set.corners[ci];
    out.push_back({c.tri.domain,
                   {true, true, true},
                   {exterior_beyond(set, c.on_curve[0]), exterior_beyond(set, c.on_curve[1]),
                    exterior_beyond(set, c.on_curve[2])},
                   true,
                   ci,
                   0,
                   c.generation});
  }
  return out;
}

bool is_corner_element(const EnvelopeSet& set, const EnvelopeTriangleView& t) {
  return t.is_corner || set.pieces[t.index].corner_joint.has_value();
}

void RefinementMarks::mark_piece(const EnvelopeSet& set, std::size_t piece) {
  const Piece& p = set.pieces[piece];
  if (p.corner_joint) joints.insert(*p.corner_joint);
  else pieces.insert(piece);
}

void RefinementMarks::mark(const EnvelopeSet& set, const EnvelopeTriangleView& t) {
  if (t.is_corner) joints.insert(set.corners[t.index].joint);
  else mark_piece(set, t.index);
}

bool RefinementMarks::is_marked(const EnvelopeSet& set, const EnvelopeTriangleView& t) const {
  if (t.is_corner) return joints.count(set.corners[t.index].joint) > 0;
  const Piece& p = set.pieces[t.index];
  return p.corner_joint ? joints.count(*p.corner_joint) > 0 : pieces.count(t.index) > 0;
}

}  // namespace certmesh::pipeline
