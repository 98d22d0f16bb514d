// src/cli/input_domain.hpp — (internal to the CLI) the input of `certmesh mesh`: a curve JSON
// file, or an SVG drawing when the name ends in .svg (io/svg_input.hpp).
//
// For SVG: the reader's notes (skipped elements, approximations) go to stderr; when arcs were
// approximated (--arcs-to-cubics) the mesh's provenance says so ("options.svg_approximated"),
// because the meshed domain is then not exactly the drawing's; when the mesher refuses the
// domain (crossing or touching curves), its message is followed by the intersection report
// naming the SVG elements concerned.
#pragma once

#include "certmesh/domain/repair_handles.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/io/svg_input.hpp"
#include "certmesh/pipeline/mesher.hpp"

#include <optional>
#include <string>

namespace certmesh::cli {

struct InputDomain {
  CurveInput curves;
  std::optional<io::SvgReadResult> svg;  // set for .svg input
  std::vector<domain::HandleRepair> repairs;  // with --repair-handles (domain/repair_handles.hpp)
};

// max_bits: the bit limit of every number read (exact/decimal.hpp); SVG numbers use the default.
// repair_handles: degenerate handles are repaired (and the repairs recorded, and noted on
// stderr), the same for `mesh` and `verify --curves`.
// rational_allowed: rational curves are kept (verify: conformity is decided for them);
// otherwise, and with repair_handles (which looks at the poles alone), they are refused.
InputDomain read_input_domain(const std::string& path, bool arcs_to_cubics, std::size_t max_bits = kDefaultMaxBits,
                              bool repair_handles = false, bool rational_allowed = false);

pipeline::MeshResult mesh_input_domain(const InputDomain& input, const pipeline::MeshOptions& options,
                                       pipeline::RunObserver& observer);

}  // namespace certmesh::cli
