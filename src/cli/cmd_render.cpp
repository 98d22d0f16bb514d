// src/cli/cmd_render.cpp — `certmesh render`: an SVG picture of a mesh.
//
//   certmesh render MESH -o pic.svg [--color mips|sj|tag] [--envelopes] [--curves IN.json|IN.svg [--arcs-to-cubics]] [--depth D] [--max-bits B]
//
// Elements are drawn with their exact edges (io/svg_picture.hpp) and filled by the certified
// quality (verify/element_check.hpp): --color mips by the MIPS upper bound (2 green, the
// largest bound red), sj by the scaled-Jacobian lower bound (1 green, 0 red), tag by the
// element tag (corner orange, curve blue, free grey). Elements not certified valid are black.
// --envelopes outlines the curve- and corner-envelope elements; --curves draws the input
// curves on top. Default colouring: tag when the file has tags (our JSON), else mips.
#include "args.hpp"
#include "command.hpp"
#include "guarded.hpp"
#include "output_paths.hpp"
#include "input_domain.hpp"
#include "mesh_options.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/atomic_file.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/io/mesh_reader.hpp"
#include "certmesh/io/svg_picture.hpp"
#include "certmesh/verify/element_check.hpp"

#include <iostream>

namespace certmesh::cli {
namespace {

const char* kUsage =
    "usage: certmesh render MESH -o pic.svg [--color mips|sj|tag] [--envelopes] [--curves IN.json|IN.svg [--arcs-to-cubics]] [--depth D] [--max-bits B]\n"
    "Draws MESH (certmesh JSON or Gmsh MSH) with exact curved edges, coloured by certified\n"
    "MIPS, scaled Jacobian or tag; --envelopes outlines envelope elements; --curves draws the\n"
    "input curves on top. --max-bits: as for `mesh` and `verify` (default 4096).\n"
    "Exit: 0 written, 2 bad input, 3 a number above --max-bits.\n";

const char* tag_color(ElementTag t) {
  switch (t) {
    case ElementTag::Corner: return "#f0a050";
    case ElementTag::Curve: return "#8db8ea";
    case ElementTag::Free: return "#e4e4e4";
  }
  return "#e4e4e4";
}

int run(const std::vector<std::string>& argv) {
  return run_guarded("render", kUsage, [&]() -> int {
    const Args args(argv, {"-o", "--color", "--curves", "--depth", "--max-bits"}, {"--envelopes", "--help", "--arcs-to-cubics"});
    if (args.flag("--help")) {
      std::cout << kUsage;
      return kOk;
    }
    if (args.positional().size() != 1) throw UsageError("expected one mesh file");
    const auto out = args.value("-o");
    if (!out) throw UsageError("no output: give -o pic.svg");
    const std::string path = args.positional()[0];
    if (out) check_outputs({*out});
    const std::size_t max_bits = parse_max_bits(args);
    const io::MeshFile file = io::read_mesh_any(path, max_bits);
    const Mesh& mesh = file.mesh;
    const std::string color = args.value("--color").value_or(file.tags_known ? "tag" : "mips");
    if (color != "mips" && color != "sj" && color != "tag")
      throw UsageError("--color must be mips, sj or tag, got " + color);
    if (color == "tag" && !file.tags_known)
      std::cerr << "certmesh render: note: " << path << " has no element tags (Gmsh MSH): all drawn as free\n";
    verify::ElementRequest req;
    if (auto d = args.integer("--depth", 0, 24)) req.depth = static_cast<int>(*d);
    std::optional<CurveInput> curves;
    if (auto c = args.value("--curves")) curves = read_input_domain(*c, args.flag("--arcs-to-cubics"), max_bits, false, true).curves;

    io::MeshPicture pic;
    pic.fill.resize(mesh.triangles.size());
    pic.highlight.resize(mesh.triangles.size());
    std::vector<verify::ElementCheck> reports;
    if (color != "tag")
      for (std::size_t t = 0; t < mesh.triangles.size(); ++t) reports.push_back(verify::check_element(mesh, t, req));
    Rational mips_max(2);
    for (const auto& r : reports)
      if (r.cert.mips_upper && *r.cert.mips_upper > mips_max) mips_max = *r.cert.mips_upper;
    if (mips_max == 2) mips_max = Rational(201, 100);
    std::size_t invalid = 0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const ElementTag tag = mesh.triangles[t].tag;
      if (color == "tag") {
        pic.fill[t] = tag_color(tag);
      } else if (reports[t].valid != Certainty::Holds) {
        pic.fill[t] = "#000000";
        ++invalid;
      } else if (color == "sj") {
        pic.fill[t] = io::color_ramp(1 - reports[t].cert.sj_lower.value_or(Rational(0)));
      } else {
        const auto& m = reports[t].cert.mips_upper;
        pic.fill[t] = m ? io::color_ramp((*m - 2) / (mips_max - 2)) : "#000000";
      }
      if (args.flag("--envelopes") && file.tags_known && tag != ElementTag::Free)
        pic.highlight[t] = tag == ElementTag::Corner ? "#a0108a" : "#1040a0";
    }
    if (curves) pic.curves = &*curves;
    pic.legend.push_back(path + ": " + std::to_string(mesh.triangles.size()) + " elements of order " +
                         std::to_string(mesh.order));
    if (color == "mips")
      pic.legend.push_back("colour: certified max MIPS, 2 green .. " + to_decimal(mips_max, 4) + " red");
    else if (color == "sj")
      pic.legend.push_back("colour: certified min scaled Jacobian, 1 green .. 0 red");
    else
      pic.legend.push_back("colour: tag (corner orange, curve blue, free grey)");
    if (invalid > 0) pic.legend.push_back("black: " + std::to_string(invalid) + " elements not certified valid");
    if (args.flag("--envelopes")) pic.legend.push_back("outlines: curve envelopes blue, corner envelopes purple");
    io::write_file_atomically(*out, [&](std::ostream& o) { io::write_mesh_picture(o, mesh, pic); });
    return kOk;
  });
}

const Registration reg{"render", "draw a mesh as SVG, coloured by certified quality or tag", &run};

}  // namespace
}  // namespace certmesh::cli
