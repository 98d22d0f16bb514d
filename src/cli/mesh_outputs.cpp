// Implementation of src/cli/mesh_outputs.hpp.
#include "mesh_outputs.hpp"

#include "certmesh/io/gmsh_msh.hpp"
#include "certmesh/io/lagrange_triangle.hpp"
#include "certmesh/io/mesh_json.hpp"
#include "certmesh/io/vtk_vtu.hpp"

#include <iostream>

namespace certmesh::cli {
namespace {

std::string extension(const std::string& path) {
  auto dot = path.rfind('.');
  return dot == std::string::npos ? std::string() : path.substr(dot);
}

UsageError unknown_extension(const std::string& path) {
  return UsageError("output " + path + ": unknown extension (use .json, .msh or .vtu)");
}

}  // namespace

std::set<std::string> output_value_options() { return {"-o", "--msh-version"}; }
std::set<std::string> output_flag_options() { return {"--vtk-bezier", "--vtk-lagrange"}; }

OutputRequest parse_outputs(const Args& args) {
  OutputRequest request;
  request.paths = args.all("-o");
  if (request.paths.empty()) throw UsageError("no output: give -o OUT.json (or -o - for stdout)");
  for (const std::string& o : request.paths) {
    const std::string ext = extension(o);
    if (!(o == "-" || ext == ".json" || ext == ".msh" || ext == ".vtu")) throw unknown_extension(o);
  }
  OutputFormats& formats = request.formats;
  if (auto v = args.integer("--msh-version", 2, 4)) {
    if (*v == 3) throw UsageError("--msh-version is 2 or 4 (MSH 2.2 or 4.1)");
    formats.msh_version = static_cast<int>(*v);
  }
  if (args.flag("--vtk-bezier") && args.flag("--vtk-lagrange"))
    throw UsageError("--vtk-bezier and --vtk-lagrange exclude each other");
  formats.vtk_bezier = args.flag("--vtk-bezier");  // --vtk-lagrange: the default, kept for old scripts
  return request;
}

std::ostream& summary_stream(const std::vector<std::string>& paths) {
  for (const std::string& p : paths)
    if (p == "-") return std::cerr;
  return std::cout;
}

void check_formats_fit(const std::vector<std::string>& outs, int order) {
  for (const std::string& o : outs) {
    const std::string ext = extension(o);
    if ((ext == ".msh" || ext == ".vtu") && order > io::kMaxLagrangeOrder)
      throw UsageError("output " + o + ": " + (ext == ".msh" ? "Gmsh MSH" : "VTU") + " triangles go up to order " +
                       std::to_string(io::kMaxLagrangeOrder) + ", the mesh would have order " + std::to_string(order));
  }
}

void write_output(const std::string& path, const Mesh& mesh, const OutputFormats& formats) {
  const std::string ext = extension(path);
  if (path == "-" || ext == ".json") {
    io::write_mesh_json_file(path, mesh);
  } else if (ext == ".msh") {
    io::MshWriteOptions mo;
    mo.version = formats.msh_version;
    io::write_msh_file(path, mesh, mo);
  } else if (ext == ".vtu") {
    io::write_vtu_file(path, mesh, formats.vtk_bezier ? io::VtkCellKind::Bezier : io::VtkCellKind::Lagrange);
  } else {
    throw unknown_extension(path);
  }
}

}  // namespace certmesh::cli
