// src/pipeline/step2e_disjoint.hpp — (internal) criterion 2e of step 2 (Sec. 5.2) with the
// margin of Sec. 5.2.3: envelope triangles must not overlap, and non-adjacent ones must
// not come closer than lambda times the longest edge of the smaller one; the larger one of
// an overlapping pair is bisected.
//
// Not the paper's incremental CDT of Sec. 5.2.2: margins need distances, which constraint
// conflicts do not give, and a small envelope inside a larger one crosses no segment.
// Instead: candidate pairs from a grid of bounding boxes grown by the margin
// (geom/bounding_box.hpp), a box-distance filter, then the exact tests
// (envelope/overlap.hpp). Incremental: envelope triangles never change once built (a
// bisection makes new pieces, a radius halving new corner generations), and every pair that
// survived a completed pass is disjoint with margin, so later passes test only pairs with
// a triangle that is new since then.
// Exempt from the margin (only overlap counts): envelopes facing each other across the
// exterior (nothing is meshed between them) and the two sides of a zero angle outside the
// domain (no margin could ever be met there).
// A violation between two curves far closer than the drawing's size is refused
// (step2e_gap.hpp) instead of bisected towards millions of pieces.
#pragma once

#include "envelope_triangles.hpp"
#include "step2e_gap.hpp"
#include "certmesh/geom/bounding_box.hpp"
#include "certmesh/pipeline/observer.hpp"

#include <memory>
#include <utility>
#include <vector>

namespace certmesh::pipeline {

class DisjointEnvelopes {
 public:
  // The network with its virtual bisectors in place; `set.sides` decides the exterior;
  // `source` names the input in the refusal of a tiny gap (step2e_gap.hpp).
  DisjointEnvelopes(const CurveNetwork& net, const EnvelopeSet& set, const Rational& lambda, std::string source);

  // One pass over `tris` (envelope_triangles(set)): marks what a violation refines, then
  // remembers every triangle of `tris` as checked. The exact pair tests run on `threads`
  // threads (exact/parallel.hpp); the marks do not depend on it.
  void check(EnvelopeSet& set, const std::vector<EnvelopeTriangleView>& tris, RefinementMarks& marks,
             const RunObserver& observer, unsigned threads);

  // The violating pairs (indices into tris) among those with a triangle not yet checked,
  // without marks, statistics or the gap refusal, and nothing remembered: the test of a
  // tentative change (step2_merge.hpp).
  std::vector<std::pair<std::size_t, std::size_t>> violations(const EnvelopeSet& set,
                                                              const std::vector<EnvelopeTriangleView>& tris,
                                                              const RunObserver& observer, unsigned threads) const;
  // Remembers every triangle of tris as checked; forgets the envelopes of one piece.
  void remember(const std::vector<EnvelopeTriangleView>& tris);
  void forget_piece(std::size_t piece);

 private:
  Rational lambda_;
  GapGuard gaps_;
  std::vector<std::pair<CurveEnd, CurveEnd>> cusps_;  // zero-angle sectors outside the domain
  std::vector<bool> checked_piece_side_;                   // per piece * 2 + side
  std::vector<std::optional<std::size_t>> checked_corner_;  // generation seen by the last pass

  enum class Violation : unsigned char { None, Overlap, TooClose };

  // What the box filter and the marks need of one triangle, computed once: envelope
  // triangles never change once built. Kept with the vertices it was computed from, so that
  // a piece rebuilt at the same index (a merge reviving it) is recomputed, not trusted.
  struct TriangleData {
    std::array<Point2, 3> v;
    BoundingBox tight, grown;  // grown by the margin bound lambda * (width + height)
    Rational margin2, area;    // lambda^2 times the squared longest edge, |doubled area|
  };
  // Only the triangles of the last pass are kept (a bisected piece's data is dropped).
  mutable std::vector<std::unique_ptr<const TriangleData>> piece_data_;   // per piece * 2 + side
  mutable std::vector<std::unique_ptr<const TriangleData>> corner_data_;  // per corner
  const TriangleData& data_of(const EnvelopeTriangleView& t) const;

  bool across_cusp(const EnvelopeSet& set, const EnvelopeTriangleView& a, const EnvelopeTriangleView& b) const;
  // Whether a violation of pair (i, j) could still add a mark.
  static bool useful(const EnvelopeSet& set, const std::vector<EnvelopeTriangleView>& tris,
                     const std::vector<const TriangleData*>& data, std::size_t i, std::size_t j,
                     const RefinementMarks& marks);
  // The exact tests of one pair (only reads: safe on any thread).
  Violation test_pair(const EnvelopeSet& set, const EnvelopeTriangleView& a, const EnvelopeTriangleView& b) const;
  // Pairs with an unchecked triangle whose grown boxes meet and whose tight boxes are not
  // margin-far apart (comparisons only); fills data (per triangle of tris, valid until the
  // next call).
  std::vector<std::pair<std::size_t, std::size_t>> candidate_pairs(const std::vector<EnvelopeTriangleView>& tris,
                                                                   std::vector<const TriangleData*>& data) const;
  bool was_checked(const EnvelopeTriangleView& t) const;
  void record_checked(const EnvelopeTriangleView& t);
};

}  // namespace certmesh::pipeline
