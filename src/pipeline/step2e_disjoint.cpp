// Criterion 2e of step 2 (src/pipeline/step2e_disjoint.hpp).
#include "step2e_disjoint.hpp"

#include "certmesh/envelope/overlap.hpp"
#include "certmesh/exact/parallel.hpp"
#include "certmesh/geom/bounding_box.hpp"
#include "certmesh/geom/predicates.hpp"
#include "step1_corners.hpp"

#include <algorithm>

namespace certmesh::pipeline {

namespace {

// Whether some edge of a with the exterior beyond it has all of b in its closed outer
// half-plane (a is CCW: outer is the right side).
bool beyond_exterior_edge(const EnvelopeTriangleView& a, const EnvelopeTriangleView& b) {
  for (int l = 0; l < 3; ++l) {
    if (!a.exterior_beyond[static_cast<std::size_t>(l)]) continue;
    bool all = true;
    for (const Point2& q : b.v) all = all && orient2d(a.v[l], a.v[(l + 1) % 3], q) <= 0;
    if (all) return true;
  }
  return false;
}

bool share_a_vertex(const EnvelopeTriangleView& a, const EnvelopeTriangleView& b) {
  for (const Point2& p : a.v)
    for (const Point2& q : b.v)
      if (p == q) return true;
  return false;
}

Rational longest_edge_squared(const std::array<Point2, 3>& v) {
  return std::max({squared_length(v[1] - v[0]), squared_length(v[2] - v[1]), squared_length(v[0] - v[2])});
}

}  // namespace

DisjointEnvelopes::DisjointEnvelopes(const CurveNetwork& net, const EnvelopeSet& set, const Rational& lambda,
                                     std::string source)
    : lambda_(lambda), gaps_(net, std::move(source)) {
  for (const Joint& j : net.joints)
    for (std::size_t k = 0; k < j.ends.size(); ++k)
      if (net.sector_is_zero(j, k) && !sector_in_domain(set.sides, j, k))
        cusps_.push_back({j.ends[k], j.ends[(k + 1) % j.ends.size()]});
}

// Both envelopes lie on the first quarter of the two curves of an exterior cusp: the
// sliver between them is outside the domain and narrows to zero, so no margin can hold.
bool DisjointEnvelopes::across_cusp(const EnvelopeSet& set, const EnvelopeTriangleView& a,
                                    const EnvelopeTriangleView& b) const {
  if (a.is_corner || b.is_corner) return false;
  const Piece& p = set.pieces[a.index];
  const Piece& q = set.pieces[b.index];
  auto near = [](const Piece& x, const CurveEnd& e) {
    return x.curve == e.curve && (e.at_start ? x.s1 <= Rational(1, 4) : x.s0 >= Rational(3, 4));
  };
  for (const auto& [e0, e1] : cusps_)
    if ((near(p, e0) && near(q, e1)) || (near(p, e1) && near(q, e0))) return true;
  return false;
}

std::vector<std::pair<std::size_t, std::size_t>> DisjointEnvelopes::candidate_pairs(
    const std::vector<EnvelopeTriangleView>& tris, std::vector<Rational>& area) const {
  std::vector<BoundingBox> boxes, tight;
  std::vector<Rational> longest2;
  for (const EnvelopeTriangleView& t : tris) {
    const BoundingBox b = bounding_box(std::vector<Point2>(t.v.begin(), t.v.end()));
    tight.push_back(b);
    longest2.push_back(longest_edge_squared(t.v));
    // every edge is at most width + height long, so this covers lambda * longest edge
    boxes.push_back(grown(b, lambda_ * ((b.hi.x - b.lo.x) + (b.hi.y - b.lo.y))));
    area.push_back(abs(envelope::triangle_area2(t.v)));
  }
  std::vector<bool> checked(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i) checked[i] = was_checked(tris[i]);
  const Rational lambda2 = lambda_ * lambda_;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& [i, j] : overlapping_pairs(boxes, checked)) {
    // boxes at least the margin apart: neither overlap nor too close, without the exact
    // triangle tests (the expensive part of step 2e); touching or overlapping tight boxes
    // (distance 0) always go to the tests, decided by comparisons alone
    const BoundingBox &bi = tight[i], &bj = tight[j];
    const bool apart_x = bj.lo.x > bi.hi.x || bi.lo.x > bj.hi.x, apart_y = bj.lo.y > bi.hi.y || bi.lo.y > bj.hi.y;
    if (apart_x || apart_y) {
      const Rational dx = !apart_x ? Rational(0) : bj.lo.x > bi.hi.x ? bj.lo.x - bi.hi.x : bi.lo.x - bj.hi.x;
      const Rational dy = !apart_y ? Rational(0) : bj.lo.y > bi.hi.y ? bj.lo.y - bi.hi.y : bi.lo.y - bj.hi.y;
      if (dx * dx + dy * dy >= lambda2 * std::min(longest2[i], longest2[j])) continue;
    }
    pairs.emplace_back(i, j);
  }
  return pairs;
}

void DisjointEnvelopes::check(EnvelopeSet& set, const std::vector<EnvelopeTriangleView>& tris, RefinementMarks& marks,
                              const RunObserver& observer, unsigned threads) {
  std::vector<Rational> area;
  const std::vector<std::pair<std::size_t, std::size_t>> pairs = candidate_pairs(tris, area);
  // The exact tests of the pairs whose marks could still change (on any thread), then the
  // marks in pair order: a pair not useful at the start of the pass is not useful at its
  // turn either (marks only grow), so the marks are those of testing the pairs in order.
  std::vector<Violation> found(pairs.size(), Violation::None);
  parallel_for(threads, pairs.size(), [&](std::size_t k) {
    const auto [i, j] = pairs[k];
    if (!useful(set, tris, area, i, j, marks)) return;
    observer.check_time();
    found[k] = test_pair(set, tris[i], tris[j]);
  });
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (found[k] == Violation::None) continue;
    const auto [i, j] = pairs[k];
    if (!useful(set, tris, area, i, j, marks)) continue;
    const EnvelopeTriangleView &a = tris[i], &b = tris[j];
    gaps_.check(set, a, b);  // InputError when the two curves are nearly coincident there
    ++set.stats.fail_overlap;
    const bool ca = is_corner_element(set, a), cb = is_corner_element(set, b);
    // A margin violation next to a corner is resolved by bisecting the ordinary envelope:
    // corner elements are the largest near their joint, and shrinking the corner for a
    // margin would bring the same configuration back at half the scale, forever (seen
    // at a 1° corner). Overlaps keep the paper's rule: the larger one is refined.
    if (found[k] == Violation::TooClose && ca != cb) {
      marks.mark(set, ca ? b : a);
      continue;
    }
    const int c = area[i].compare(area[j]);
    if (c >= 0) marks.mark(set, a);
    if (c <= 0) marks.mark(set, b);
  }
  for (const EnvelopeTriangleView& t : tris) record_checked(t);
}

std::vector<std::pair<std::size_t, std::size_t>> DisjointEnvelopes::violations(
    const EnvelopeSet& set, const std::vector<EnvelopeTriangleView>& tris, const RunObserver& observer,
    unsigned threads) const {
  std::vector<Rational> area;
  const std::vector<std::pair<std::size_t, std::size_t>> pairs = candidate_pairs(tris, area);
  std::vector<Violation> found(pairs.size(), Violation::None);
  parallel_for(threads, pairs.size(), [&](std::size_t k) {
    observer.check_time();
    found[k] = test_pair(set, tris[pairs[k].first], tris[pairs[k].second]);
  });
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (found[k] != Violation::None) out.push_back(pairs[k]);
  return out;
}

void DisjointEnvelopes::remember(const std::vector<EnvelopeTriangleView>& tris) {
  for (const EnvelopeTriangleView& t : tris) record_checked(t);
}

void DisjointEnvelopes::forget_piece(std::size_t piece) {
  for (std::size_t k : {2 * piece, 2 * piece + 1})
    if (k < checked_piece_side_.size()) checked_piece_side_[k] = false;
}

// Skip the exact tests when every triangle a violation could refine is refined anyway
// (a long envelope beside many small ones): the marks, hence the result, are the same.
bool DisjointEnvelopes::useful(const EnvelopeSet& set, const std::vector<EnvelopeTriangleView>& tris,
                               const std::vector<Rational>& area, std::size_t i, std::size_t j,
                               const RefinementMarks& marks) {
  const EnvelopeTriangleView &a = tris[i], &b = tris[j];
  const int c = area[i].compare(area[j]);
  const bool ca = is_corner_element(set, a), cb = is_corner_element(set, b);
  return (c >= 0 && !marks.is_marked(set, a)) || (c <= 0 && !marks.is_marked(set, b)) ||
         (ca != cb && !marks.is_marked(set, ca ? b : a));
}

DisjointEnvelopes::Violation DisjointEnvelopes::test_pair(const EnvelopeSet& set, const EnvelopeTriangleView& a,
                                                          const EnvelopeTriangleView& b) const {
  if (envelope::interiors_overlap(a.v, b.v)) return Violation::Overlap;
  const bool too_close = !share_a_vertex(a, b) && !(beyond_exterior_edge(a, b) && beyond_exterior_edge(b, a)) &&
                         !across_cusp(set, a, b) &&
                         envelope::closer_than_margin(a.v, a.on_curve, b.v, b.on_curve, lambda_);
  return too_close ? Violation::TooClose : Violation::None;
}

bool DisjointEnvelopes::was_checked(const EnvelopeTriangleView& t) const {
  if (t.is_corner) return t.index < checked_corner_.size() && checked_corner_[t.index] == t.generation;
  const std::size_t k = 2 * t.index + static_cast<std::size_t>(t.side);
  return k < checked_piece_side_.size() && checked_piece_side_[k];
}

void DisjointEnvelopes::record_checked(const EnvelopeTriangleView& t) {
  if (t.is_corner) {
    if (checked_corner_.size() <= t.index) checked_corner_.resize(t.index + 1);
    checked_corner_[t.index] = t.generation;
    return;
  }
  const std::size_t k = 2 * t.index + static_cast<std::size_t>(t.side);
  if (checked_piece_side_.size() <= k) checked_piece_side_.resize(k + 1, false);
  checked_piece_side_[k] = true;
}

}  // namespace certmesh::pipeline
