// certmesh/quality/element_certificate.hpp — the per-element certificate written to the
// exact mesh JSON (FORMATS.md `sj_lower`, `mips_upper`) and printed by `certmesh certify`.
//
//   sj_lower    a rational <= the true scaled Jacobian (> 0), or nullopt when no positive
//               lower bound was certified;
//   mips_upper  a rational >= the true max MIPS over the element (relative to the
//               equilateral triangle): the dyadic upper square root (exact/sqrt_bounds.hpp)
//               of the certified MIPS^2 bound; nullopt when MIPS is not bounded/certified.
// Paper Sec. 3.3 (measures), Sec. 5.2.1 (tests), Sec. 5.4 (the guarantees these certify).
#pragma once

#include "certmesh/quality/enclosures.hpp"

namespace certmesh {

struct ElementCertificate {
  Certainty valid = Certainty::Undecided;  // det J > 0 everywhere
  std::optional<Rational> sj_lower;
  std::optional<Rational> mips_upper;
  Enclosure scaled_jacobian;          // [lower, upper]
  MipsSquaredEnclosure mips_squared;  // of max MIPS^2
};

// `sqrt_bits`: precision of the square root (mips_upper - sqrt(bound) <= 2^-bits * max(1, ..)).
ElementCertificate certify_element(const IntegerJacobianNets& nets, const EnclosureOptions& options = {},
                                   int sqrt_bits = 20);
ElementCertificate certify_element(const BezierTriangle& map, const EnclosureOptions& options = {},
                                   int sqrt_bits = 20);

// The certificate from its three parts (shared with rational elements, rational_certificate.hpp).
ElementCertificate assemble_certificate(Certainty valid, Enclosure scaled_jacobian, MipsSquaredEnclosure mips_squared,
                                        int sqrt_bits);

}  // namespace certmesh
