// certmesh/geom/angle_degrees.hpp — certified degrees of an angle held exactly as its
// cotangent, for printing ("smallest angle >= 21.3 degrees") and histograms.
//
// An angle a in (0°, 180°) is held as c = cot(a) (bezier/corner_angles.hpp); cot falls
// strictly on (0°, 180°), so a >= D iff c <= cot(D). No angle is computed: with the proven
// rational bounds L < tan(x) < U of exact/tan_bounds.hpp,
//   0 < D < 90:    c <= 0, or c U(D) <= 1        (then c <= 1/U < cot D)
//   D = 90:        c <= 0
//   90 < D < 180:  c < 0 and c L(180 - D) <= -1  (then c <= -1/L < -cot(180 - D) = cot D)
//   D = 45, 135:   c <= 1, c <= -1 exactly (so a right isosceles triangle prints 45, not 44.9)
// Each test that succeeds is a proof; a value within the bounds' width (2^-bits relative)
// of a threshold may be reported one step lower than exact (the safe side).
//
//      0°        D                90°              180°
//      |---------|-----------------|----------------|     a >= D  <=>  cot a <= cot D
//   cot:  +inf   cot D             0            -inf
#pragma once

#include "certmesh/exact/number.hpp"
#include "certmesh/exact/tan_bounds.hpp"

#include <cstddef>
#include <vector>

namespace certmesh {

// Whether the angle of cotangent cot is proven >= degrees (0 <= degrees < 180;
// std::invalid_argument otherwise). bits: precision of the tan bounds.
bool cot_angle_at_least(const Rational& cot, const Rational& degrees, int bits = 40);

// The largest multiple of 1/steps degree that is proven <= the angle of cotangent cot (the
// angle rounded down to 1/steps degree, certified); steps >= 1.
Rational cot_angle_degrees_below(const Rational& cot, int steps = 10);

// Histogram bins [k w, (k+1) w) degrees, k = 0 .. 180/w - 1, by certified lower bounds: an
// angle goes to the highest bin whose lower edge it is proven to reach. The tan bounds of the
// edges are computed once (per-element lookups cost a few multiplications).
class CertifiedDegreeBins {
 public:
  explicit CertifiedDegreeBins(int width_degrees = 5);  // width divides 180, 1 <= width < 90
  int width() const { return width_; }
  std::size_t size() const { return edges_.size(); }
  std::size_t bin(const Rational& cot) const;

 private:
  struct Edge {
    int degrees;
    Rational tan_bound;  // U(D) below 90°, L(180 - D) above, unused at 0° and 90°
  };
  bool reaches(const Rational& cot, const Edge& e) const;
  int width_;
  std::vector<Edge> edges_;
};

}  // namespace certmesh
