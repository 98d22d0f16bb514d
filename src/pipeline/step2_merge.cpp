// Merging envelope pieces back after step 2 (src/pipeline/step2_merge.hpp).
#include "step2_merge.hpp"

#include "envelope_triangles.hpp"
#include "step2_criteria.hpp"

#include <algorithm>
#include <set>
#include <vector>

namespace certmesh::pipeline {

namespace {

bool is_candidate(const EnvelopeSet& set, std::size_t pi) {
  const Piece& p = set.pieces[pi];
  if (p.alive || !p.split_for_neighbours || !p.halves) return false;
  for (std::size_t h : *p.halves)
    if (!set.pieces[h].alive || set.pieces[h].corner_joint) return false;
  return true;
}

// The piece instead of its halves (in), or the halves back (out).
void put(EnvelopeSet& set, std::size_t pi, bool in) {
  set.pieces[pi].alive = in;
  for (std::size_t h : *set.pieces[pi].halves) set.pieces[h].alive = !in;
}

// Rounds of one stage (header); returns the candidates kept.
std::size_t merge_stage(EnvelopeSet& set, DisjointEnvelopes& disjoint, const MeshParams& params,
                        const RunObserver& observer, std::vector<std::size_t> tentative) {
  for (std::size_t pi : tentative) {
    put(set, pi, true);
    disjoint.forget_piece(pi);  // checked when it was alive before its bisection
  }
  for (;;) {
    observer.check_time();
    const std::vector<EnvelopeTriangleView> tris = envelope_triangles(set);
    std::set<std::size_t> out;
    auto involve = [&](std::size_t t) {
      if (!tris[t].is_corner && std::binary_search(tentative.begin(), tentative.end(), tris[t].index))
        out.insert(tris[t].index);
    };
    for (const auto& [a, b] : outer_angle_violations(tris, params)) {
      involve(a);
      involve(b);
    }
    for (const auto& [a, b] : disjoint.violations(set, tris, observer, params.options.threads)) {
      involve(a);
      involve(b);
    }
    if (out.empty()) {
      disjoint.remember(tris);
      return tentative.size();
    }
    for (std::size_t pi : out) put(set, pi, false);
    std::vector<std::size_t> rest;
    std::set_difference(tentative.begin(), tentative.end(), out.begin(), out.end(), std::back_inserter(rest));
    tentative = std::move(rest);
  }
}

}  // namespace

std::size_t merge_pieces(EnvelopeSet& set, DisjointEnvelopes& disjoint, const MeshParams& params,
                         const RunObserver& observer) {
  std::vector<bool> tried(set.pieces.size(), false);
  std::size_t merged = 0;
  for (;;) {
    std::vector<std::size_t> candidates;
    for (std::size_t pi = 0; pi < set.pieces.size(); ++pi)
      if (!tried[pi] && is_candidate(set, pi)) {
        candidates.push_back(pi);
        tried[pi] = true;
      }
    if (candidates.empty()) break;
    const std::size_t kept = merge_stage(set, disjoint, params, observer, std::move(candidates));
    merged += kept;
    if (kept == 0) break;  // no piece changed: no new candidate can appear
  }
  if (merged) observer.progress("step 2: " + std::to_string(merged) + " bisections merged back");
  return merged;
}

}  // namespace certmesh::pipeline
