// certmesh/pipeline/validate.hpp — the input assumptions of Sec. 3.1, checked exactly.
//
// Every curve regular (derivative never vanishes), not self-intersecting; two curves meet
// only at shared end points; no zero angle at a joint (two curves leaving a joint in the
// same direction). Each violation is an InputError naming the curves (index and curve_id)
// and the location; "undecided at the depth limit" is reported as such, never guessed.
#pragma once

#include "certmesh/pipeline/network.hpp"

#include <string>

namespace certmesh::pipeline {

void validate_network(const CurveNetwork& net, const std::string& source_name);

}  // namespace certmesh::pipeline
