// One element, certified (verify/element_check.hpp).
#include "certmesh/verify/element_check.hpp"

#include "certmesh/bezier/corner_angles.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/quality/rational_certificate.hpp"

namespace certmesh::verify {

namespace {

// The bounds and claims of element t, after `valid` and `cert` are known, by the tests
// `at_least(rho)` (scaled Jacobian) and `at_most(mu)` (MIPS) of its kind.
template <typename AtLeast, typename AtMost>
void check_bounds(ElementCheck& r, const Mesh& mesh, std::size_t t, const ElementRequest& request,
                  const AtLeast& at_least, const AtMost& at_most) {
  if (r.cert.mips_squared.valid_corners) r.mips_lower = sqrt_lower(r.cert.mips_squared.lower, 20);
  // Rational elements too: weights are positive, so an edge leaves its corner along the
  // direction of its first control leg, as a polynomial edge does (rational_curve.hpp).
  r.angle_cot = smallest_corner_angle_cot(mesh.element(t));
  const MeshElement& e = mesh.triangles[t];
  if (request.rho) r.rho = at_least(*request.rho);
  const bool mu_applies = !element_exempt_from_mu(mesh, t, request.tags_known);
  if (request.mu && mu_applies) r.mu = at_most(*request.mu);
  if (request.check_claims) {
    if (e.sj_lower) r.sj_claim = at_least(*e.sj_lower);
    if (e.mips_upper) r.mips_claim = at_most(*e.mips_upper);
    // Exact, never undecided: the claim holds iff it is at least the true largest cot.
    if (e.angle_lower) r.angle_claim = r.angle_cot && *e.angle_lower >= *r.angle_cot ? Certainty::Holds : Certainty::Fails;
  }
}

// A rational element (quality/rational_certificate.hpp): det J = D / w^3 with w > 0.
ElementCheck check_rational_element(const Mesh& mesh, std::size_t t, const ElementRequest& request) {
  ElementCheck r;
  const RationalBezierTriangle map = mesh.rational_element(t);
  EnclosureOptions options;
  options.limits.max_depth = request.depth;
  r.cert = certify_element(map, options);
  r.valid = r.cert.valid;
  if (r.valid == Certainty::Fails) {
    const CertifiedAnswer a = validity(map, options.limits);
    if (a.witness) {
      const RationalJacobianPolynomials p = rational_jacobian_polynomials(map);
      r.witness = a.witness;
      r.witness_point = evaluate(map, *a.witness);
      r.witness_det = evaluate(p.det, *a.witness) / evaluate(p.weight_cube, *a.witness);
    }
  }
  check_bounds(
      r, mesh, t, request, [&](const Rational& rho) { return scaled_jacobian_at_least(map, rho, options).answer; },
      [&](const Rational& mu) { return mips_at_most(map, mu, options.limits).answer; });
  return r;
}

}  // namespace

ElementCheck check_element(const Mesh& mesh, std::size_t t, const ElementRequest& request) {
  if (mesh.is_rational()) return check_rational_element(mesh, t, request);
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
  check_bounds(
      r, mesh, t, request, [&](const Rational& rho) { return scaled_jacobian_at_least(nets, rho, limits).answer; },
      [&](const Rational& mu) { return mips_at_most(nets, mu, limits).answer; });
  return r;
}

bool element_exempt_from_mu(const Mesh& mesh, std::size_t t, bool tags_known) {
  const MeshElement& e = mesh.triangles[t];
  if (e.sharp_corner) return true;
  return tags_known && !mesh.sharp_corner_known && e.tag == ElementTag::Corner;
}

}  // namespace certmesh::verify
