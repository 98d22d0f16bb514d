// Certified degrees of angles held as cotangents (geom/angle_degrees.hpp).
#include "certmesh/geom/angle_degrees.hpp"

#include <stdexcept>

namespace certmesh {

namespace {

// The test of the header, given the bound it needs (U(D) below 90°, L(180 - D) above).
bool reaches_with(const Rational& cot, const Rational& degrees, const Rational& tan_bound) {
  if (degrees == 0) return true;
  if (degrees == 45) return cot <= 1;  // the only rational tangents at whole degrees: exact
  if (degrees == 135) return cot <= -1;
  if (degrees < 90) return cot <= 0 || cot * tan_bound <= 1;
  if (degrees == 90) return cot <= 0;
  return cot < 0 && cot * tan_bound <= -1;
}

Rational bound_for(const Rational& degrees, int bits) {
  if (degrees == 0 || degrees == 90) return Rational(0);
  return degrees < 90 ? tan_degrees_bounds(degrees, bits).upper : tan_degrees_bounds(180 - degrees, bits).lower;
}

}  // namespace

bool cot_angle_at_least(const Rational& cot, const Rational& degrees, int bits) {
  if (degrees < 0 || degrees >= 180) throw std::invalid_argument("cot_angle_at_least: degrees must be in [0, 180)");
  return reaches_with(cot, degrees, bound_for(degrees, bits));
}

Rational cot_angle_degrees_below(const Rational& cot, int steps) {
  if (steps < 1) throw std::invalid_argument("cot_angle_degrees_below: steps must be >= 1");
  // Binary search over k / steps, k in [0, 180 steps): k = 0 holds, each success is a proof.
  long long lo = 0, hi = 180LL * steps - 1;
  while (lo < hi) {
    const long long mid = (lo + hi + 1) / 2;
    if (cot_angle_at_least(cot, Rational(Integer(mid), Integer(steps)))) lo = mid;
    else hi = mid - 1;
  }
  return Rational(Integer(lo), Integer(steps));
}

CertifiedDegreeBins::CertifiedDegreeBins(int width_degrees) : width_(width_degrees) {
  if (width_degrees < 1 || width_degrees >= 90 || 180 % width_degrees != 0)
    throw std::invalid_argument("CertifiedDegreeBins: the width must divide 180 and be below 90");
  for (int d = 0; d < 180; d += width_degrees) edges_.push_back({d, bound_for(Rational(d), 40)});
}

bool CertifiedDegreeBins::reaches(const Rational& cot, const Edge& e) const {
  return reaches_with(cot, Rational(e.degrees), e.tan_bound);
}

std::size_t CertifiedDegreeBins::bin(const Rational& cot) const {
  std::size_t lo = 0, hi = edges_.size() - 1;  // edge 0 (0°) always reached
  while (lo < hi) {
    const std::size_t mid = (lo + hi + 1) / 2;
    if (reaches(cot, edges_[mid])) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

}  // namespace certmesh
