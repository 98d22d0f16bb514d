// certmesh/verify/element_check.hpp — the certified quality of one element of a mesh read
// from anywhere: what `certmesh verify` reports and what `render` / `stats` colour and count.
//
// Per element (quality/element_certificate.hpp, quality/certified_tests.hpp):
//   valid       det J > 0 everywhere: Holds, Fails (witness: a point of the domain, in
//               barycentrics and mapped, with the exact det J there, which is <= 0) or
//               Undecided at the subdivision depth;
//   cert        certified enclosures of the scaled Jacobian and of max MIPS^2;
//   rho / mu    the requested bounds, tested directly (sharper than the enclosures); mu is
//               not required of elements flagged sharp_corner (FORMATS.md; in a corner
//               sharper than phi, paper Sec. 5.4.1) nor, in files of older writers without
//               the flag (Mesh::sharp_corner_known false), of any element tagged corner;
//   angle       the exact cot of the smallest interior corner angle, recomputed from the
//               control net (bezier/corner_angles.hpp); none where a corner has no
//               interior angle (cross product of the control legs <= 0);
//   claims      the file's own sj_lower / mips_upper / angle_lower (our JSON), re-proven: a
//               refuted claim means the writer certified something false (angle_lower: a
//               cot below the true one claims an angle above the true smallest angle).
// MIPS is relative to the equilateral triangle (2 = similar to it). Paper Sec. 3.3, 5.2.1.
// Rational elements (a mesh with point_weights): the same answers by
// quality/rational_certificate.hpp (validity on the numerator D of det J = D / w^3, degree
// 3n-3; the witness det is D / w^3 there); corner angles as polynomial ones (weights > 0).
#pragma once

#include "certmesh/model/mesh.hpp"
#include "certmesh/quality/element_certificate.hpp"

#include <optional>

namespace certmesh::verify {

struct ElementRequest {
  std::optional<Rational> rho;
  std::optional<Rational> mu;
  bool check_claims = false;
  bool tags_known = false;  // element tags are meaningful (older files: corners exempt)
  int depth = 10;           // adaptive subdivision levels
};

struct ElementCheck {
  Certainty valid = Certainty::Undecided;
  std::optional<Bary> witness;
  std::optional<Point2> witness_point;
  std::optional<Rational> witness_det;  // exact det J at the witness (<= 0)
  ElementCertificate cert;
  std::optional<Rational> mips_lower;   // a value of max MIPS actually approached from below
  std::optional<Rational> angle_cot;    // cot of the smallest corner angle, exact
  std::optional<Certainty> rho, mu, sj_claim, mips_claim, angle_claim;
};

ElementCheck check_element(const Mesh& mesh, std::size_t t, const ElementRequest& request);

// Whether element t is exempt from the MIPS bound mu: flagged sharp_corner, or tagged corner
// in a file without the flags (tags_known: the tags are meaningful).
bool element_exempt_from_mu(const Mesh& mesh, std::size_t t, bool tags_known);

}  // namespace certmesh::verify
