// src/pipeline/step4_warp.hpp — (internal) step 4 of Sec. 5.2: every linear triangle of
// the domain becomes an order-n Bézier triangle with certified bounds.
//
//  - A triangle inside an envelope triangle E becomes the Bézier triangle of E's warp map
//    over it (Appendix C sub-triangle extraction); the others are linear, elevated to n.
//  - Certified bounds: free: scaled Jacobian 1, MIPS of the linear triangle; warped: rho
//    (E's scaled Jacobian is certified >= rho by step 2d, and a sub-domain cannot lower
//    min/max det J) and the composition bound s(g o l) <= s(g) s(l) of Sec. 5.4.1 with
//    mu_g (corners: the corner's own compensated limit, step 1; corners exempt from mu:
//    E's own certified warp MIPS bound, and the element is flagged sharp_corner).
//  - curve_edges: each element edge on a curve edge of E, once per input curve lying
//    along it (aliases, domain/network.hpp), with parameters on the input curve.
// Points are stored once (exact positions); element order is the CDT's triangle order.
// The triangles are warped on params.options.threads threads (exact/parallel.hpp) and merged
// in that order, so the mesh does not depend on the thread count.
#pragma once

#include "step3_linear_mesh.hpp"
#include "certmesh/pipeline/observer.hpp"

namespace certmesh::pipeline {

// LimitError beyond --max-elements (counted before any warping), at the time limit, or when
// a control point needs more than --max-bits bits.
Mesh warp_linear_mesh(const LinearMesh& linear, const CurveNetwork& net, const MeshParams& params, ElementStats& stats,
                      const RunObserver& observer);

}  // namespace certmesh::pipeline
