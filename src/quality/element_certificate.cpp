// quality/element_certificate.hpp.
#include "certmesh/quality/element_certificate.hpp"

#include "certmesh/exact/sqrt_bounds.hpp"

namespace certmesh {

ElementCertificate certify_element(const IntegerJacobianNets& nets, const EnclosureOptions& options, int sqrt_bits) {
  return assemble_certificate(validity(nets, options.limits).answer, scaled_jacobian_enclosure(nets, options),
                              max_mips_squared_enclosure(nets, options), sqrt_bits);
}

ElementCertificate assemble_certificate(Certainty valid, Enclosure scaled_jacobian, MipsSquaredEnclosure mips_squared,
                                        int sqrt_bits) {
  ElementCertificate c;
  c.valid = valid;
  c.scaled_jacobian = std::move(scaled_jacobian);
  if (c.scaled_jacobian.lower.sign() > 0) c.sj_lower = c.scaled_jacobian.lower;
  c.mips_squared = std::move(mips_squared);
  if (c.mips_squared.valid_corners && c.mips_squared.upper)
    c.mips_upper = sqrt_upper(*c.mips_squared.upper, sqrt_bits);
  return c;
}

ElementCertificate certify_element(const BezierTriangle& map, const EnclosureOptions& options, int sqrt_bits) {
  return certify_element(integer_jacobian_nets(map), options, sqrt_bits);
}

}  // namespace certmesh
