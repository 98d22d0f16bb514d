// src/cli/cmd_verify.cpp — `certmesh verify`: the reference oracle for anyone's high-order
// triangle mesh.
//
//   certmesh verify MESH [--curves IN.json|IN.svg [--arcs-to-cubics]] [--rho R] [--mu M] [--depth D] [--json]
//
// MESH is our exact JSON or Gmsh MSH 2.2/4.1 (io/mesh_reader.hpp). Certified per element
// (src/cli/mesh_quality.hpp): validity with a witness point where det J <= 0, enclosures of
// the scaled Jacobian and of max MIPS, the requested bounds, and the file's own claims
// (sj_lower / mips_upper of our JSON). Mesh-wide: neighbouring elements must have identical
// control points on their shared edge, run in opposite directions (an edge map keyed by the
// exact end points); with --curves every curve_edge must equal the input curve restricted to
// [t0, t1] and elevated to the mesh order, and every curve must be covered by curve_edges.
// Exit: 0 every check holds; 1 some check fails or is undecided; 2 bad input or usage.
#include "args.hpp"
#include "command.hpp"
#include "guarded.hpp"
#include "input_domain.hpp"
#include "mesh_quality.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/io/json.hpp"
#include "certmesh/io/mesh_reader.hpp"

#include <algorithm>
#include <iostream>
#include <map>
#include <sstream>

namespace certmesh::cli {
namespace {

const char* kUsage =
    "usage: certmesh verify MESH [--curves IN.json|IN.svg [--arcs-to-cubics]] [--rho R] [--mu M] [--depth D] [--json]\n"
    "Certifies every element of MESH (certmesh JSON or Gmsh MSH 2.2/4.1): validity (with a\n"
    "witness point where det J <= 0), enclosures of its scaled Jacobian and max MIPS (relative\n"
    "to the equilateral triangle), scaled Jacobian >= R and MIPS <= M (not required of corner\n"
    "elements) when given, the file's own sj_lower/mips_upper claims, identical control points\n"
    "on shared edges, and with --curves exact conformity of curve_edges to the input curves.\n"
    "--depth: subdivision levels (default 10). --json: machine-readable result on stdout.\n"
    "Exit: 0 all checks hold, 1 some check fails or is undecided, 2 bad input.\n";

std::string frac(const Rational& r) { return to_fraction_string(r); }
std::string dec(const Rational& r) { return to_decimal(r, 6); }
std::string q(const std::string& s) { return io::json_quote(s); }
std::string qr(const std::optional<Rational>& r) { return r ? q(frac(*r)) : std::string("null"); }

struct TagSummary {
  std::size_t elements = 0, invalid = 0;
  std::optional<Rational> min_sj;    // smallest certified lower bound (0 for invalid)
  std::optional<Rational> max_mips;  // largest certified upper bound
  bool mips_unbounded = false;       // some element has no finite MIPS bound
};

struct Failure {
  std::size_t element;
  std::string what;
};

struct EdgeCheck {
  std::size_t interior = 0, boundary = 0, mismatched = 0, same_direction = 0, non_manifold = 0;
  std::vector<std::string> problems;
};

EdgeCheck check_shared_edges(const Mesh& mesh) {
  EdgeCheck r;
  struct Use {
    std::size_t t;
    int l;
  };
  std::map<std::pair<Point2, Point2>, std::vector<Use>> edges;
  std::vector<BezierTriangle> nets;
  nets.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    nets.push_back(mesh.element(t));
    for (int l = 0; l < 3; ++l) {
      const int n = nets.back().degree;
      Point2 a = nets.back().net[triangle_corner_index(n, l)], b = nets.back().net[triangle_corner_index(n, (l + 1) % 3)];
      if (b < a) std::swap(a, b);
      edges[{a, b}].push_back({t, l});
    }
  }
  auto note = [&](const std::string& s) {
    if (r.problems.size() < 20) r.problems.push_back(s);
  };
  for (const auto& [key, uses] : edges) {
    if (uses.size() == 1) {
      ++r.boundary;
      continue;
    }
    if (uses.size() > 2) {
      ++r.non_manifold;
      note("edge (" + dec(key.first.x) + ", " + dec(key.first.y) + ")-(" + dec(key.second.x) + ", " +
           dec(key.second.y) + ") is used by " + std::to_string(uses.size()) + " elements");
      continue;
    }
    ++r.interior;
    const auto ea = edge_net(nets[uses[0].t], uses[0].l);
    auto eb = edge_net(nets[uses[1].t], uses[1].l);
    const std::string who = "elements " + std::to_string(uses[0].t) + " (edge " + std::to_string(uses[0].l) +
                            ") and " + std::to_string(uses[1].t) + " (edge " + std::to_string(uses[1].l) + ")";
    if (ea.front() == eb.front()) {
      ++r.same_direction;  // both on the same side of the edge: overlapping or folded
      note(who + " run their shared edge in the same direction (overlap or inconsistent orientation)");
      continue;
    }
    std::reverse(eb.begin(), eb.end());
    if (ea != eb) {
      ++r.mismatched;
      note(who + " share end points but not their edge control points (a gap or overlap)");
    }
  }
  return r;
}

struct CurveCheck {
  std::size_t exact = 0, mismatched = 0, uncovered_curves = 0;
  std::vector<std::string> problems;
};

CurveCheck check_curves(const Mesh& mesh, const CurveInput& input) {
  CurveCheck r;
  auto note = [&](const std::string& s) {
    if (r.problems.size() < 20) r.problems.push_back(s);
  };
  std::vector<std::vector<std::pair<Rational, Rational>>> covered(input.curves.size());
  for (const CurveEdge& ce : mesh.curve_edges) {
    const std::string who = "curve_edge of element " + std::to_string(ce.triangle) + " edge " + std::to_string(ce.edge);
    if (ce.curve >= input.curves.size()) {
      ++r.mismatched;
      note(who + ": curve " + std::to_string(ce.curve) + " is not in the input (" +
           std::to_string(input.curves.size()) + " curves)");
      continue;
    }
    const BezierCurve& c = input.curves[ce.curve].curve;
    const auto range_ok = [](const Rational& t) { return t >= 0 && t <= 1; };
    if (!range_ok(ce.t0) || !range_ok(ce.t1) || ce.t0 == ce.t1 || c.degree() > mesh.order) {
      ++r.mismatched;
      note(who + ": parameters [" + frac(ce.t0) + ", " + frac(ce.t1) + "] or degree " + std::to_string(c.degree()) +
           " do not fit an edge of order " + std::to_string(mesh.order));
      continue;
    }
    const BezierCurve piece = elevate(restrict_to(c, ce.t0, ce.t1), mesh.order);
    const std::vector<Point2> edge = edge_net(mesh.element(ce.triangle), ce.edge);
    if (edge != piece.poles) {
      ++r.mismatched;
      note(who + " differs from curve " + std::to_string(ce.curve) + " on [" + frac(ce.t0) + ", " + frac(ce.t1) + "]");
      continue;
    }
    ++r.exact;
    covered[ce.curve].emplace_back(std::min(ce.t0, ce.t1), std::max(ce.t0, ce.t1));
  }
  for (std::size_t c = 0; c < covered.size(); ++c) {
    auto& iv = covered[c];
    std::sort(iv.begin(), iv.end());
    Rational reach(0);
    for (const auto& [a, b] : iv) {
      if (a > reach) break;
      reach = std::max(reach, b);
    }
    if (reach != 1) {
      ++r.uncovered_curves;
      note("curve " + std::to_string(c) + " (curve_id " + std::to_string(input.curves[c].id) +
           ") is covered by curve_edges only on [0, " + frac(reach) + "]");
    }
  }
  return r;
}

const char* tag_name(const io::MeshFile& f, ElementTag tag) { return f.tags_known ? to_string(tag) : "all"; }

void update(TagSummary& s, const ElementReport& e) {
  ++s.elements;
  if (e.valid != Certainty::Holds) ++s.invalid;
  const Rational sj = e.cert.sj_lower ? *e.cert.sj_lower : Rational(0);
  if (!s.min_sj || sj < *s.min_sj) s.min_sj = sj;
  if (!e.cert.mips_upper) s.mips_unbounded = true;
  else if (!s.max_mips || *e.cert.mips_upper > *s.max_mips) s.max_mips = *e.cert.mips_upper;
}

std::string bary_text(const Bary& b) { return "(" + frac(b[0]) + ", " + frac(b[1]) + ", " + frac(b[2]) + ")"; }

int run(const std::vector<std::string>& argv) {
  return run_guarded("verify", kUsage, [&]() -> int {
    const Args args(argv, {"--curves", "--rho", "--mu", "--depth"}, {"--json", "--help", "--arcs-to-cubics"});
    if (args.flag("--help")) {
      std::cout << kUsage;
      return kOk;
    }
    if (args.positional().size() != 1) throw UsageError("expected one mesh file");
    const std::string path = args.positional()[0];
    QualityRequest req;
    req.rho = args.rational("--rho");
    req.mu = args.rational("--mu");
    req.check_claims = true;
    if (auto d = args.integer("--depth", 0, 24)) req.depth = static_cast<int>(*d);
    const bool json = args.flag("--json");

    const io::MeshFile file = io::read_mesh_any(path);
    req.tags_known = file.tags_known;
    const Mesh& mesh = file.mesh;
    std::optional<CurveInput> curves;
    if (auto c = args.value("--curves")) {
      if (file.format != io::MeshFormat::CertmeshJson)
        throw InputError(path + ": --curves needs curve_edges, which only certmesh JSON meshes carry");
      curves = read_input_domain(*c, args.flag("--arcs-to-cubics")).curves;
    }

    std::map<std::string, TagSummary> per_tag;
    TagSummary all;
    std::size_t undecided_valid = 0, rho_fail = 0, rho_open = 0, mu_fail = 0, mu_open = 0;
    std::size_t claims_ok = 0, claims_refuted = 0, claims_open = 0;
    std::vector<Failure> failures;
    std::ostringstream elements_json;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const ElementReport e = assess_element(mesh, t, req);
      update(all, e);
      update(per_tag[tag_name(file, mesh.triangles[t].tag)], e);
      auto fail = [&](const std::string& s) { failures.push_back({t, s}); };
      if (e.valid == Certainty::Fails) {
        std::string s = "not valid: det J = " + (e.witness_det ? frac(*e.witness_det) : std::string("?")) +
                        " <= 0 at barycentric " + (e.witness ? bary_text(*e.witness) : std::string("?"));
        if (e.witness_point) s += " = point (" + dec(e.witness_point->x) + ", " + dec(e.witness_point->y) + ")";
        fail(s);
      } else if (e.valid == Certainty::Undecided) {
        ++undecided_valid;
        fail("validity undecided at depth " + std::to_string(req.depth));
      }
      if (e.rho == Certainty::Fails) ++rho_fail, fail("scaled Jacobian < " + dec(*req.rho));
      if (e.rho == Certainty::Undecided) ++rho_open, fail("scaled Jacobian >= " + dec(*req.rho) + " undecided");
      if (e.mu == Certainty::Fails) ++mu_fail, fail("MIPS > " + dec(*req.mu));
      if (e.mu == Certainty::Undecided) ++mu_open, fail("MIPS <= " + dec(*req.mu) + " undecided");
      for (const auto& [claim, name, value] :
           {std::tuple{e.sj_claim, "sj_lower", mesh.triangles[t].sj_lower}, std::tuple{e.mips_claim, "mips_upper", mesh.triangles[t].mips_upper}}) {
        if (!claim) continue;
        if (*claim == Certainty::Holds) ++claims_ok;
        else if (*claim == Certainty::Fails) ++claims_refuted, fail(std::string("claimed ") + name + " " + frac(*value) + " is false");
        else ++claims_open, fail(std::string("claimed ") + name + " " + frac(*value) + " undecided");
      }
      if (json) {
        const auto& c = e.cert;
        elements_json << (t ? ",\n" : "\n") << "  {\"element\": " << t << ", \"tag\": " << q(tag_name(file, mesh.triangles[t].tag))
                      << ", \"valid\": " << q(to_string(e.valid));
        if (e.witness) {
          elements_json << ", \"witness\": {\"bary\": [" << q(frac((*e.witness)[0])) << ", " << q(frac((*e.witness)[1]))
                        << ", " << q(frac((*e.witness)[2])) << "], \"point\": [" << q(frac(e.witness_point->x)) << ", "
                        << q(frac(e.witness_point->y)) << "], \"det\": " << q(frac(*e.witness_det)) << "}";
        }
        elements_json << ", \"sj\": [" << q(frac(c.scaled_jacobian.lower)) << ", " << q(frac(c.scaled_jacobian.upper))
                      << "], \"mips\": [" << (e.mips_lower ? q(frac(*e.mips_lower)) : "null") << ", " << qr(c.mips_upper) << "]";
        if (e.rho) elements_json << ", \"rho\": " << q(to_string(*e.rho));
        if (e.mu) elements_json << ", \"mu\": " << q(to_string(*e.mu));
        elements_json << "}";
      }
    }
    const EdgeCheck edges = check_shared_edges(mesh);
    std::optional<CurveCheck> cc;
    if (curves) cc = check_curves(mesh, *curves);

    const std::size_t invalid_proven = all.invalid - undecided_valid;
    const bool pass = all.invalid == 0 && rho_fail + rho_open + mu_fail + mu_open == 0 &&
                      claims_refuted + claims_open == 0 && edges.mismatched + edges.same_direction + edges.non_manifold == 0 &&
                      (!cc || cc->mismatched + cc->uncovered_curves == 0);

    if (json) {
      std::ostream& o = std::cout;
      o << "{\"file\": " << q(path) << ", \"format\": " << q(to_string(file.format)) << ", \"order\": " << mesh.order
        << ", \"elements\": " << mesh.triangles.size() << ", \"points\": " << mesh.points.size()
        << ",\n \"invalid\": " << invalid_proven << ", \"validity_undecided\": " << undecided_valid
        << ", \"min_sj_lower\": " << qr(all.min_sj) << ", \"max_mips_upper\": "
        << (all.mips_unbounded ? std::string("null") : qr(all.max_mips)) << ",\n \"rho\": " << qr(req.rho)
        << ", \"rho_failed\": " << rho_fail << ", \"rho_undecided\": " << rho_open << ", \"mu\": " << qr(req.mu)
        << ", \"mu_failed\": " << mu_fail << ", \"mu_undecided\": " << mu_open << ",\n \"claims_verified\": " << claims_ok
        << ", \"claims_refuted\": " << claims_refuted << ", \"claims_undecided\": " << claims_open
        << ",\n \"edges\": {\"interior\": " << edges.interior << ", \"boundary\": " << edges.boundary
        << ", \"mismatched\": " << edges.mismatched << ", \"same_direction\": " << edges.same_direction
        << ", \"non_manifold\": " << edges.non_manifold << "}";
      if (cc)
        o << ",\n \"curves\": {\"exact\": " << cc->exact << ", \"mismatched\": " << cc->mismatched
          << ", \"uncovered\": " << cc->uncovered_curves << "}";
      o << ",\n \"per_tag\": {";
      bool first = true;
      for (const auto& [tag, s] : per_tag) {
        o << (first ? "" : ", ") << q(tag) << ": {\"elements\": " << s.elements << ", \"invalid\": " << s.invalid
          << ", \"min_sj_lower\": " << qr(s.min_sj) << ", \"max_mips_upper\": "
          << (s.mips_unbounded ? std::string("null") : qr(s.max_mips)) << "}";
        first = false;
      }
      o << "},\n \"pass\": " << (pass ? "true" : "false") << ",\n \"element_results\": [" << elements_json.str() << "]}\n";
    } else {
      std::ostream& o = std::cout;
      o << "certmesh verify " << path << " (" << to_string(file.format) << "): order " << mesh.order << ", "
        << mesh.triangles.size() << " elements, " << mesh.points.size() << " points\n";
      o << "  valid: " << all.elements - all.invalid << " certified, " << invalid_proven << " invalid, "
        << undecided_valid << " undecided (depth " << req.depth << ")\n";
      auto line = [&](const std::string& name, const TagSummary& s) {
        o << "  " << name << ": " << s.elements << " elements, min scaled Jacobian >= "
          << (s.min_sj ? dec(*s.min_sj) : std::string("-")) << ", max MIPS <= "
          << (s.mips_unbounded ? std::string("unbounded") : s.max_mips ? dec(*s.max_mips) : std::string("-")) << '\n';
      };
      line("all", all);
      if (file.tags_known)
        for (const auto& [tag, s] : per_tag) line("tag " + tag, s);
      if (req.rho) o << "  scaled Jacobian >= " << dec(*req.rho) << ": " << rho_fail << " fail, " << rho_open << " undecided\n";
      if (req.mu)
        o << "  MIPS <= " << dec(*req.mu) << (file.tags_known ? " (corner elements exempt)" : "") << ": " << mu_fail
          << " fail, " << mu_open << " undecided\n";
      if (claims_ok + claims_refuted + claims_open > 0)
        o << "  file's own bounds (sj_lower, mips_upper): " << claims_ok << " verified, " << claims_refuted
          << " refuted, " << claims_open << " undecided\n";
      o << "  edges: " << edges.interior << " shared (" << edges.mismatched << " with different control points, "
        << edges.same_direction << " same direction), " << edges.boundary << " boundary, " << edges.non_manifold
        << " non-manifold\n";
      for (const auto& p : edges.problems) o << "    " << p << '\n';
      if (cc) {
        o << "  curves: " << cc->exact << " curve edges exactly on their input curve, " << cc->mismatched
          << " not; " << cc->uncovered_curves << " curves not fully covered\n";
        for (const auto& p : cc->problems) o << "    " << p << '\n';
      }
      const std::size_t shown = std::min<std::size_t>(failures.size(), 20);
      for (std::size_t k = 0; k < shown; ++k) o << "  element " << failures[k].element << ": " << failures[k].what << '\n';
      if (failures.size() > shown) o << "  ... " << failures.size() - shown << " more element findings (--json lists all)\n";
      o << (pass ? "PASS" : "FAIL") << '\n';
    }
    return pass ? kOk : kCheckFailed;
  });
}

const Registration reg{"verify", "certify anyone's high-order triangle mesh (JSON or Gmsh MSH)", &run};

}  // namespace
}  // namespace certmesh::cli
