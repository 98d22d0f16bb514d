// src/cli/cmd_verify.cpp — `certmesh verify`: the reference oracle for anyone's high-order
// triangle mesh.
//
//   certmesh verify MESH [--curves IN.json|IN.svg [--arcs-to-cubics] [--repair-handles]] [--rho R] [--mu M] [--depth D] [--json]
//
// MESH is our exact JSON or Gmsh MSH 2.2/4.1 (io/mesh_reader.hpp). Certified per element
// (verify/verify_mesh.hpp): validity with a witness point where det J <= 0, enclosures of
// the scaled Jacobian and of max MIPS, the requested bounds, and the file's own claims
// (sj_lower / mips_upper of our JSON). Mesh-wide: neighbouring elements must have identical
// control points on their shared edge, run in opposite directions (an edge map keyed by the
// exact end points); with --curves every curve_edge must equal the input curve restricted to
// [t0, t1] and elevated to the mesh order, and every curve must be covered by curve_edges.
// MSH files carry no curve_edges: with --curves their line elements (named by the physical
// groups "curve C ..." of io/gmsh_msh.hpp) must lie on their curves within half an ulp of
// each node's binary64, nodes in parameter order, covering each curve end to end, and
// boundary element edges must be line elements (verify/line_conformity.hpp).
// Exit: 0 every check holds; 1 some check fails or is undecided; 2 bad input or usage; 3 a
// number above --max-bits.
#include "args.hpp"
#include "mesh_options.hpp"
#include "command.hpp"
#include "guarded.hpp"
#include "input_domain.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/angle_degrees.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/io/json.hpp"
#include "certmesh/io/mesh_reader.hpp"
#include "certmesh/domain/prepare.hpp"
#include "certmesh/verify/verify_mesh.hpp"

#include <algorithm>
#include <iostream>
#include <map>
#include <sstream>

namespace certmesh::cli {
namespace {

const char* kUsage =
    "usage: certmesh verify MESH [--curves IN.json|IN.svg [--arcs-to-cubics] [--repair-handles]] [--rho R] [--mu M] [--max-edge H] [--depth D] [--threads N] [--max-bits B] [--json]\n"
    "Certifies every element of MESH (certmesh JSON or Gmsh MSH 2.2/4.1): validity (with a\n"
    "witness point where det J <= 0), enclosures of its scaled Jacobian and max MIPS (relative\n"
    "to the equilateral triangle), scaled Jacobian >= R and MIPS <= M (not required of corner\n"
    "elements) when given, the file's own sj_lower/mips_upper claims, identical control points\n"
    "on shared edges, and with --curves exact conformity of curve_edges to the input curves\n"
    "(Gmsh MSH: every line element node is the correct binary64 rounding of a point of its\n"
    "curve \"curve C ...\", nodes in parameter order, lines covering each curve end to end).\n"
    "--max-edge: every element's corners at most H apart (exact distances).\n"
    "--depth: subdivision levels (default 10). --json: machine-readable result on stdout.\n"
    "--threads N: threads for the per-element certificates (default: the hardware's count);\n"
    "the result is the same for every N.\n"
    "--max-bits B: bits allowed per numerator and denominator of a number read from MESH (our\n"
    "JSON) and --curves (default 4096, as for `mesh`; a longer number: exit 3).\n"
    "Exit: 0 all checks hold, 1 some check fails or is undecided, 2 bad input, 3 a limit (--max-bits).\n";

std::string frac(const Rational& r) { return to_fraction_string(r); }
std::string dec(const Rational& r) { return to_decimal(r, 6); }
std::string q(const std::string& s) { return io::json_quote(s); }
std::string qr(const std::optional<Rational>& r) { return r ? q(frac(*r)) : std::string("null"); }

const char* tag_name(const io::MeshFile& f, ElementTag tag) { return f.tags_known ? to_string(tag) : "all"; }

void print_element_json(std::ostream& o, std::size_t t, const char* tag, const verify::ElementCheck& e) {
  const auto& c = e.cert;
  o << (t ? ",\n" : "\n") << "  {\"element\": " << t << ", \"tag\": " << q(tag) << ", \"valid\": " << q(to_string(e.valid));
  if (e.witness) {
    o << ", \"witness\": {\"bary\": [" << q(frac((*e.witness)[0])) << ", " << q(frac((*e.witness)[1])) << ", "
      << q(frac((*e.witness)[2])) << "], \"point\": [" << q(frac(e.witness_point->x)) << ", "
      << q(frac(e.witness_point->y)) << "], \"det\": " << q(frac(*e.witness_det)) << "}";
  }
  o << ", \"sj\": [" << q(frac(c.scaled_jacobian.lower)) << ", " << q(frac(c.scaled_jacobian.upper))
    << "], \"mips\": [" << (e.mips_lower ? q(frac(*e.mips_lower)) : "null") << ", " << qr(c.mips_upper) << "]";
  if (e.rho) o << ", \"rho\": " << q(to_string(*e.rho));
  if (e.mu) o << ", \"mu\": " << q(to_string(*e.mu));
  o << ", \"angle_cot\": " << qr(e.angle_cot) << "}";
}

// The line elements of an MSH file as verify sees them, each naming the input curves of its
// physical groups.
std::vector<verify::LineElement> line_elements(const io::MeshFile& file) {
  std::vector<verify::LineElement> out;
  for (const io::MshLineElement& l : file.lines) {
    verify::LineElement e{"line element " + std::to_string(l.tag) + " (line " + std::to_string(l.line) + ")", {}, l.curve};
    for (const std::string& name : l.physical_names)
      if (const auto c = io::curve_of_group_name(name); c && std::find(e.curves.begin(), e.curves.end(), *c) == e.curves.end())
        e.curves.push_back(*c);
    out.push_back(std::move(e));
  }
  return out;
}

std::string max_mips_json(const verify::QualitySummary& s) {
  return s.mips_unbounded ? std::string("null") : qr(s.max_mips);
}

// The smallest corner angle away from exempt elements (worst: its cot; unknown: some such
// element has no interior angle at a corner) and the histogram of every element's smallest
// corner angle, 5-degree bins by certified lower bounds (geom/angle_degrees.hpp), the last
// count for elements without an interior angle.
struct AngleSummary {
  std::optional<Rational> worst;
  bool unknown = false;
  CertifiedDegreeBins bins{5};
  std::vector<std::size_t> counts;
  std::string degrees() const {  // rounded down, certified
    return worst && !unknown ? to_decimal(cot_angle_degrees_below(*worst, 10), 4) : std::string(worst ? "0" : "-");
  }
};

AngleSummary angle_summary(const io::MeshFile& file, const verify::VerifyReport& r) {
  AngleSummary a;
  a.counts.assign(a.bins.size() + 1, 0);
  for (std::size_t t = 0; t < r.elements.size(); ++t) {
    const std::optional<Rational>& c = r.elements[t].angle_cot;
    ++a.counts[c ? a.bins.bin(*c) : a.bins.size()];
    if (verify::element_exempt_from_mu(file.mesh, t, file.tags_known)) continue;
    if (!c) a.unknown = true;
    else if (!a.worst || *c > *a.worst) a.worst = c;
  }
  return a;
}

void print_json(std::ostream& o, const std::string& path, const io::MeshFile& file, const verify::VerifyOptions& opt,
                const verify::VerifyReport& r) {
  const Mesh& mesh = file.mesh;
  o << "{\"file\": " << q(path) << ", \"format\": " << q(to_string(file.format)) << ", \"order\": " << mesh.order
    << ", \"elements\": " << mesh.triangles.size() << ", \"points\": " << mesh.points.size()
    << ",\n \"invalid\": " << r.invalid << ", \"validity_undecided\": " << r.validity_undecided
    << ", \"min_sj_lower\": " << qr(r.all.min_sj) << ", \"max_mips_upper\": " << max_mips_json(r.all)
    << ",\n \"rho\": " << qr(opt.rho) << ", \"rho_failed\": " << r.rho_failed << ", \"rho_undecided\": " << r.rho_undecided
    << ", \"mu\": " << qr(opt.mu) << ", \"mu_failed\": " << r.mu_failed << ", \"mu_undecided\": " << r.mu_undecided
    << ",\n \"claims_verified\": " << r.claims_verified << ", \"claims_refuted\": " << r.claims_refuted
    << ", \"claims_undecided\": " << r.claims_undecided << ", \"max_edge\": " << qr(opt.max_edge)
    << ", \"size_failed\": " << r.size_failed << ",\n \"edges\": {\"interior\": " << r.edges.interior
    << ", \"boundary\": " << r.edges.boundary << ", \"mismatched\": " << r.edges.mismatched
    << ", \"same_direction\": " << r.edges.same_direction << ", \"non_manifold\": " << r.edges.non_manifold << "}";
  if (r.curves)
    o << ",\n \"curves\": {\"exact\": " << r.curves->exact << ", \"mismatched\": " << r.curves->mismatched
      << ", \"uncovered\": " << r.curves->uncovered_curves << ", \"duplicates\": " << r.curves->duplicates
      << ", \"missing_coincident\": " << r.curves->missing_coincident
      << ", \"overlapping_sides\": " << r.curves->overlapping_sides << ", \"partial_sides\": " << r.curves->partial_sides
      << "}";
  if (r.lines) {
    const verify::LineConformity& l = *r.lines;
    o << ",\n \"lines\": {\"conforming\": " << l.conforming << ", \"failed\": " << l.failed << ", \"undecided\": " << l.undecided
      << ", \"unattributed\": " << l.unattributed << ", \"not_element_edges\": " << l.not_element_edges
      << ", \"boundary_on_lines\": " << l.boundary_on_lines << ", \"boundary_on_box\": " << l.boundary_on_box
      << ", \"boundary_off\": " << l.boundary_off << ", \"uncovered\": " << l.uncovered_curves << ",\n  \"per_curve\": [";
    for (std::size_t k = 0; k < l.per_curve.size(); ++k) {
      const verify::CurveLines& c = l.per_curve[k];
      o << (k ? ", " : "") << "{\"curve\": " << c.curve << ", \"lines\": " << c.lines << ", \"conforming\": " << c.conforming
        << ", \"required\": " << (c.required ? "true" : "false") << ", \"covered\": " << (c.covered ? "true" : "false") << "}";
    }
    o << "],\n  \"problems\": [";
    for (std::size_t k = 0; k < l.problems.size(); ++k) o << (k ? ", " : "") << q(l.problems[k]);
    o << "]}";
  }
  o << ",\n \"area\": " << (r.area ? q(frac(*r.area)) : std::string("null")) << ",\n \"per_tag\": {";
  bool first = true;
  for (const auto& [tag, s] : r.per_tag) {
    o << (first ? "" : ", ") << q(tag) << ": {\"elements\": " << s.elements << ", \"invalid\": " << s.not_valid
      << ", \"min_sj_lower\": " << qr(s.min_sj) << ", \"max_mips_upper\": " << max_mips_json(s) << "}";
    first = false;
  }
  const AngleSummary a = angle_summary(file, r);
  o << "},\n \"min_angle_cot_away_from_corners\": " << (a.unknown ? std::string("null") : qr(a.worst))
    << ", \"min_angle_degrees_away_from_corners\": " << q(a.degrees()) << ", \"angle_histogram_5deg\": [";
  for (std::size_t b = 0; b < a.bins.size(); ++b) o << (b ? ", " : "") << a.counts[b];
  o << "], \"no_interior_angle\": " << a.counts.back();
  o << ",\n \"pass\": " << (r.pass() ? "true" : "false") << ",\n \"element_results\": [";
  for (std::size_t t = 0; t < r.elements.size(); ++t) print_element_json(o, t, tag_name(file, mesh.triangles[t].tag), r.elements[t]);
  o << "]}\n";
}

// Which elements verify exempts from mu (verify/element_check.hpp element_exempt_from_mu).
std::string mu_exemption_note(const io::MeshFile& file) {
  std::size_t flagged = 0;
  for (std::size_t t = 0; t < file.mesh.triangles.size(); ++t)
    flagged += verify::element_exempt_from_mu(file.mesh, t, file.tags_known);
  if (file.tags_known && !file.mesh.sharp_corner_known)
    return "no sharp_corner flags (older file): all " + std::to_string(flagged) + " corner elements exempt";
  return std::to_string(flagged) + " sharp-corner elements exempt";
}

void print_angles(std::ostream& o, const AngleSummary& a) {
  o << "  smallest certified angle away from sharp corners >= " << a.degrees()
    << " degrees\n  smallest corner angle per element (certified, degrees):";
  const auto w = static_cast<std::size_t>(a.bins.width());
  for (std::size_t b = 0; b < a.bins.size(); ++b)
    if (a.counts[b]) o << ' ' << b * w << '-' << (b + 1) * w << ": " << a.counts[b];
  if (a.counts.back()) o << " none: " << a.counts.back();
  o << '\n';
}

void print_text(std::ostream& o, const std::string& path, const io::MeshFile& file, const verify::VerifyOptions& opt,
                const verify::VerifyReport& r) {
  const Mesh& mesh = file.mesh;
  o << "certmesh verify " << path << " (" << to_string(file.format) << "): order " << mesh.order << ", "
    << mesh.triangles.size() << " elements, " << mesh.points.size() << " points\n";
  o << "  valid: " << r.all.elements - r.all.not_valid << " certified, " << r.invalid << " invalid, "
    << r.validity_undecided << " undecided (depth " << opt.depth << ")\n";
  auto line = [&](const std::string& name, const verify::QualitySummary& s) {
    o << "  " << name << ": " << s.elements << " elements, min scaled Jacobian >= "
      << (s.min_sj ? dec(*s.min_sj) : std::string("-")) << ", max MIPS <= "
      << (s.mips_unbounded ? std::string("unbounded") : s.max_mips ? dec(*s.max_mips) : std::string("-")) << '\n';
  };
  line("all", r.all);
  if (file.tags_known)
    for (const auto& [tag, s] : r.per_tag) line("tag " + tag, s);
  if (opt.rho) o << "  scaled Jacobian >= " << dec(*opt.rho) << ": " << r.rho_failed << " fail, " << r.rho_undecided << " undecided\n";
  if (opt.mu)
    o << "  MIPS <= " << dec(*opt.mu) << " (" << mu_exemption_note(file) << "): " << r.mu_failed << " fail, "
      << r.mu_undecided << " undecided\n";
  if (opt.max_edge)
    o << "  corners at most " << dec(*opt.max_edge) << " apart: " << r.size_failed << " elements fail\n";
  if (r.claims_verified + r.claims_refuted + r.claims_undecided > 0)
    o << "  file's own bounds (sj_lower, mips_upper, angle_lower): " << r.claims_verified << " verified, " << r.claims_refuted
      << " refuted, " << r.claims_undecided << " undecided\n";
  o << "  edges: " << r.edges.interior << " shared (" << r.edges.mismatched << " with different control points, "
    << r.edges.same_direction << " same direction), " << r.edges.boundary << " boundary, " << r.edges.non_manifold
    << " non-manifold\n";
  for (const auto& p : r.edges.problems) o << "    " << p << '\n';
  if (r.curves) {
    o << "  curves: " << r.curves->exact << " curve edges exactly on their input curve, " << r.curves->mismatched
      << " not; " << r.curves->uncovered_curves << " curves not fully covered"
      << (r.curves->not_required ? "; " + std::to_string(r.curves->not_required) + " curves left out by the fill (not asked)" : "")
      << (r.curves->duplicates + r.curves->missing_coincident
              ? "; " + std::to_string(r.curves->duplicates) + " entries listed twice for one curve, " +
                    std::to_string(r.curves->missing_coincident) + " missing for a coinciding curve"
              : "")
      << "\n";
    for (const auto& p : r.curves->problems) o << "    " << p << '\n';
  }
  if (r.lines) {
    const verify::LineConformity& l = *r.lines;
    std::size_t covered = 0, required = 0;
    for (const auto& c : l.per_curve) covered += c.required && c.covered, required += c.required;
    o << "  line elements: " << l.conforming << " on their curve within half an ulp (nodes in order), " << l.failed
      << " not, " << l.undecided << " undecided, " << l.unattributed << " naming no input curve, " << l.not_element_edges
      << " not an element edge\n  boundary element edges: " << l.boundary_on_lines << " line elements, " << l.boundary_on_box
      << " on the bounding box, " << l.boundary_off << " neither\n  curves: " << covered << " of " << required
      << " covered end to end by line elements"
      << (required < l.per_curve.size() ? "; " + std::to_string(l.per_curve.size() - required) + " left out by the fill (not asked)" : "")
      << "\n";
    for (const auto& p : l.problems) o << "    " << p << '\n';
  }
  print_angles(o, angle_summary(file, r));
  const std::size_t shown = std::min<std::size_t>(r.findings.size(), 20);
  for (std::size_t k = 0; k < shown; ++k) o << "  element " << r.findings[k].element << ": " << r.findings[k].what << '\n';
  if (r.findings.size() > shown) o << "  ... " << r.findings.size() - shown << " more element findings (--json lists all)\n";
  o << (r.pass() ? "PASS" : "FAIL") << '\n';
}

int run(const std::vector<std::string>& argv) {
  return run_guarded("verify", kUsage, [&]() -> int {
    const Args args(argv, {"--curves", "--rho", "--mu", "--depth", "--max-edge", "--threads", "--max-bits"}, {"--json", "--help", "--arcs-to-cubics", "--repair-handles"});
    if (args.flag("--help")) {
      std::cout << kUsage;
      return kOk;
    }
    if (args.positional().size() != 1) throw UsageError("expected one mesh file");
    const std::string path = args.positional()[0];
    verify::VerifyOptions opt;
    opt.rho = args.rational("--rho");
    opt.mu = args.rational("--mu");
    opt.max_edge = args.rational("--max-edge");
    if (auto d = args.integer("--depth", 0, 24)) opt.depth = static_cast<int>(*d);
    opt.threads = parse_threads(args, default_thread_count());
    const bool json = args.flag("--json");

    const std::size_t max_bits = parse_max_bits(args);
    const io::MeshFile file = io::read_mesh_any(path, max_bits);
    opt.tags_known = file.tags_known;
    std::optional<CurveInput> curves;
    if (auto c = args.value("--curves")) {
      curves = read_input_domain(*c, args.flag("--arcs-to-cubics"), max_bits, args.flag("--repair-handles"), true).curves;
      // MSH line elements are compared with the polynomial curves' points (verify/line_conformity.hpp)
      if (file.format == io::MeshFormat::GmshMsh) require_polynomial_curves(*curves);
      opt.curves = &*curves;
      opt.curves_not_required = domain::curves_not_required(*curves, {});  // as `mesh` leaves them out
    }
    const std::vector<verify::LineElement> lines = line_elements(file);
    if (curves && file.format == io::MeshFormat::GmshMsh) opt.lines = &lines;
    const verify::VerifyReport report = verify::verify_mesh(file.mesh, opt);
    if (json) print_json(std::cout, path, file, opt, report);
    else print_text(std::cout, path, file, opt, report);
    return report.pass() ? kOk : kCheckFailed;
  });
}

const Registration reg{"verify", "certify anyone's high-order triangle mesh (JSON or Gmsh MSH)", &run};

}  // namespace
}  // namespace certmesh::cli
