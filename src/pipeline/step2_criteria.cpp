// Criteria 2a-2d of step 2 (src/pipeline/step2_criteria.hpp).
#include "step2_criteria.hpp"

#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/envelope/apex.hpp"
#include "certmesh/exact/parallel.hpp"
#include "certmesh/geom/direction_order.hpp"

#include <algorithm>
#include <array>
#include <unordered_map>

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

namespace {

// What 2a, 2c and 2d decided about one piece: its new envelopes, or the first failure.
struct PieceOutcome {
  std::array<std::optional<envelope::EnvelopeTriangle>, 2> env;
  std::size_t EnvelopeStats::*failure = nullptr;
};

// The criteria on the sides of piece p still without an envelope (reads only: any thread).
PieceOutcome certify_piece(const EnvelopeSet& set, const Piece& p, const MeshParams& params) {
  PieceOutcome out;
  for (int s = 0; s < 2; ++s) {
    if (p.corner_side[s] || p.env[s] || !set.sides.borders_domain(p.curve, s)) continue;
    auto o = envelope::apex(p.bez, side_of(s), params.quality);
    if (!o) {
      out.failure = &EnvelopeStats::fail_apex;
      return out;
    }
    envelope::EnvelopeTriangle e = envelope::curve_envelope(p.bez, side_of(s), *o, p.weights);
    const envelope::WarpCheck chk = envelope::check_warp(e, params.quality, params.mu_g);
    if (!chk.ok) {
      out.failure = chk.reason == envelope::WarpCheck::ScaledJacobian ? &EnvelopeStats::fail_sj : &EnvelopeStats::fail_mips;
      return out;
    }
    if (!net_within_size(e.warp, params.options)) {
      out.failure = &EnvelopeStats::fail_size;
      return out;
    }
    out.env[s] = std::move(e);
  }
  return out;
}

}  // namespace

void build_curve_envelopes(EnvelopeSet& set, const MeshParams& params, RefinementMarks& marks,
                           const RunObserver& observer) {
  // The pieces are certified independently (on params.options.threads threads) and their
  // outcomes applied in piece order: marks, statistics and envelopes as in one loop.
  std::vector<std::size_t> todo;
  for (std::size_t pi = 0; pi < set.pieces.size(); ++pi)
    if (set.pieces[pi].alive) todo.push_back(pi);
  std::vector<PieceOutcome> outcome(todo.size());
  parallel_for(params.options.threads, todo.size(), [&](std::size_t k) {
    observer.check_time();
    outcome[k] = certify_piece(set, set.pieces[todo[k]], params);
  });
  for (std::size_t k = 0; k < todo.size(); ++k) {
    Piece& p = set.pieces[todo[k]];
    for (int s = 0; s < 2; ++s)
      if (outcome[k].env[s]) p.env[s] = std::move(outcome[k].env[s]);
    if (outcome[k].failure) {
      ++(set.stats.*outcome[k].failure);
      marks.mark_piece(set, todo[k]);
    }
  }
}

std::vector<std::pair<std::size_t, std::size_t>> outer_angle_violations(const std::vector<EnvelopeTriangleView>& tris,
                                                                        const MeshParams& params,
                                                                        OuterAngleCache* cache) {
  struct Wedge {
    Point2 from, to;
    std::size_t tri;
    bool opens_onto_exterior;  // the gap after `to` (CCW) is outside the domain
  };
  // (triangle, corner) of every on-curve vertex, grouped by the vertex
  std::unordered_map<Point2, std::vector<std::pair<std::size_t, int>>, Point2Hash> at;
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int i = 0; i < 3; ++i)
      if (tris[t].on_curve[i]) at[tris[t].v[i]].emplace_back(t, i);
  const auto key_of = [&](const std::pair<std::size_t, int>& c) {
    const EnvelopeTriangleView& t = tris[c.first];
    return OuterAngleCache::Key{t.is_corner, t.index, t.side, t.generation, c.second};
  };
  std::vector<std::pair<std::size_t, std::size_t>> found;
  for (const auto& [v, corners] : at) {
    if (corners.size() < 2) continue;
    std::vector<OuterAngleCache::Key> keys;
    if (cache) {
      keys.reserve(corners.size());
      for (const auto& c : corners) keys.push_back(key_of(c));
      const auto it = cache->passed.find(v);
      if (it != cache->passed.end() && it->second == keys) continue;  // the same wedges passed before
    }
    std::vector<Wedge> wedges;
    wedges.reserve(corners.size());
    for (const auto& [t, i] : corners)
      wedges.push_back({tris[t].v[(i + 1) % 3] - v, tris[t].v[(i + 2) % 3] - v, t,
                        tris[t].exterior_beyond[static_cast<std::size_t>((i + 2) % 3)]});
    std::sort(wedges.begin(), wedges.end(), [](const Wedge& a, const Wedge& b) { return direction_less(a.from, b.from); });
    const std::size_t before = found.size();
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
      found.emplace_back(a.tri, b.tri);
    }
    if (cache && found.size() == before) cache->passed[v] = std::move(keys);
  }
  std::sort(found.begin(), found.end());  // the hash map's order is not a fixed one
  return found;
}

void check_outer_angles(EnvelopeSet& set, const std::vector<EnvelopeTriangleView>& tris, const MeshParams& params,
                        RefinementMarks& marks, OuterAngleCache& cache) {
  for (const auto& [a, b] : outer_angle_violations(tris, params, &cache)) {
    ++set.stats.fail_outer_angle;
    marks.mark(set, to_refine(set, tris[a], tris[b]));
  }
}

}  // namespace certmesh::pipeline
