// certmesh/quality/certified_tests.hpp — certified yes/no tests of a Bézier triangle map:
// validity, scaled Jacobian >= rho, MIPS <= mu (paper Sec. 3.3, Sec. 5.2.1).
//
// Measures (reference map and the factor 2/sqrt3: bezier/jacobian.hpp):
//   valid            det J > 0 on the whole domain (counter-clockwise, locally injective);
//   scaled Jacobian  min det J / max det J for a valid map, 0 otherwise (an element that is
//                    not positively oriented everywhere is not usable: we never take |det|);
//   MIPS             (2/sqrt3) Q / det J, relative to the equilateral triangle (2 = similar).
// Each test answers Holds (proven from Bernstein coefficients: convex hull property),
// Fails (proven by exact values: corner coefficients of sub-nets; `witness` is such a point
// in the domain's barycentrics) or Undecided (neither within the subdivision limits).
//
//   MIPS <= mu is tested termwise on every sub-net: Det_g > 0 and Q_g <= (sqrt3/2) mu Det_g,
//   i.e. 4 Q_g^2 <= 3 mu^2 Det_g^2 (for Q_g > 0). Termwise means Q - (sqrt3/2) mu det has no
//   positive coefficient, which is at least as sharp as the paper's max Q / min det.
//   Scaled Jacobian >= rho: smallest det coefficient >= rho * largest, over all sub-nets.
//
// Subdivision is adaptive 1-to-4 (quality/jacobian_subnet.hpp): only sub-nets that can
// still change the answer are split, up to max_depth levels (paper: 10) and max_subnets
// sub-nets in total. The common case (holds at level 0) costs the coefficient computation
// and one pass over the coefficients.
#pragma once

#include "certmesh/bezier/certainty.hpp"
#include "certmesh/bezier/jacobian.hpp"

#include <functional>
#include <optional>

namespace certmesh {

struct SubdivisionLimits {
  int max_depth = 10;
  std::size_t max_subnets = 50000;
};

struct CertifiedAnswer {
  Certainty answer = Certainty::Undecided;
  std::optional<Bary> witness;        // Fails: a point where the property is violated
  std::optional<Bary> witness_other;  // scaled Jacobian: a point with det > det(witness) / rho
  int depth = 0;                      // deepest subdivision level reached
  std::size_t subnets = 1;            // sub-nets examined
};

CertifiedAnswer validity(const IntegerJacobianNets& nets, const SubdivisionLimits& limits = {});
CertifiedAnswer validity(const BezierTriangle& map, const SubdivisionLimits& limits = {});

// rho <= 0 holds trivially (the scaled Jacobian is never negative); rho > 1 never holds.
CertifiedAnswer scaled_jacobian_at_least(const IntegerJacobianNets& nets, const Rational& rho,
                                         const SubdivisionLimits& limits = {});
CertifiedAnswer scaled_jacobian_at_least(const BezierTriangle& map, const Rational& rho,
                                         const SubdivisionLimits& limits = {});

// The same spread test for a quotient F = Q / det (Q in the q slot, det > 0 on the domain):
// min F >= rho max F, Holds from the termwise bounds min_g and max_g of Q_g / Det_g over
// sub-nets whose Det_g are all > 0 (a convex combination, as in quotient_at_most), Fails
// from exact corner values (F <= 0 somewhere, or min < rho max: witness and witness_other).
// The scaled Jacobian D / w^3 of a rational triangle (quality/rational_certificate.hpp).
CertifiedAnswer quotient_spread_at_least(const IntegerJacobianNets& nets, const Rational& rho,
                                         const SubdivisionLimits& limits = {});

// The termwise test behind mips_at_most, for any measure Q / det that must stay <= c for a
// constant c (Q may be another polynomial in the nets' q slot: envelope/warp_quality.hpp
// puts the MIPS numerator relative to a general domain there). `within(q, det)` is called
// with det > 0 and must decide exactly q <= c det: a half-plane through the origin, so a
// convex combination of passing coefficient pairs passes (convex hull property). Holds:
// det > 0 and Q <= c det everywhere; Fails: a corner coefficient pair violates it.
using QuotientWithin = std::function<bool(const Integer& q, const Integer& det)>;
CertifiedAnswer quotient_at_most(const IntegerJacobianNets& nets, const QuotientWithin& within,
                                 const SubdivisionLimits& limits = {});

// mu < 2 never holds (MIPS >= 2 everywhere); needs nets with Q (integer_jacobian_nets).
CertifiedAnswer mips_at_most(const IntegerJacobianNets& nets, const Rational& mu, const SubdivisionLimits& limits = {});
CertifiedAnswer mips_at_most(const BezierTriangle& map, const Rational& mu, const SubdivisionLimits& limits = {});

}  // namespace certmesh
