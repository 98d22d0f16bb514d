// certmesh/quality/rational_certificate.hpp — certified validity, scaled Jacobian and MIPS
// of a rational Bézier triangle F = X / w (bezier/rational_triangle.hpp), by the same
// machinery as polynomial maps (certified_tests.hpp, enclosures.hpp), applied to the
// quotients of bezier/rational_jacobian.hpp:
//
//   valid            D > 0 on the domain (w > 0 there, so det J = D / w^3 > 0): validity on D;
//   MIPS <= mu       (2/sqrt3) Qn / (w D) <= mu: the termwise quotient test of mips_at_most
//                    with Qn in the q slot and w D (elevated) in the det slot;
//   scaled Jacobian  min (D / w^3) / max (D / w^3); certify_element encloses it from two
//                    quotient enclosures (max_quotient_enclosure): max (w^3 / D) in [L1, U1] and
//                    max (D / w^3) in [L2, U2] give  SJ in [1 / (U1 U2), 1 / (L1 L2)]
//                    (L1, L2 exact values at sub-net corners, U1, U2 certified bounds).
//
// With all weights 1 the answers equal the polynomial ones (D = det J, w D = det J, Qn = Q).
// Measures and reference: certified_tests.hpp. This project's extension of paper Sec. 5.2.1.
#pragma once

#include "certmesh/bezier/rational_jacobian.hpp"
#include "certmesh/quality/element_certificate.hpp"

namespace certmesh {

// D; Qn over w D; D over w^3; w^3 over D (bezier/rational_jacobian.hpp).
using RationalQualityNets = RationalQuotientNets;

// Without `with_mips` the mips slot is left empty (what validity and the scaled Jacobian read).
RationalQualityNets rational_quality_nets(const RationalBezierTriangle& t, bool with_mips = true);

CertifiedAnswer validity(const RationalBezierTriangle& t, const SubdivisionLimits& limits = {});
CertifiedAnswer mips_at_most(const RationalBezierTriangle& t, const Rational& mu, const SubdivisionLimits& limits = {});

// [0, 0] when some exact value of D is <= 0 (not valid) or no bound was found.
Enclosure scaled_jacobian_enclosure(const RationalQualityNets& nets, const EnclosureOptions& options = {});

// min (D / w^3) >= rho max (D / w^3) decided on one subdivision of the pair (D, w^3)
// (quotient_spread_at_least of certified_tests.hpp), not from the enclosure above: Holds
// from termwise bounds, Fails from two exact values (witness, witness_other), Undecided
// within the limits otherwise (options.limits; the tolerances are not read). First the
// Bernstein ranges of D and w alone are tried (rational_factor_ranges: D_low w_low^3 >=
// rho D_high w_high^3); a Holds from them has no subdivision (depth 0, one sub-net).
CertifiedAnswer scaled_jacobian_at_least(const RationalBezierTriangle& t, const Rational& rho,
                                         const EnclosureOptions& options = {});
// The same from the factors a caller shares with other tests of the triangle.
CertifiedAnswer scaled_jacobian_at_least(const RationalJacobianFactors& f, const Rational& rho,
                                         const EnclosureOptions& options = {});

ElementCertificate certify_element(const RationalBezierTriangle& t, const EnclosureOptions& options = {},
                                   int sqrt_bits = 20);

}  // namespace certmesh
