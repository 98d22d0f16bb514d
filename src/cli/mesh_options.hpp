// src/cli/mesh_options.hpp — (internal to the CLI) the mesher's parameters as options, shared
// by `certmesh mesh` and `certmesh batch` (which hands them on to one `mesh` per input).
//
//   value options  --mu --rho --order --tan-phi --tan-phi-outer --tan-phi-linear --lambda
//                  --max-elements --max-bisections --max-bits --max-edge --hole X,Y
//                  (repeatable), --fill-rule nonzero|evenodd, --split midpoint|curvature; --refine and --time-limit (read by
//                  each command, handed on)
//   flags          --box --no-box --all-faces
//
// Only the parameters of pipeline::MeshOptions (paper Sec. 5.1) are here; the outputs and
// their formats, --check, --arcs-to-cubics and --quiet stay with each command. Every problem
// is a UsageError naming the option (exit 2).
#pragma once

#include "args.hpp"

#include "certmesh/exact/parallel.hpp"
#include "certmesh/pipeline/options.hpp"

#include <set>
#include <string>
#include <vector>

namespace certmesh::cli {

const std::set<std::string>& mesh_value_options();
const std::set<std::string>& mesh_flag_options();

pipeline::MeshOptions parse_mesh_options(const Args& args);

// --threads N (N >= 1; UsageError naming it otherwise), else `fallback`. Not a mesher
// parameter: the output does not depend on it, so batch does not record it with the options.
unsigned parse_threads(const Args& args, unsigned fallback);

// --max-bits B (64 <= B <= 2^24: bits per numerator and denominator of every number read,
// exact/decimal.hpp), else kDefaultMaxBits; shared by mesh, verify and render.
std::size_t parse_max_bits(const Args& args);

// The mesher options present in `args` as arguments for another `certmesh mesh`: "--name=V"
// per value (in the order of the option names, values as given) and "--flag".
std::vector<std::string> mesh_option_arguments(const Args& args);

}  // namespace certmesh::cli
