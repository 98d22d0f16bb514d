// Implementation of src/cli/input_domain.hpp.
#include "input_domain.hpp"

#include "certmesh/exact/error.hpp"
#include "certmesh/io/curve_json.hpp"

#include <iostream>

namespace certmesh::cli {

namespace {

InputDomain read_as_given(const std::string& path, bool arcs_to_cubics, std::size_t max_bits) {
  InputDomain d;
  const bool svg = path.size() > 4 && (path.substr(path.size() - 4) == ".svg" || path.substr(path.size() - 4) == ".SVG");
  if (!svg) {
    d.curves = io::read_curve_json(path, max_bits);
    return d;
  }
  io::SvgOptions options;
  options.arcs_to_cubics = arcs_to_cubics;
  d.svg = io::read_svg(path, options);
  for (const auto& note : d.svg->notes) std::cerr << "certmesh: " << path << ": " << note << '\n';
  d.curves = d.svg->curves;
  return d;
}

}  // namespace

InputDomain read_input_domain(const std::string& path, bool arcs_to_cubics, std::size_t max_bits, bool repair_handles,
                              bool rational_allowed) {
  InputDomain d = read_as_given(path, arcs_to_cubics, max_bits);
  if (!rational_allowed || repair_handles) require_polynomial_curves(d.curves);  // before anything looks at the poles alone
  if (!repair_handles) return d;
  d.repairs = domain::repair_degenerate_handles(d.curves);
  if (d.svg) d.svg->curves = d.curves;  // the intersection report sees the repaired curves
  for (const auto& r : d.repairs) std::cerr << "certmesh: " << path << ": repaired handle: " << domain::describe(r) << '\n';
  return d;
}

pipeline::MeshResult mesh_input_domain(const InputDomain& input, const pipeline::MeshOptions& options,
                                       pipeline::RunObserver& observer) {
  try {
    pipeline::MeshResult r = pipeline::mesh_curves(input.curves, options, observer);
    if (input.svg && input.svg->approximated)
      r.mesh.provenance["options.svg_approximated"] = "elliptical arcs/circles replaced by cubic Beziers (--arcs-to-cubics)";
    if (!input.repairs.empty()) {
      std::string all;
      for (const auto& rep : input.repairs) all += (all.empty() ? "" : "; ") + domain::describe(rep);
      r.mesh.provenance["options.repaired_handles"] = all;
    }
    return r;
  } catch (const InputError& e) {
    if (!input.svg) throw;
    std::string message = e.what();
    const std::vector<std::string> report = io::svg_intersection_report(*input.svg);
    if (!report.empty()) {
      message += "\n  SVG elements that intersect:";
      for (const auto& line : report) message += "\n    " + line;
    }
    throw InputError(message);
  }
}

}  // namespace certmesh::cli
