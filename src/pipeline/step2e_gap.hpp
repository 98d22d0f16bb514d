// src/pipeline/step2e_gap.hpp — (internal) a guard of the bisection of step 2 (Sec. 5.2):
// two input curves that come within a tiny fraction of the drawing's size of each other
// without meeting.
//
// The paper's loop terminates for every valid input, but the piece size it needs is about
// the gap between the curves: two layers drawn 3e-4 apart along a stretch of 400 units
// (gmsh's logo, a rounding defect of the drawing) ask for millions of pieces, which looks
// like a loop without end. When step 2e finds a violation between curve envelopes of two
// curves that share no joint, an upper bound on their distance is computed from the
// pieces (each piece lies within its farthest pole's distance of its chord, because it lies
// in the convex hull of its poles):
//
//     gap <= |chord_a, chord_b| + dev_a + dev_b        (dev: farthest pole from the chord)
//
// and a gap below size * 2^-20 (size: the larger side of the network's bounding box) is
// refused by name (InputError). Near a joint of both curves the gap closes by design (a
// sharp corner of angle a has gap ~ a * distance from the joint): there the gap must also
// be below 2^-10 of the pieces' distance from the joint (an angle below about 0.06 degrees,
// like two layers that share a corner but were drawn 3e-4 apart at the other end).
// Pieces of one curve, and virtual bisectors, are never named.
#pragma once

#include "envelope_triangles.hpp"

namespace certmesh::pipeline {

// The power of two below the drawing's size that a gap must reach (2^-20: a gap below it
// needs more than a million pieces along a unit stretch of the drawing).
inline constexpr int kGapBits = 20;
// Near a common joint: the gap against the distance from the joint (an angle, 2^-10 rad).
inline constexpr int kGapAngleBits = 10;

class GapGuard {
 public:
  GapGuard(const CurveNetwork& net, std::string source);
  // InputError when the violation between a and b (curve envelopes) comes from two curves
  // closer than the threshold; nothing otherwise.
  void check(const EnvelopeSet& set, const EnvelopeTriangleView& a, const EnvelopeTriangleView& b) const;

 private:
  const CurveNetwork* net_;
  std::string source_;
  Rational size_, limit2_;  // the drawing's size, (size * 2^-kGapBits)^2
};

}  // namespace certmesh::pipeline
