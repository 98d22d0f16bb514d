// certmesh/pipeline/guarantees.hpp — the mesher's promise on mu, checked on the finished mesh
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

// InputError (option "--mu") naming the first element outside sharp corners whose certified
// MIPS bound is missing or above mu; nothing when all hold.
void require_mu_away_from_sharp_corners(const Mesh& mesh, const Rational& mu);

}  // namespace certmesh::pipeline
