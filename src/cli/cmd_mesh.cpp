// `certmesh mesh`: curve JSON in, certified higher-order mesh out (paper Sec. 5.2).
#include "args.hpp"
#include "command.hpp"
#include "failure_dump.hpp"
#include "guarded.hpp"
#include "input_domain.hpp"  // .svg input
#include "mesh_options.hpp"
#include "mesh_outputs.hpp"
#include "output_paths.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/atomic_file.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/io/json.hpp"
#include "certmesh/io/mesh_json.hpp"
#include "certmesh/geom/angle_degrees.hpp"
#include "certmesh/pipeline/mesher.hpp"
#include "certmesh/pipeline/min_angle.hpp"
#include "certmesh/pipeline/uniform_refinement.hpp"
#include "certmesh/domain/prepare.hpp"
#include "certmesh/verify/verify_mesh.hpp"

#include <iostream>
#include <sstream>

namespace certmesh::cli {

namespace {

const char* kUsage =
    "usage: certmesh mesh IN.json -o OUT.json|OUT.msh|OUT.vtu [-o ...] [--msh-version 2] [--vtk-bezier] [--mu 5] [--rho 0.5] [--order N]\n"
    "         [--tan-phi P/Q] [--tan-phi-outer P/Q] [--tan-phi-linear P/Q] [--lambda 0.2] [--min-angle DEG]\n"
    "         [--max-elements N] [--max-bisections N] [--stats FILE.json] [--box|--no-box]\n"
    "         [--all-faces] [--hole X,Y ...] [--fill-rule nonzero|evenodd] [--max-edge H] [--refine K]\n"
    "         [--no-coarsen] [--merge-envelopes] [--split midpoint|curvature] [--check] [--quiet]\n"
    "         [--max-bits B] [--time-limit SECONDS] [--threads N]\n"
    "Meshes the domain bounded by the curves of IN.json (FORMATS.md) with order-n Bézier\n"
    "triangles, each certified: scaled Jacobian >= rho, MIPS <= mu except in corners sharper\n"
    "than phi that no compensation reaches (mu_phi(corner angle) >= mu, paper Sec. 5.4.1);\n"
    "those elements are flagged sharp_corner in every output. -o - writes the exact JSON to stdout. Exit: 0 done, 2 bad input, 3 limit.\n"
    "IN may be an SVG drawing (IN.svg); --arcs-to-cubics approximates its arcs and circles (without it\n"
    "they are read exactly as rational curves).\n"
    "Rational curves (curve JSON \"RationalBezier\", SVG circles, ellipses and arcs) are meshed\n"
    "exactly: elements along them are rational Bézier triangles (per-point weights, exact mesh\n"
    "JSON version 2), certified like the others. Default order: the largest degree, a rational\n"
    "curve of degree m counting m + 1 (quadratic arcs: 3). --order m (conics at 2) gives the\n"
    "points on rational curves weights near 1 and free elements beside them projective maps;\n"
    "exit 2 where joint weights cannot agree around a loop (arcs of two circles; --order m+1\n"
    "meshes it). Also exit 2: rational curves crossing others (not split yet), leaving a\n"
    "joint in the same direction as another curve (zero angles), --repair-handles.\n"
    "--repair-handles: a handle equal to its end point (not regular) moves by the smallest\n"
    "dyadic offset towards the next control point that keeps the curve valid (recorded in\n"
    "the provenance; give it to `verify --curves` too).\n"
    "The domain: curve JSON by nesting (faces behind an odd number of loops; a face stays a\n"
    "hole only when every curve around it has the domain on its other side); SVG by each\n"
    "shape's fill-rule (winding numbers, nonzero by default; stroke-only shapes are feature\n"
    "curves, skipped outside every filled shape). --fill-rule nonzero|evenodd fills every\n"
    "input by winding numbers (closed oriented contours needed). --all-faces meshes every face\n"
    "inside the loops (inclusions become regions); --hole X,Y makes the face holding (X, Y) a\n"
    "hole (repeatable).\n"
    "Coarsening (default; --no-coarsen turns it off, --coarsen is accepted): after Chew's\n"
    "refinement, Steiner points outside the envelopes are removed where the re-triangulated\n"
    "hole keeps every bound (MIPS <= mu exactly, --max-edge); curve, envelope, boundary and\n"
    "corner vertices never move. Fewer elements, the same certificates (paper Sec. 7).\n"
    "--split curvature: step 2 bisects a curve piece at the dyadic parameter of 1/4, 3/8, 1/2,\n"
    "5/8, 3/4 (of the piece) whose halves' control polygons turn most equally (ties: nearest 1/2;\n"
    "straight pieces: 1/2) instead of at its midpoint (--split midpoint, the default, as the paper).\n"
    "Opt-in; the same certificates either way (bench/README.md \"Split parameters\").\n"
    "--merge-envelopes: after step 2, a curve piece bisected only because of a neighbour (outer\n"
    "angle 2b, overlap/margin 2e) replaces its halves again where 2b and 2e still hold with it;\n"
    "its envelopes were certified before. Opt-in: rarely applies, measured no better\n"
    "(bench/README.md \"Merging envelope pieces\").\n"
    "--tan-phi-linear P/Q: Chew's angle outside the envelopes (Fig. 26's phi_l; those elements\n"
    "are linear triangles, of MIPS at most mu_phi(phi_l) < mu). Default: the smallest that mu\n"
    "allows (fewest elements; 19.9 degrees at mu 5, 9.9 at mu 10); the paper's phi_l = phi is\n"
    "--tan-phi-linear 109/200. Inside envelopes the angles stay >= phi.\n"
    "--min-angle DEG: every element not flagged sharp_corner gets a smallest curved corner angle\n"
    ">= DEG (the angle between the edge tangents at a corner, exact). The phi relation: the\n"
    "linear triangles have angles >= phi (28.59 degrees, or atan(--tan-phi) if smaller) inside\n"
    "the envelopes and >= phi_l outside; a warp g of MIPS <= mu_g turns a corner of angle tau\n"
    "into one >= cot^-1((s cos^2(tau/2) - sin^2(tau/2)/s) / sin tau), s + 1/s = mu_g (paper\n"
    "Appendix E), always <= tau. So DEG < phi is required (refused with exit 2 before any work\n"
    "otherwise, also with a --tan-phi-linear below tan DEG); phi_l is raised to DEG and mu_g\n"
    "lowered until tau = phi gives DEG (more envelope bisections the closer DEG is to phi).\n"
    "Corner envelopes: a non-sharp input corner narrower than DEG is refused in step 1 (exit 2,\n"
    "naming the joint); other corner warps are held to the angle's mu_g and shrunk until their\n"
    "curved angles are >= DEG. Next to a sharp corner the refinement may keep narrower\n"
    "triangles: the exact check after meshing then exits 2 naming the element, nothing written.\n"
    "The summary prints the smallest certified angle (rounded down) in any case.\n"
    ".vtu files hold Lagrange cells (VTK type 69); --vtk-bezier writes Bezier cells (type 76)\n"
    "with the control points instead (--vtk-lagrange is accepted and changes nothing).\n"
    "--max-edge H: every element's corners at most H apart (certified exactly; without it\n"
    "the mesh is graded: fine near the curves, coarse inside). --refine K: split every element\n"
    "K times into 4 exact sub-triangles afterwards (the curves stay exact, certificates are\n"
    "recomputed, never worse than the parent's).\n"
    "Limits (exit 3, with OUT.failure.json/.svg beside the first output): --max-elements\n"
    "(default 5000000; also envelope pieces in step 2 and linear triangles in step 3),\n"
    "--max-bisections (1000000), --max-bits (4096: bits of any input number or constructed\n"
    "coordinate), --time-limit (none). --stats FILE.json: counts, bounds and a separate\n"
    "\"timings\" object, the only part that varies between runs of the same input.\n"
    "--check: before writing, certify the fresh mesh independently (the oracle of\n"
    "`certmesh verify`: every claimed bound, rho, mu away from corners, shared edges, exact\n"
    "curve conformity); any disagreement is an internal error (exit 4), nothing is written.\n"
    "--threads N: threads for the independent work of steps 2 and 4 and of --check (default:\n"
    "the hardware's count); the output files are the same for every N.\n";

std::string dec(const std::optional<Rational>& r) { return r ? to_decimal(*r, 6) : std::string("none"); }

// The smallest certified curved angle (exact cot, pipeline/min_angle.hpp), rounded down.
std::string smallest_angle_line(const Mesh& mesh) {
  const pipeline::SmallestAngle a = pipeline::smallest_angle_away_from_sharp(mesh);
  if (!a.cot) return "smallest certified angle away from sharp corners: no such elements";
  std::string s = "smallest certified angle away from sharp corners >= " +
                  (a.unknown ? std::string("0") : to_decimal(cot_angle_degrees_below(*a.cot, 10), 4)) + " degrees";
  if (a.unknown) s += " (some element has no interior angle at a corner)";
  return s;
}

std::string summary(const std::string& in, const pipeline::MeshResult& r) {
  const auto& s = r.stats;
  const auto& e = s.envelopes;
  const auto& a = s.elements;
  const auto& ms = s.ms;
  std::ostringstream o;
  o << "certmesh mesh " << in << ": order " << r.mesh.order << (s.box_mode ? ", padded box" : ", closed domain") << '\n'
    << "  curves " << s.input_curves << " (network " << s.network_curves << ", joints " << s.joints
    << ", virtual bisectors " << e.virtual_curves << ", crossings split " << s.split_points << ", duplicates merged " << s.merged_duplicates << ")\n"
    << "  faces " << s.bounded_faces << " bounded; curve sides outside the domain (no envelope) " << s.exterior_sides
    << (s.both_sides_fallback ? " (fallback: both sides enveloped)" : "")
    << (s.chord_corner_retry ? " (retry: corners sharp by their chords shrunk)" : "") << "; zero angles outside " << s.zero_angles
    << "; curves outside the domain " << s.curves_outside
    << (s.skipped_curves ? "; stroke-only curves outside the fill, left out " + std::to_string(s.skipped_curves) : "")
    << (s.kept_faces ? "; even faces kept as domain (they hold curves) " + std::to_string(s.kept_faces) : "")
    << '\n'
    << "  envelopes: " << s.curve_envelopes << " curve, " << s.corner_envelopes << " corner; bisections "
    << e.bisections << (r.mesh.params.count("split") ? " (" + std::to_string(e.off_center_splits) + " off the midpoint)" : std::string())
    << ", corner radius halvings " << e.radius_halvings << ", iterations " << e.iterations << ", merged back "
    << e.merged_pieces << '\n'
    << "  bisection causes: no apex " << e.fail_apex << ", scaled Jacobian " << e.fail_sj << ", MIPS "
    << e.fail_mips << ", outer angle " << e.fail_outer_angle << ", overlap/margin " << e.fail_overlap << ", size " << e.fail_size << '\n'
    << "  elements " << a.corner_elements + a.curve_elements + a.free_elements << ": corner " << a.corner_elements << " (sharp "
    << a.sharp_corner_elements << "), curve " << a.curve_elements << ", free " << a.free_elements << "; points "
    << r.mesh.points.size() << ", linear vertices " << a.cdt_vertices + a.steiner_points << " ("
    << a.steiner_points << " Steiner" << (r.mesh.params.count("coarsen") ? ", " + std::to_string(a.coarsened_vertices) + " removed by coarsening" : std::string()) << ")\n"
    << "  time ms: validate " << ms.validate << ", steps 1+2 " << ms.steps_1_2 << " (2a-d " << ms.step2ad
    << ", 2b " << ms.step2b << ", 2e " << ms.step2e << ", merge " << ms.step2_merge << "), 3 cdt " << ms.step3_cdt << " + refine " << ms.step3_refine << " + coarsen " << ms.step3_coarsen
    << ", 4 warp " << ms.step4_warp << ", total " << ms.total << '\n'
    << "  certified: min scaled Jacobian >= " << dec(a.min_sj) << ", max MIPS away from sharp corners <= "
    << dec(a.max_mips_away_from_corners) << ", in sharp corners <= " << dec(a.max_mips_sharp_corners) << '\n'
    << "  " << smallest_angle_line(r.mesh) << '\n'
    << "  max coordinate bit length " << a.max_bits << '\n';
  if (r.mesh.params.count("refine"))
    o << "  --refine " << r.mesh.params.at("refine") << ": " << r.mesh.triangles.size() << " elements, " << r.mesh.points.size()
      << " points (each element split into 4, exactly)\n";
  return o.str();
}

void write_stats(const std::string& path, const std::string& in, const pipeline::MeshResult& r) {
  const auto& s = r.stats;
  const auto& e = s.envelopes;
  const auto& a = s.elements;
  const auto& ms = s.ms;
  auto q = [](const std::optional<Rational>& x) { return x ? io::json_quote(to_fraction_string(*x)) : std::string("null"); };
  const pipeline::SmallestAngle min_angle = pipeline::smallest_angle_away_from_sharp(r.mesh);
  io::write_file_atomically(path, [&](std::ostream& o) {
    o << "{\"input\": " << io::json_quote(in) << ", \"order\": " << r.mesh.order
      << ", \"box_mode\": " << (s.box_mode ? "true" : "false") << ",\n"
      << " \"curves\": " << s.input_curves << ", \"network_curves\": " << s.network_curves
      << ", \"joints\": " << s.joints << ", \"virtual_bisectors\": " << e.virtual_curves
      << ", \"split_points\": " << s.split_points << ", \"merged_duplicates\": " << s.merged_duplicates << ",\n"
      << " \"bounded_faces\": " << s.bounded_faces << ", \"exterior_sides\": " << s.exterior_sides
      << ", \"both_sides_fallback\": " << (s.both_sides_fallback ? "true" : "false")
      << ", \"chord_corner_retry\": " << (s.chord_corner_retry ? "true" : "false")
      << ", \"zero_angles\": " << s.zero_angles << ", \"curves_outside\": " << s.curves_outside << ",\n"
      << " \"curve_envelopes\": " << s.curve_envelopes << ", \"corner_envelopes\": " << s.corner_envelopes
      << ", \"bisections\": " << e.bisections << ", \"off_center_splits\": " << e.off_center_splits
      << ", \"radius_halvings\": " << e.radius_halvings << ", \"merged_pieces\": " << e.merged_pieces << ",\n"
      << " \"elements\": " << r.mesh.triangles.size() << ", \"corner_elements\": " << a.corner_elements
      << ", \"sharp_corner_elements\": " << a.sharp_corner_elements << ", \"curve_elements\": "
      << a.curve_elements << ", \"free_elements\": " << a.free_elements << ", \"points\": " << r.mesh.points.size()
      << ",\n \"timings\": {\"validate\": " << ms.validate << ", \"steps_1_2\": " << ms.steps_1_2 << ", \"1\": " << ms.step1
      << ", \"2a_d\": "
      << ms.step2ad << ", \"2b\": " << ms.step2b << ", \"2e\": " << ms.step2e << ", \"2_merge\": " << ms.step2_merge << ", \"3_cdt\": " << ms.step3_cdt
      << ", \"3_refine\": " << ms.step3_refine << ", \"3_coarsen\": " << ms.step3_coarsen << ", \"4_warp\": " << ms.step4_warp << ", \"total\": " << ms.total
      << "},\n \"min_sj\": " << q(a.min_sj) << ", \"max_mips_away_from_corners\": "
      << q(a.max_mips_away_from_corners) << ", \"max_mips_sharp_corners\": " << q(a.max_mips_sharp_corners)
      << ", \"max_bits\": " << a.max_bits << ",\n \"min_angle_cot_away_from_corners\": "
      << q(min_angle.unknown ? std::nullopt : min_angle.cot) << "}\n";
  });
}

// The order the mesh will have: --order, else the largest input degree (domain/network.hpp).
int effective_order(const CurveInput& input, int order) { return order > 0 ? order : default_order(input); }

// The oracle on the mesher's own output: a disagreement is a bug of the mesher.
void check_fresh_mesh(const Mesh& mesh, const CurveInput& input, const pipeline::MeshOptions& opt) {
  verify::VerifyOptions vo;
  vo.rho = opt.rho;
  vo.mu = opt.mu;
  vo.max_edge = opt.max_edge;
  vo.threads = opt.threads;
  vo.curves = &input;
  vo.curves_not_required = domain::curves_not_required(input, {opt.order, opt.box, opt.all_faces, opt.hole_points, opt.fill_rule});
  const verify::VerifyReport report = verify::verify_mesh(mesh, vo);
  if (report.pass()) return;
  std::string first = !report.findings.empty() ? "element " + std::to_string(report.findings.front().element) + ": " +
                                                      report.findings.front().what
                      : !report.edges.problems.empty() ? report.edges.problems.front()
                      : report.curves && !report.curves->problems.empty() ? report.curves->problems.front()
                                                                          : std::string("?");
  throw std::logic_error("--check: the fresh mesh fails its independent certification (" +
                         std::to_string(report.findings.size()) + " element findings; first: " + first +
                         "); nothing written");
}

int run(const std::vector<std::string>& argv) {
  return run_guarded("mesh", kUsage, [&]() -> int {
    std::set<std::string> values = mesh_value_options(), flags = mesh_flag_options();  // shared with batch
    values.insert({"--stats", "--threads"});
    flags.insert({"--quiet", "--help", "--arcs-to-cubics", "--check"});
    values.merge(output_value_options());  // -o, --msh-version (mesh_outputs.hpp, shared with convert)
    flags.merge(output_flag_options());
    const Args args(argv, values, flags);
    if (args.flag("--help")) {
      std::cout << kUsage;
      return kOk;
    }
    if (args.positional().size() != 1) throw UsageError("expected one input file");
    const std::string in = args.positional()[0];
    const auto [outs, formats] = parse_outputs(args);
    pipeline::MeshOptions opt = parse_mesh_options(args);  // mesh_options.hpp, shared with batch
    opt.threads = parse_threads(args, default_thread_count());
    const int refine = static_cast<int>(args.integer("--refine", 0, 12).value_or(0));
    const bool quiet = args.flag("--quiet");
    pipeline::RunObserver observer;
    if (!quiet) observer = pipeline::RunObserver([](const std::string& s) { std::cerr << "  .. " << s << '\n'; });
    if (auto v = args.integer("--time-limit", 1, 1LL << 31)) observer.set_time_limit(*v);
    std::vector<std::string> all_paths = outs;
    if (auto s = args.value("--stats")) all_paths.push_back(*s);
    check_outputs(all_paths);

    // IN.svg: read by io/svg_input.hpp (--arcs-to-cubics approximates arcs; refusals name SVG elements).
    const InputDomain input =
        read_input_domain(in, args.flag("--arcs-to-cubics"), opt.max_bits, args.flag("--repair-handles"), true);
    check_formats_fit(outs, effective_order(input.curves, opt.order));
    pipeline::MeshResult r;
    try {
      r = mesh_input_domain(input, opt, observer);
    } catch (const LimitError& e) {
      dump_failure(outs, input.curves, e.what(), observer.failure() ? &*observer.failure() : nullptr);
      throw;
    } catch (const std::logic_error& e) {  // an internal error: exit 4 from main.cpp
      dump_failure(outs, input.curves, e.what(), nullptr);
      throw;
    }
    if (refine > 0) {
      r.mesh = pipeline::refine_uniformly(r.mesh, refine, opt.max_elements, opt.quality_depth, &input.curves);
      r.mesh.params["refine"] = std::to_string(refine);
      // The children's new corners have angles of their own: --min-angle is checked again.
      if (opt.min_angle_degrees) pipeline::check_min_angle(r.mesh, *opt.min_angle_degrees);
    }
    if (args.flag("--check")) check_fresh_mesh(r.mesh, input.curves, opt);
    io::record_input_provenance(r.mesh, in);
    io::OutputGroup all_outputs;  // every -o and --stats file, or none
    for (const auto& o : outs) write_output(o, r.mesh, formats);
    if (auto s = args.value("--stats")) write_stats(*s, in, r);
    all_outputs.commit();
    if (!quiet) summary_stream(outs) << summary(in, r);
    return kOk;
  });
}

const Registration reg{"mesh", "mesh a curve domain with certified higher-order triangles", &run};

}  // namespace

}  // namespace certmesh::cli
