// Criterion 2e of step 2 (src/pipeline/step2e_disjoint.hpp).
#include "step2e_disjoint.hpp"

#include "certmesh/envelope/overlap.hpp"
#include "certmesh/exact/bits.hpp"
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

// The slot of a curve envelope in the per piece * 2 + side tables.
std::size_t piece_side(const EnvelopeTriangleView& t) { return 2 * t.index + static_cast<std::size_t>(t.side); }

// The tight box of three points, each side copied once (comparisons pick it).
BoundingBox box_of(const std::array<Point2, 3>& v) {
  const Rational *lx = &v[0].x, *hx = lx, *ly = &v[0].y, *hy = ly;
  for (const Point2& p : v) {
    if (p.x < *lx) lx = &p.x;
    if (p.x > *hx) hx = &p.x;
    if (p.y < *ly) ly = &p.y;
    if (p.y > *hy) hy = &p.y;
  }
  return {Point2(*lx, *ly), Point2(*hx, *hy)};
}

// The squared longest edge and |twice the area| over the vertices' common denominator D:
// integer differences and products, one reduction each (Rational arithmetic would take a
// gcd per operation).
std::pair<Rational, Rational> longest_edge_squared_and_area(const std::array<Point2, 3>& v) {
  const CommonDenominator cd = common_denominator_of({&v[0].x, &v[0].y, &v[1].x, &v[1].y, &v[2].x, &v[2].y});
  const auto& n = cd.num;
  Integer longest, length, area;
  for (int l = 0; l < 3; ++l) {
    const std::size_t a = static_cast<std::size_t>(2 * l), b = static_cast<std::size_t>(2 * ((l + 1) % 3));
    const Integer dx = n[b] - n[a], dy = n[b + 1] - n[a + 1];
    length = dx * dx + dy * dy;
    if (l == 0 || length > longest) longest = length;
  }
  // cross(v1 - v0, v2 - v0)
  area = (n[2] - n[0]) * (n[5] - n[1]) - (n[3] - n[1]) * (n[4] - n[0]);
  const Integer d2 = cd.den * cd.den;
  return {Rational(longest, d2), Rational(abs(area), d2)};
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

const DisjointEnvelopes::TriangleData& DisjointEnvelopes::data_of(const EnvelopeTriangleView& t) const {
  std::vector<std::unique_ptr<const TriangleData>>& store = t.is_corner ? corner_data_ : piece_data_;
  const std::size_t k = t.is_corner ? t.index : piece_side(t);
  if (store.size() <= k) store.resize(k + 1);
  std::unique_ptr<const TriangleData>& d = store[k];
  if (!d || d->v != t.v) {
    const BoundingBox b = box_of(t.v);
    // every edge is at most width + height long, so this covers lambda * longest edge
    const BoundingBox g = grown(b, lambda_ * ((b.hi.x - b.lo.x) + (b.hi.y - b.lo.y)));
    auto [longest2, area] = longest_edge_squared_and_area(t.v);
    d = std::make_unique<const TriangleData>(TriangleData{t.v, b, g, lambda_ * lambda_ * longest2, std::move(area)});
  }
  return *d;
}

std::vector<std::pair<std::size_t, std::size_t>> DisjointEnvelopes::candidate_pairs(
    const std::vector<EnvelopeTriangleView>& tris, std::vector<const TriangleData*>& data) const {
  data.clear();
  std::vector<BoundingBox> boxes;
  boxes.reserve(tris.size());
  for (const EnvelopeTriangleView& t : tris) {
    data.push_back(&data_of(t));
    boxes.push_back(data.back()->grown);
  }
  // keep the data of these triangles only (the objects stay where they are)
  std::vector<std::unique_ptr<const TriangleData>> pieces(piece_data_.size()), corners(corner_data_.size());
  for (const EnvelopeTriangleView& t : tris) {
    if (t.is_corner) corners[t.index] = std::move(corner_data_[t.index]);
    else pieces[piece_side(t)] = std::move(piece_data_[piece_side(t)]);
  }
  piece_data_.swap(pieces);
  corner_data_.swap(corners);
  std::vector<bool> checked(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i) checked[i] = was_checked(tris[i]);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& [i, j] : overlapping_pairs(boxes, checked)) {
    // boxes at least the margin apart: neither overlap nor too close, without the exact
    // triangle tests (the expensive part of step 2e); touching or overlapping tight boxes
    // (distance 0) always go to the tests, decided by comparisons alone
    const BoundingBox &bi = data[i]->tight, &bj = data[j]->tight;
    if (boxes_disjoint(bi, bj) && squared_distance(bi, bj) >= std::min(data[i]->margin2, data[j]->margin2)) continue;
    pairs.emplace_back(i, j);
  }
  return pairs;
}

void DisjointEnvelopes::check(EnvelopeSet& set, const std::vector<EnvelopeTriangleView>& tris, RefinementMarks& marks,
                              const RunObserver& observer, unsigned threads) {
  std::vector<const TriangleData*> data;
  const std::vector<std::pair<std::size_t, std::size_t>> pairs = candidate_pairs(tris, data);
  // The exact tests of the pairs whose marks could still change (on any thread), then the
  // marks in pair order: a pair not useful at the start of the pass is not useful at its
  // turn either (marks only grow), so the marks are those of testing the pairs in order.
  std::vector<Violation> found(pairs.size(), Violation::None);
  parallel_for(threads, pairs.size(), [&](std::size_t k) {
    const auto [i, j] = pairs[k];
    if (!useful(set, tris, data, i, j, marks)) return;
    observer.check_time();
    found[k] = test_pair(set, tris[i], tris[j]);
  });
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (found[k] == Violation::None) continue;
    const auto [i, j] = pairs[k];
    if (!useful(set, tris, data, i, j, marks)) continue;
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
    const int c = data[i]->area.compare(data[j]->area);
    if (c >= 0) marks.mark(set, a);
    if (c <= 0) marks.mark(set, b);
  }
  for (const EnvelopeTriangleView& t : tris) record_checked(t);
}

std::vector<std::pair<std::size_t, std::size_t>> DisjointEnvelopes::violations(
    const EnvelopeSet& set, const std::vector<EnvelopeTriangleView>& tris, const RunObserver& observer,
    unsigned threads) const {
  std::vector<const TriangleData*> data;
  const std::vector<std::pair<std::size_t, std::size_t>> pairs = candidate_pairs(tris, data);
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
                               const std::vector<const TriangleData*>& data, std::size_t i, std::size_t j,
                               const RefinementMarks& marks) {
  const EnvelopeTriangleView &a = tris[i], &b = tris[j];
  const int c = data[i]->area.compare(data[j]->area);
  const bool ca = is_corner_element(set, a), cb = is_corner_element(set, b);
  return (c >= 0 && !marks.is_marked(set, a)) || (c <= 0 && !marks.is_marked(set, b)) ||
         (ca != cb && !marks.is_marked(set, ca ? b : a));
}

DisjointEnvelopes::Violation DisjointEnvelopes::test_pair(const EnvelopeSet& set, const EnvelopeTriangleView& a,
                                                          const EnvelopeTriangleView& b) const {
  // Exempt from the margin (lambda 0: the overlap test alone): a shared vertex, a cusp
  // sector; facing each other across the exterior is asked only of a pair found too close.
  const bool margin = !share_a_vertex(a, b) && !across_cusp(set, a, b);
  switch (envelope::relation(a.v, a.on_curve, b.v, b.on_curve, margin ? lambda_ : Rational(0))) {
    case envelope::Relation::Overlap: return Violation::Overlap;
    case envelope::Relation::TooClose:
      return beyond_exterior_edge(a, b) && beyond_exterior_edge(b, a) ? Violation::None : Violation::TooClose;
    // Without a margin, a vertex on the other's edge (two circles tangent from inside, radii
    // 1 : 2, bisected alike: the small circle's point is the midpoint of the large one's
    // chord) is split like an overlap.
    case envelope::Relation::Touch: return Violation::Overlap;
    case envelope::Relation::Apart: break;
  }
  return Violation::None;
}

bool DisjointEnvelopes::was_checked(const EnvelopeTriangleView& t) const {
  if (t.is_corner) return t.index < checked_corner_.size() && checked_corner_[t.index] == t.generation;
  const std::size_t k = piece_side(t);
  return k < checked_piece_side_.size() && checked_piece_side_[k];
}

void DisjointEnvelopes::record_checked(const EnvelopeTriangleView& t) {
  if (t.is_corner) {
    if (checked_corner_.size() <= t.index) checked_corner_.resize(t.index + 1);
    checked_corner_[t.index] = t.generation;
    return;
  }
  const std::size_t k = piece_side(t);
  if (checked_piece_side_.size() <= k) checked_piece_side_.resize(k + 1, false);
  checked_piece_side_[k] = true;
}

}  // namespace certmesh::pipeline
