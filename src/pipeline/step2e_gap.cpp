// A guard of the bisection of step 2 (src/pipeline/step2e_gap.hpp).
#include "step2e_gap.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/geom/bounding_box.hpp"
#include "certmesh/geom/segment.hpp"

#include <algorithm>

namespace certmesh::pipeline {

namespace {

// The squared distance of the farthest pole from the chord (the piece lies within it).
Rational deviation2(const BezierCurve& c) {
  Rational d = 0;
  for (const Point2& p : c.poles) d = std::max(d, point_segment_squared_distance(p, c.front(), c.back()));
  return d;
}

// Whether the gap is small against the distance of the pieces from every joint of both
// curves: near a joint the gap closes by design (a sharp corner: gap ~ angle * distance),
// so only an angle below 2^-kGapAngleBits counts there.
bool small_against_joints(const CurveNetwork& net, const Piece& p, const Piece& q, const Rational& gap2) {
  const Rational far2 = gap2 * power_of_two(2 * kGapAngleBits);
  for (std::size_t ja : {net.start_joint[p.curve], net.end_joint[p.curve]}) {
    if (ja != net.start_joint[q.curve] && ja != net.end_joint[q.curve]) continue;
    const Point2& j = net.joints[ja].point;
    for (const Piece* x : {&p, &q})
      if (std::min(squared_distance(j, x->bez.front()), squared_distance(j, x->bez.back())) <= far2) return false;
  }
  return true;
}

std::string approx(const Point2& p) { return "(" + to_decimal(p.x, 8) + ", " + to_decimal(p.y, 8) + ")"; }

}  // namespace

GapGuard::GapGuard(const CurveNetwork& net, std::string source) : net_(&net), source_(std::move(source)) {
  std::vector<Point2> poles;
  for (const NetworkCurve& c : net.curves)
    if (!c.is_virtual) poles.insert(poles.end(), c.curve.poles.begin(), c.curve.poles.end());
  if (poles.empty()) return;
  const BoundingBox box = bounding_box(poles);
  size_ = std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
  const Rational limit = size_ * power_of_two(-kGapBits);
  limit2_ = limit * limit;
}

void GapGuard::check(const EnvelopeSet& set, const EnvelopeTriangleView& a, const EnvelopeTriangleView& b) const {
  if (a.is_corner || b.is_corner) return;
  const Piece& p = set.pieces[a.index];
  const Piece& q = set.pieces[b.index];
  const CurveNetwork& net = *net_;
  if (p.curve == q.curve || net.curves[p.curve].is_virtual || net.curves[q.curve].is_virtual) return;
  // cheapest first: chords at least the limit apart leave nothing to refuse (their
  // bounding boxes' distance is a lower bound, found by comparisons and two products)
  auto chord_box = [](const Piece& x) { return bounding_box({x.bez.front(), x.bez.back()}); };
  if (squared_distance(chord_box(p), chord_box(q)) >= limit2_) return;
  const Rational chords2 = closed_segments_squared_distance(p.bez.front(), p.bez.back(), q.bez.front(), q.bez.back());
  if (chords2 >= limit2_) return;
  // in units of the limit, so that the square roots are bracketed relative to it
  const Rational units = sqrt_upper(chords2 / limit2_, 8) + sqrt_upper(deviation2(p.bez) / limit2_, 8) +
                         sqrt_upper(deviation2(q.bez) / limit2_, 8);
  if (units >= 1) return;
  const Rational gap2 = units * units * limit2_;
  if (!small_against_joints(net, p, q, gap2)) return;
  const Rational gap = units * size_ * power_of_two(-kGapBits);
  const Point2 near = evaluate(p.bez, p.weights, Rational(1, 2));
  throw InputError(source_ + ": " + net.describe(p.curve) + " and " + net.describe(q.curve) +
                       " come within about " + to_decimal(gap, 3) + " of each other near " + approx(near) +
                       " where they do not meet, less than 2^-" + std::to_string(kGapBits) + " of the drawing's size " +
                       to_decimal(size_, 6) +
                       ": the mesh would need elements that small along the gap; if they are meant to meet or "
                       "coincide, snap them together (a rounding defect of the input)",
                   net.site(source_, {p.curve, q.curve}, near));
}

}  // namespace certmesh::pipeline
