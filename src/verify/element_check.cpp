// One element, certified (verify/element_check.hpp).
#include "certmesh/verify/element_check.hpp"

#include "certmesh/bezier/corner_angles.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"

namespace certmesh::verify {

ElementCheck check_element(const Mesh& mesh, std::size_t t, const ElementRequest& request) {
  ElementCheck r;
  const BezierTriangle map = mesh.element(t);
  const IntegerJacobianNets nets = integer_jacobian_nets(map);
  EnclosureOptions options;
  options.limits.max_depth = request.depth;
  const SubdivisionLimits& limits = options.limits;
  r.cert = certify_element(nets, options);
  r.valid = r.cert.valid;
  if (r.valid == Certainty::Fails) {
    const CertifiedAnswer a = validity(nets, limits);
    if (a.witness) {
      r.witness = a.witness;
      r.witness_point = evaluate(map, *a.witness);
      r.witness_det = evaluate(jacobian_polynomials(map).det, *a.witness);
    }
  }
  if (r.cert.mips_squared.valid_corners) r.mips_lower = sqrt_lower(r.cert.mips_squared.lower, 20);
  r.angle_cot = smallest_corner_angle_cot(map);
  const MeshElement& e = mesh.triangles[t];
  if (request.rho) r.rho = scaled_jacobian_at_least(nets, *request.rho, limits).answer;
  const bool mu_applies = !element_exempt_from_mu(mesh, t, request.tags_known);
  if (request.mu && mu_applies) r.mu = mips_at_most(nets, *request.mu, limits).answer;
  if (request.check_claims) {
    if (e.sj_lower) r.sj_claim = scaled_jacobian_at_least(nets, *e.sj_lower, limits).answer;
    if (e.mips_upper) r.mips_claim = mips_at_most(nets, *e.mips_upper, limits).answer;
    // Exact, never undecided: the claim holds iff it is at least the true largest cot.
    if (e.angle_lower) r.angle_claim = r.angle_cot && *e.angle_lower >= *r.angle_cot ? Certainty::Holds : Certainty::Fails;
  }
  return r;
}

bool element_exempt_from_mu(const Mesh& mesh, std::size_t t, bool tags_known) {
  const MeshElement& e = mesh.triangles[t];
  if (e.sharp_corner) return true;
  return tags_known && !mesh.sharp_corner_known && e.tag == ElementTag::Corner;
}

}  // namespace certmesh::verify
