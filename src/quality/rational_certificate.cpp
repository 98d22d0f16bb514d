// quality/rational_certificate.hpp: the quotients of bezier/rational_jacobian.hpp handed to
// the polynomial tests and enclosures unchanged.
#include "certmesh/quality/rational_certificate.hpp"

namespace certmesh {

namespace {

// min (D / w^3) >= rho max (D / w^3) from the coefficient ranges of D and w alone (the
// factors' representative): D_low / w_high^3 bounds the min, D_high / w_low^3 the max. An
// envelope's warp after a few bisections passes this way at moderate rho; a miss decides
// nothing.
bool ranges_prove_scaled_jacobian(const RationalJacobianFactors& f, const Rational& rho) {
  const RationalFactorRanges r = rational_factor_ranges(f);
  if (sign_of(r.det.low) <= 0 || sign_of(r.weight.low) <= 0) return false;
  const auto cube = [](const Rational& v) { return v * v * v; };
  return r.det.low * cube(r.weight.low) >= rho * r.det.high * cube(r.weight.high);
}

}  // namespace

RationalQualityNets rational_quality_nets(const RationalBezierTriangle& t, bool with_mips) {
  return rational_quotient_nets(rational_jacobian_factors(t), with_mips);
}

CertifiedAnswer validity(const RationalBezierTriangle& t, const SubdivisionLimits& limits) {
  return validity(rational_det_net(rational_jacobian_factors(t)), limits);
}

CertifiedAnswer mips_at_most(const RationalBezierTriangle& t, const Rational& mu, const SubdivisionLimits& limits) {
  // Qn over w D: the metric (1, 1/2, 1) of the equilateral triangle
  const RationalJacobianFactors f = rational_jacobian_factors(t);
  return mips_at_most(rational_metric_quotient_nets(f, Rational(1), Rational(1, 2), Rational(1), Rational(1)), mu, limits);
}

Enclosure scaled_jacobian_enclosure(const RationalQualityNets& nets, const EnclosureOptions& options) {
  const QuotientTolerance close = [&](const Rational& lower, const Rational& upper) {
    return upper - lower <= options.absolute_tolerance || upper - lower <= options.relative_tolerance * abs(upper);
  };
  const QuotientEnclosure inverse_min = max_quotient_enclosure(nets.cube_over_det, close, options.limits);
  Enclosure out;
  out.lower = out.upper = 0;
  out.depth = inverse_min.depth;
  out.subnets = inverse_min.subnets;
  if (!inverse_min.valid_corners || !inverse_min.upper) return out;
  const QuotientEnclosure max = max_quotient_enclosure(nets.det_over_cube, close, options.limits);
  out.depth = std::max(out.depth, max.depth);
  out.subnets += max.subnets;
  if (!max.upper || sign_of(*max.upper) <= 0 || sign_of(max.lower) <= 0) return out;
  out.lower = Rational(1) / (*inverse_min.upper * *max.upper);
  out.upper = Rational(1) / (inverse_min.lower * max.lower);
  out.converged = inverse_min.converged && max.converged;
  return out;
}

CertifiedAnswer scaled_jacobian_at_least(const RationalJacobianFactors& f, const Rational& rho,
                                         const EnclosureOptions& options) {
  if (ranges_prove_scaled_jacobian(f, rho)) {
    CertifiedAnswer out;
    out.answer = Certainty::Holds;
    return out;
  }
  // A decision, not an enclosure: one subdivision of (D, w^3) serves both ends, and it
  // stops as soon as the bounds are rho apart.
  return quotient_spread_at_least(rational_det_over_cube_nets(f), rho, options.limits);
}

CertifiedAnswer scaled_jacobian_at_least(const RationalBezierTriangle& t, const Rational& rho,
                                         const EnclosureOptions& options) {
  return scaled_jacobian_at_least(rational_jacobian_factors(t), rho, options);
}

ElementCertificate certify_element(const RationalBezierTriangle& t, const EnclosureOptions& options, int sqrt_bits) {
  const RationalQualityNets nets = rational_quality_nets(t);
  return assemble_certificate(validity(nets.det, options.limits).answer, scaled_jacobian_enclosure(nets, options),
                              max_mips_squared_enclosure(nets.mips, options), sqrt_bits);
}

}  // namespace certmesh
