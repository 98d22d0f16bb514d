// src/cli/mesh_outputs.hpp — (internal to the CLI) the mesh output files that `mesh` and
// `convert` write: the format is chosen by the extension of each -o path (".json" or "-":
// exact mesh JSON, ".msh": Gmsh MSH, ".vtu": VTK XML), with the options that shape them
// (--msh-version 2|4, --vtk-bezier / --vtk-lagrange). Every check runs before any work, so
// that a bad -o fails in milliseconds: UsageError (exit 2) naming the path or option.
#pragma once

#include "args.hpp"

#include "certmesh/model/mesh.hpp"

#include <iosfwd>
#include <set>
#include <string>
#include <vector>

namespace certmesh::cli {

struct OutputFormats {
  int msh_version = 4;     // 4 (MSH 4.1) or 2 (MSH 2.2)
  bool vtk_bezier = false;  // .vtu: Bezier cells (type 76) instead of Lagrange (type 69)
};

// The options above, for Args (values: "-o", "--msh-version"; flags: the two VTK ones).
std::set<std::string> output_value_options();
std::set<std::string> output_flag_options();

// The -o paths (at least one, each with a known extension) and the format options.
struct OutputRequest {
  std::vector<std::string> paths;
  OutputFormats formats;
};
OutputRequest parse_outputs(const Args& args);

// Where a command's summary goes: standard output, or standard error when an output is "-".
std::ostream& summary_stream(const std::vector<std::string>& paths);

// Gmsh and VTK triangle cells exist up to order io::kMaxLagrangeOrder: refuse a .msh or
// .vtu output of a mesh of higher order.
void check_formats_fit(const std::vector<std::string>& outs, int order);

// Writes one output atomically (io/atomic_file.hpp), the format by the path's extension.
void write_output(const std::string& path, const Mesh& mesh, const OutputFormats& formats);

}  // namespace certmesh::cli
