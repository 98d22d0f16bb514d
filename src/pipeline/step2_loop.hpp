// src/pipeline/step2_loop.hpp — (internal) steps 1 and 2 of Sec. 5.2 together: corner
// envelopes, then the bisection loop that makes all curve envelopes valid and disjoint.
//
//   step 1: virtual bisectors, corner envelopes, initial pieces      (step1_corners.hpp)
//   repeat
//     2a, 2c, 2d  build the missing curve envelopes                   (step2_criteria.hpp)
//     2b          outer angles          } only when 2a-2d marked nothing
//     2e          disjointness, margin  } (step2e_disjoint.hpp)
//     bisect the marked pieces at t = 1/2, halve the marked joints' corner radii
//   until nothing is marked.
// A LimitError (--max-bisections, a corner that does not converge) leaves the envelope
// triangles alive at that moment in the observer's failure state.
#pragma once

#include "envelope_set.hpp"
#include "mesh_params.hpp"
#include "certmesh/pipeline/observer.hpp"

namespace certmesh::pipeline {

// Adds the virtual bisectors to `net`; the returned set has the alive pieces sorted by
// curve and parameter, each domain side covered by its curve or corner envelope.
// InputError naming `source` when two curves are too close to mesh (step2e_gap.hpp).
EnvelopeSet construct_envelopes(CurveNetwork& net, const DomainSides& sides, const MeshParams& params,
                                RunObserver& observer, const std::string& source = "input");

}  // namespace certmesh::pipeline
