// src/pipeline/step2_merge.hpp — (internal) merging envelope pieces back after step 2
// (paper Sec. 7, "parsimony": fewer curve bisections, hence fewer elements).
//
// Criteria 2b and 2e bisect a piece because of a neighbour: the larger of two overlapping
// envelopes, the piece that bends more at a too narrow gap. Later bisections of the
// neighbours often remove the conflict, and the first bisection is then unnecessary. Such
// a piece kept its envelopes, certified by 2a, 2c and 2d before 2b and 2e looked (step 2
// bisects for a neighbour only in a pass where every alive piece has its envelopes), so it
// can replace its two halves whenever the set with it passes 2b and 2e again:
//
//   round:  every candidate (bisected for a neighbour, both halves alive and unbisected,
//           not tried before) goes in at once, tentatively; 2b runs on all triangles, 2e
//           on the pairs with a tentative triangle (every other pair passed before); each
//           tentative piece in a violation is taken out again (its halves back). Repeated
//           until a round has no violation: the remaining candidates are kept.
//   stage:  rounds until none is left; kept pieces make their parents candidates, so
//           stages repeat until no new candidate appears.
//
// Every piece is tried once, candidates in piece order, and the tests only read: the
// result is deterministic and the same for any thread count. The caller runs step 2's
// loop once more afterwards, which must find nothing to refine.
#pragma once

#include "envelope_set.hpp"
#include "mesh_params.hpp"
#include "step2e_disjoint.hpp"
#include "certmesh/pipeline/observer.hpp"

#include <cstddef>

namespace certmesh::pipeline {

// Merges what it can (see above); returns the number of pieces merged back.
std::size_t merge_pieces(EnvelopeSet& set, DisjointEnvelopes& disjoint, const MeshParams& params,
                         const RunObserver& observer);

}  // namespace certmesh::pipeline
