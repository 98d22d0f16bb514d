// Failure dumps of `certmesh mesh` (failure_dump.hpp).
#include "failure_dump.hpp"

#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/io/atomic_file.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/io/svg_picture.hpp"

#include <iostream>

namespace certmesh::cli {

namespace {

std::string dump_base(const std::vector<std::string>& outputs) {
  for (const std::string& o : outputs) {
    if (o == "-") continue;
    const std::size_t slash = o.find_last_of('/');
    const std::size_t dot = o.find_last_of('.');
    return dot != std::string::npos && (slash == std::string::npos || dot > slash) ? o.substr(0, dot) : o;
  }
  return "";  // only standard output: no files wanted
}

Mesh triangles_as_mesh(const pipeline::FailureState& state) {
  Mesh m;
  m.order = 1;
  for (std::size_t t = 0; t < state.triangles.size(); ++t) {
    const auto& v = state.triangles[t];
    MeshElement e;
    e.tag = state.corner[t] ? ElementTag::Corner : ElementTag::Curve;
    for (const Point2& p : linear_triangle(v[0], v[1], v[2], 1).net) {
      e.nodes.push_back(m.points.size());
      m.points.push_back(p);
    }
    m.triangles.push_back(std::move(e));
  }
  return m;
}

}  // namespace

void dump_failure(const std::vector<std::string>& outputs, const CurveInput& input, const std::string& message,
                  const pipeline::FailureState* state) {
  const std::string base = dump_base(outputs);
  if (base.empty()) return;
  try {
    io::write_file_atomically(base + ".failure.json", [&](std::ostream& o) { io::write_curve_json(o, input); });
    const Mesh m = state ? triangles_as_mesh(*state) : Mesh{};
    io::MeshPicture pic;
    pic.curves = &input;
    for (const MeshElement& e : m.triangles) pic.fill.push_back(e.tag == ElementTag::Corner ? "#c8a2d8" : "#9cc3ea");
    pic.highlight.assign(m.triangles.size(), "#203050");
    pic.legend.push_back("certmesh mesh gave up" + (state ? " in " + state->step : std::string()) + ": " + message);
    pic.legend.push_back(std::to_string(m.triangles.size()) + " envelope triangles (corner purple, curve blue)");
    io::write_file_atomically(base + ".failure.svg", [&](std::ostream& o) { io::write_mesh_picture(o, m, pic); });
    std::cerr << "certmesh mesh: failure dump: " << base << ".failure.json (the input, re-runnable) and " << base
              << ".failure.svg (the envelopes at the failure)\n";
  } catch (const std::exception& e) {
    std::cerr << "certmesh mesh: could not write the failure dump: " << e.what() << '\n';
  }
}

}  // namespace certmesh::cli
