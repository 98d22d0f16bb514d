// Criteria 2a-2d of step 2 (src/pipeline/step2_criteria.hpp).
#include "step2_criteria.hpp"

#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/envelope/apex.hpp"
#include "certmesh/geom/direction_order.hpp"

#include <algorithm>
#include <map>

namespace certmesh::pipeline {

namespace {

envelope::Side side_of(int s) { return s == 0 ? envelope::Side::Left : envelope::Side::Right; }

// Which triangle of an outer-angle violation to refine: never a corner when the other is
// an ordinary envelope; else the piece that bends more.
const EnvelopeTriangleView& to_refine(const EnvelopeSet& set, const EnvelopeTriangleView& a, const EnvelopeTriangleView& b) {
  if (a.is_corner) return b.is_corner ? a : b;
  if (b.is_corner) return a;
  return compare_angles(control_angle(set.pieces[a.index].bez), control_angle(set.pieces[b.index].bez)) >= 0 ? a : b;
}

}  // namespace

void build_curve_envelopes(EnvelopeSet& set, const MeshParams& params, RefinementMarks& marks,
                           const RunObserver& observer) {
  for (std::size_t pi = 0; pi < set.pieces.size(); ++pi) {
    Piece& p = set.pieces[pi];
    if (!p.alive) continue;
    observer.check_time();
    for (int s = 0; s < 2; ++s) {
      if (p.corner_side[s] || p.env[s] || !set.sides.borders_domain(p.curve, s)) continue;
      auto o = envelope::apex(p.bez, side_of(s), params.quality);
      if (!o) {
        ++set.stats.fail_apex;
        marks.mark_piece(set, pi);
        break;
      }
      envelope::EnvelopeTriangle e = envelope::curve_envelope(p.bez, side_of(s), *o);
      const envelope::WarpCheck chk = envelope::check_warp(e, params.quality, params.mu_g);
      if (!chk.ok) {
        if (chk.reason == envelope::WarpCheck::ScaledJacobian) ++set.stats.fail_sj;
        else ++set.stats.fail_mips;
        marks.mark_piece(set, pi);
        break;
      }
      if (!net_within_size(e.warp, params.options)) {
        ++set.stats.fail_size;
        marks.mark_piece(set, pi);
        break;
      }
      p.env[s] = std::move(e);
    }
  }
}

void check_outer_angles(EnvelopeSet& set, const std::vector<EnvelopeTriangleView>& tris, const MeshParams& params,
                        RefinementMarks& marks) {
  struct Wedge {
    Point2 from, to;
    std::size_t tri;
    bool opens_onto_exterior;  // the gap after `to` (CCW) is outside the domain
  };
  std::map<Point2, std::vector<Wedge>> at;
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      if (!tris[t].on_curve[i]) continue;
      const Point2& v = tris[t].v[i];
      at[v].push_back({tris[t].v[(i + 1) % 3] - v, tris[t].v[(i + 2) % 3] - v, t,
                       tris[t].exterior_beyond[static_cast<std::size_t>((i + 2) % 3)]});
    }
  for (auto& [v, wedges] : at) {
    if (wedges.size() < 2) continue;
    std::sort(wedges.begin(), wedges.end(), [](const Wedge& a, const Wedge& b) { return direction_less(a.from, b.from); });
    for (std::size_t w = 0; w < wedges.size(); ++w) {
      const Wedge& a = wedges[w];
      const Wedge& b = wedges[(w + 1) % wedges.size()];
      if (a.opens_onto_exterior) continue;
      if (compare_directions(a.to, b.from) == 0) {
        if (a.to == b.from) continue;  // a shared edge
        // collinear edges of different lengths: a vertex on the other's edge
      } else if (compare_ccw_angle(a.to, b.from, params.phi_outer) >= 0) {
        continue;
      }
      ++set.stats.fail_outer_angle;
      marks.mark(set, to_refine(set, tris[a.tri], tris[b.tri]));
    }
  }
}

}  // namespace certmesh::pipeline
