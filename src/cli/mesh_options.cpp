// Implementation of src/cli/mesh_options.hpp.
#include "mesh_options.hpp"

#include "certmesh/exact/decimal.hpp"

namespace certmesh::cli {

const std::set<std::string>& mesh_value_options() {
  static const std::set<std::string> names{"--mu", "--rho", "--order", "--tan-phi", "--tan-phi-outer",
                                           "--tan-phi-linear", "--lambda", "--max-elements", "--max-bisections",
                                           "--hole", "--max-edge", "--max-bits", "--refine", "--time-limit",
                                           "--fill-rule", "--min-angle", "--split"};
  return names;
}

const std::set<std::string>& mesh_flag_options() {
  static const std::set<std::string> names{"--box", "--no-box", "--all-faces", "--repair-handles", "--coarsen",
                                           "--no-coarsen", "--merge-envelopes"};
  return names;
}

pipeline::MeshOptions parse_mesh_options(const Args& args) {
  if (args.flag("--box") && args.flag("--no-box")) throw UsageError("--box and --no-box exclude each other");
  pipeline::MeshOptions opt;
  if (auto v = args.rational("--mu")) opt.mu = *v;
  if (auto v = args.rational("--rho")) opt.rho = *v;
  if (auto v = args.rational("--tan-phi")) opt.tan_phi = *v;
  if (auto v = args.rational("--tan-phi-outer")) opt.tan_phi_outer = *v;
  if (auto v = args.rational("--tan-phi-linear")) opt.tan_phi_linear = *v;
  if (auto v = args.rational("--lambda")) opt.lambda = *v;
  if (auto v = args.rational("--min-angle")) opt.min_angle_degrees = *v;
  if (auto v = args.integer("--order", 1, 12)) opt.order = static_cast<int>(*v);
  if (auto v = args.integer("--max-elements", 1, 1LL << 40)) opt.max_elements = static_cast<std::size_t>(*v);
  if (auto v = args.integer("--max-bisections", 1, 1LL << 40)) opt.max_bisections = static_cast<std::size_t>(*v);
  opt.max_bits = parse_max_bits(args);
  if (auto v = args.rational("--max-edge")) opt.max_edge = *v;
  opt.box = args.flag("--box") ? pipeline::BoxMode::Force
            : args.flag("--no-box") ? pipeline::BoxMode::Refuse
                                    : pipeline::BoxMode::Auto;
  opt.all_faces = args.flag("--all-faces");
  if (args.flag("--coarsen") && args.flag("--no-coarsen")) throw UsageError("--coarsen and --no-coarsen exclude each other");
  opt.coarsen = !args.flag("--no-coarsen");
  opt.merge_envelopes = args.flag("--merge-envelopes");
  if (auto r = args.value("--fill-rule")) {
    if (*r == "nonzero") opt.fill_rule = FillRule::NonZero;
    else if (*r == "evenodd") opt.fill_rule = FillRule::EvenOdd;
    else throw UsageError("--fill-rule is nonzero or evenodd, got '" + *r + "'");
  }
  if (auto r = args.value("--split")) {
    if (*r == "midpoint") opt.split = pipeline::SplitRule::Midpoint;
    else if (*r == "curvature") opt.split = pipeline::SplitRule::Curvature;
    else throw UsageError("--split is midpoint or curvature, got '" + *r + "'");
  }
  for (const std::string& h : args.all("--hole")) {
    const std::size_t comma = h.find(',');
    if (comma == std::string::npos) throw UsageError("--hole needs X,Y, got '" + h + "'");
    try {
      opt.hole_points.emplace_back(parse_rational(h.substr(0, comma)), parse_rational(h.substr(comma + 1)));
    } catch (const std::exception& e) {
      throw UsageError("--hole " + h + ": " + e.what());
    }
  }
  return opt;
}

std::size_t parse_max_bits(const Args& args) {
  return static_cast<std::size_t>(args.integer("--max-bits", 64, 1LL << 24).value_or(static_cast<long long>(kDefaultMaxBits)));
}

unsigned parse_threads(const Args& args, unsigned fallback) {
  if (auto v = args.integer("--threads", 1, 1024)) return static_cast<unsigned>(*v);
  return fallback;
}

std::vector<std::string> mesh_option_arguments(const Args& args) {
  std::vector<std::string> out;
  for (const std::string& name : mesh_value_options())
    for (const std::string& v : args.all(name)) out.push_back(name + "=" + v);
  for (const std::string& name : mesh_flag_options())
    if (args.flag(name)) out.push_back(name);
  return out;
}

}  // namespace certmesh::cli
