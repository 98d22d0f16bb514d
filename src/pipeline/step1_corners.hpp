// src/pipeline/step1_corners.hpp — (internal) step 1 of Sec. 5.2: virtual bisectors and
// corner envelopes at the joints, and the initial pieces of every curve.
//
//   1a  add_virtual_bisectors: a domain sector in [180 - 2 phi, 4 phi) gets a straight
//       virtual curve inside it (Fig. 10), so that both halves can get corner envelopes.
//   1b  build_corner_envelopes: every domain sector < 4 phi of a joint gets a corner
//       triangle from Algorithm 1 (envelope/corner.hpp), one radius per joint, halved until
//       every corner warp passes (2c, 2d) and fits --max-edge; the curve ends inside the corners become corner
//       pieces, the rest of each curve one ordinary piece.
// shrink_corner is step 2's remedy for a corner piece ("for a corner curve, recompute its
// corner envelope from a halved radius instead").
#pragma once

#include "envelope_set.hpp"
#include "mesh_params.hpp"
#include "certmesh/pipeline/observer.hpp"

namespace certmesh::pipeline {

// Sector k of a joint lies Left of end k's outgoing direction.
bool sector_in_domain(const DomainSides& sides, const Joint& j, std::size_t k);

// Appends the virtual bisectors to net.curves (rebuilding the joints when there are any);
// InputError when no room is found for one. Returns how many were added.
std::size_t add_virtual_bisectors(CurveNetwork& net, const DomainSides& sides, const MeshParams& params);

// Fills the empty `set` (its sides given) with the corner triangles and pieces of a
// network whose virtual bisectors are in place. LimitError when a corner does not reach
// the quality bounds after 200 radius halvings (set then holds the corners built so far).
void build_corner_envelopes(EnvelopeSet& set, const CurveNetwork& net, const MeshParams& params,
                            const RunObserver& observer);

void shrink_corner(EnvelopeSet& set, const CurveNetwork& net, std::size_t joint, const MeshParams& params,
                   const RunObserver& observer);

}  // namespace certmesh::pipeline
