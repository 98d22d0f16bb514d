// `certmesh convert`: an exact mesh JSON (version 1 or 2) in, the same mesh out as exact
// JSON, Gmsh MSH or VTU (README "Rational meshes in Gmsh MSH and VTU"). The writers are
// those of `certmesh mesh` (mesh_outputs.hpp); nothing is meshed or certified here. For
// rational elements (version 2, per-point weights) MSH and VTU Lagrange nodes are the exact
// rational map F = X / w at the equispaced points, rounded to the nearest binary64
// (io/lagrange_triangle.hpp); VTU Bezier cells carry the poles and "RationalWeights"
// (io/vtk_vtu.hpp).
#include "args.hpp"
#include "command.hpp"
#include "guarded.hpp"
#include "mesh_outputs.hpp"
#include "output_paths.hpp"

#include "certmesh/exact/error.hpp"
#include "certmesh/io/atomic_file.hpp"
#include "certmesh/io/mesh_json.hpp"

#include <iostream>

namespace certmesh::cli {

namespace {

const char* kUsage =
    "usage: certmesh convert IN.json -o OUT.json|OUT.msh|OUT.vtu [-o ...] [--msh-version 2] [--vtk-bezier] [--quiet]\n"
    "Writes the exact mesh JSON IN.json (FORMATS.md; version 2 with per-point \"weights\" too) as the\n"
    "outputs that `certmesh mesh` writes, chosen by extension: .json (or - for stdout) exact JSON,\n"
    ".msh Gmsh MSH 4.1 (2.2 with --msh-version 2), .vtu VTK Lagrange cells (type 69; --vtk-bezier:\n"
    "Bezier cells, type 76, the control points, with \"RationalWeights\"). Coordinates are the\n"
    "binary64 nearest to the exact values. Rational elements as Lagrange nodes (MSH, VTU 69): the\n"
    "exact rational map at the equispaced points, rounded, so the nodes interpolate the exact\n"
    "geometry (nodes of a circular edge lie on the circle to within the rounding); the Lagrange\n"
    "element between them is polynomial, not the exact one. Nothing is certified: run\n"
    "`certmesh verify IN.json` for that. Exit: 0 done, 2 bad input or usage (the message names the\n"
    "file and line; no output file is written).\n";

int run(const std::vector<std::string>& argv) {
  return run_guarded("convert", kUsage, [&]() -> int {
    std::set<std::string> values = output_value_options(), flags = output_flag_options();
    flags.insert({"--help", "--quiet"});
    const Args args(argv, values, flags);
    if (args.flag("--help")) {
      std::cout << kUsage;
      return kOk;
    }
    if (args.positional().size() != 1) throw UsageError("expected one input mesh file (exact mesh JSON)");
    const std::string in = args.positional()[0];
    const auto [outs, formats] = parse_outputs(args);
    check_outputs(outs);

    const Mesh mesh = io::read_mesh_json(in);
    if (const std::string problem = mesh.is_valid(); !problem.empty())
      throw InputError(in + ": not a valid mesh: " + problem);
    check_formats_fit(outs, mesh.order);
    io::OutputGroup all_outputs;  // every -o file, or none
    for (const std::string& o : outs) write_output(o, mesh, formats);
    all_outputs.commit();
    if (!args.flag("--quiet"))
      summary_stream(outs) << "certmesh convert " << in << ": order " << mesh.order << ", " << mesh.triangles.size()
                           << " elements, " << mesh.points.size() << " points"
                           << (mesh.is_rational() ? ", rational (per-point weights)" : "") << '\n';
    return kOk;
  });
}

const Registration reg{"convert", "write an exact mesh JSON as Gmsh MSH, VTU or exact JSON", &run};

}  // namespace

}  // namespace certmesh::cli
