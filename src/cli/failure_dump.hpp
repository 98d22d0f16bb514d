// src/cli/failure_dump.hpp — (internal to the CLI) when `certmesh mesh` gives up (a limit,
// or an internal error), it leaves beside its first output OUT.ext:
//   OUT.failure.json  the input curves, exact, re-runnable with the same options;
//   OUT.failure.svg   the envelope triangles alive at the failure (corner ones purple,
//                     curve ones blue) under the input curves, with the message.
// These are not the requested outputs (which are never written on failure). With -o - only,
// nothing is dumped.
#pragma once

#include "certmesh/model/curve_input.hpp"
#include "certmesh/pipeline/failure.hpp"

#include <string>
#include <vector>

namespace certmesh::cli {

// Writes the two files (best effort: a dump that cannot be written is reported, never
// thrown) and tells on stderr where they are.
void dump_failure(const std::vector<std::string>& outputs, const CurveInput& input, const std::string& message,
                  const pipeline::FailureState* state);

}  // namespace certmesh::cli
