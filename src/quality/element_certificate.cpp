// quality/element_certificate.hpp.
#include "certmesh/quality/element_certificate.hpp"

#include "certmesh/exact/sqrt_bounds.hpp"

namespace certmesh {

ElementCertificate certify_element(const IntegerJacobianNets& nets, const EnclosureOptions& options, int sqrt_bits) {
  ElementCertificate c;
  c.valid = validity(nets, options.limits).answer;
  c.scaled_jacobian = scaled_jacobian_enclosure(nets, options);
  if (c.scaled_jacobian.lower.sign() > 0) c.sj_lower = c.scaled_jacobian.lower;
  c.mips_squared = max_mips_squared_enclosure(nets, options);
  if (c.mips_squared.valid_corners && c.mips_squared.upper)
    c.mips_upper = sqrt_upper(*c.mips_squared.upper, sqrt_bits);
  return c;
}

ElementCertificate certify_element(const BezierTriangle& map, const EnclosureOptions& options, int sqrt_bits) {
  return certify_element(integer_jacobian_nets(map), options, sqrt_bits);
}

}  // namespace certmesh
