// certmesh/pipeline/guarantees.hpp — the mesher's promise on mu (and rho), checked on the finished mesh
// (paper Sec. 5.4.1; README "Which elements are exempt from mu").
//
// Every element not flagged sharp_corner must carry a certified mips_upper <= mu. Curve and
// free elements meet it by construction; corner elements through their corner's own warp
// limit, or step 4's fallback to the element's own certificate, which is not proven to reach
// mu at every joint. A miss therefore refuses the run instead of writing a mesh whose claim
// `certmesh verify` would refute.
#pragma once

#include "certmesh/model/mesh.hpp"

namespace certmesh::pipeline {

// e is not flagged sharp_corner and its certified MIPS bound is missing or above mu.
bool misses_mu(const MeshElement& e, const Rational& mu);

// InputError (option "--mu") naming the first element that misses_mu; nothing when none does.
void require_mu_away_from_sharp_corners(const Mesh& mesh, const Rational& mu);

// The same for the scaled Jacobian: InputError (option "--rho") naming the first element
// whose certified lower bound is missing or below rho. Envelope elements inherit step 2d's
// bound; free elements are linear (1), except the projective ones beside moved vertices
// (pieces near unit ends, step 4), which carry their own certificate.
void require_rho(const Mesh& mesh, const Rational& rho);

}  // namespace certmesh::pipeline
