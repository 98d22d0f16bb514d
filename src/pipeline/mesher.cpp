// The whole algorithm (pipeline/mesher.hpp).
#include "certmesh/pipeline/mesher.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/pipeline/failure.hpp"
#include "certmesh/pipeline/split_crossings.hpp"
#include "certmesh/pipeline/validate.hpp"

#include <chrono>
#include <map>
#include <algorithm>

namespace certmesh::pipeline {

namespace {

long long ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

MeshResult mesh_curves(const CurveInput& input, const MeshOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (input.curves.empty()) throw InputError(input.source_name + ": no curves");
  if (options.rho < 0 || options.rho >= 1)
    throw InputError("rho must be in [0, 1), got " + to_decimal(options.rho, 8));
  if (options.tan_phi <= 0) throw InputError("tan(phi) must be positive");
  if (options.tan_phi_outer && (*options.tan_phi_outer <= 0 || *options.tan_phi_outer > options.tan_phi))
    throw InputError("--tan-phi-outer must be in (0, tan(phi)] = (0, " + to_decimal(options.tan_phi, 8) +
                     "]: bisection only drives the outer angles towards phi and above (Sec. 4.1)");
  if (tan_linear(options) <= 0) throw InputError("--tan-phi-linear must be positive");
  if (tan_linear(options) > kMaxTanLinear)
    throw InputError("the linear mesh angle tan = " + to_decimal(tan_linear(options), 8) +
                     " is above 109/200 (28.6 degrees), where Chew's refinement (step 3) is no longer"
                     " known to terminate; give --tan-phi-linear 109/200 or less (Fig. 26 angles)");
  // Envelopes two apart along a curve are about one envelope apart: a margin of more than
  // one element could never be met, and the bisections would multiply without end.
  if (options.lambda < 0 || options.lambda > 1)
    throw InputError("lambda must be in [0, 1] (the margin in element sizes), got " + to_decimal(options.lambda, 8));
  MeshResult result;
  MeshStats& st = result.stats;
  auto progress = [&](const std::string& s) {
    if (options.progress) options.progress(s);
  };

  CurveNetwork net = build_network(input, options.order);
  st.split_points = split_straight_crossings(net);
  st.merged_duplicates = merge_duplicate_curves(net);
  const std::vector<ZeroAngle> zero_angles = validate_network(net, input.source_name);
  st.input_curves = input.curves.size();
  st.ms_validate = ms_since(start);

  const std::vector<bool> loop_input = loop_curves(input);
  const bool loops = std::find(loop_input.begin(), loop_input.end(), true) != loop_input.end();
  if (!loops && options.box == BoxMode::Refuse)
    throw InputError(input.source_name + ": the curves bound no closed domain (--no-box)");
  st.box_mode = options.box == BoxMode::Force || !loops;
  DomainSides sides;
  if (!st.box_mode) {
    sides = classify_domain_sides(net, loop_input, FaceRules{options.all_faces, options.hole_points, input.source_name});
    if (sides.unenclosed > 0 && options.box == BoxMode::Auto) {
      // "curves not enclosed by any loop get a padded bounding box"
      progress(std::to_string(sides.unenclosed) + " curve pieces are enclosed by no loop");
      st.box_mode = true;
    }
  }
  if (st.box_mode) {
    if (!options.hole_points.empty() || options.all_faces)
      throw InputError(input.source_name + ": --hole and --all-faces need loops that bound the domain, not the padded box");
    sides = all_sides_domain(net);
  }
  progress("validated " + std::to_string(input.curves.size()) + " curves" +
           (st.box_mode ? "; meshing a padded bounding box" : "; meshing the closed domain"));

  const CurveNetwork input_net = net;
  auto envelope_and_assemble = [&](const DomainSides& envelope_sides, const DomainSides& domain) {
    net = input_net;
    auto t = std::chrono::steady_clock::now();
    EnvelopeSet env = build_envelopes(net, options, envelope_sides);
    st.ms_step2 = ms_since(t);  // includes step 1 (corner envelopes), reported separately below
    st.network_curves = net.curves.size();
    st.joints = net.joints.size();
    st.envelopes = env.stats;
    st.curve_envelopes = 0;
    for (const Piece& p : env.pieces) st.curve_envelopes += p.env[0].has_value() + p.env[1].has_value();
    st.corner_envelopes = env.corners.size();
    progress("step 2: " + std::to_string(st.curve_envelopes) + " curve envelopes, " +
             std::to_string(st.corner_envelopes) + " corner envelopes");
    st.assemble = {};
    try {
      result.mesh = assemble_mesh(net, env, domain, options, st.box_mode, st.assemble);
    } catch (const LimitError& e) {
      FailureState state;
      state.step = "steps 3-4 (linear mesh, warping)";
      for (const Piece& p : env.pieces)
        for (const auto& e_side : p.env)
          if (e_side) {
            state.triangles.push_back(e_side->domain);
            state.corner.push_back(false);
          }
      for (const CornerTriangle& c : env.corners) {
        state.triangles.push_back(c.tri.domain);
        state.corner.push_back(true);
      }
      throw MeshLimitError(e.what(), std::move(state));
    }
  };
  try {
    refuse_zero_angles_in_domain(net, zero_angles, sides, input.source_name);
  } catch (const InputError& e) {
    if (!loops || options.box == BoxMode::Force) throw;
    throw InputError(std::string(e.what()) + "; the padded box is meshed because some curves are enclosed by no"
                     " loop (--no-box meshes the loops only)");
  }
  st.zero_angles = zero_angles.size();
  st.bounded_faces = sides.bounded_faces;
  // A curve with the exterior on both sides (in a hole, or outside with --no-box) would
  // silently vanish from the mesh: refuse it, naming the input curves (whole or partly).
  std::map<std::size_t, std::pair<std::size_t, std::size_t>> pieces_outside;  // input -> (outside, all)
  for (std::size_t c = 0; c < sides.side.size(); ++c) {
    auto& [out, all] = pieces_outside[net.curves[c].input_index];
    ++all;
    if (!sides.side[c][0] && !sides.side[c][1]) ++out, ++st.curves_outside;
  }
  std::string outside;
  std::size_t named = 0;
  for (const auto& [input_index, count] : pieces_outside) {
    if (count.first == 0) continue;
    if (++named > 3) continue;
    outside += std::string(outside.empty() ? "" : ", ") + "curve " + std::to_string(input_index) + " (curve_id " +
               std::to_string(input.curves[input_index].id) + (count.first < count.second ? ", partly)" : ")");
  }
  if (named > 0)
    throw InputError(input.source_name + ": " + outside + (named > 3 ? " and others" : "") +
                     (named == 1 ? " lies" : " lie") + " outside the domain (" +
                     (options.box == BoxMode::Refuse ? "in a hole, or outside every loop with --no-box"
                                                     : "in a hole") +
                     "): nothing to mesh there; remove them, or mesh the padded box (--box)");
  st.exterior_sides = sides.exterior_sides;
  try {
    envelope_and_assemble(sides, sides);
  } catch (const SideMismatch& e) {
    // The degree argument behind one-sided envelopes needs the straight envelope edges to
    // bound the same faces as the curves; enveloping both sides always does.
    progress(std::string(e.what()) + "; enveloping both sides of every curve instead");
    st.both_sides_fallback = true;
    // except the two sides facing a zero-angle sector outside the domain: no envelope
    // fits into a sector of angle zero
    DomainSides both = all_sides_domain(input_net);
    for (const ZeroAngle& z : zero_angles) {
      const Joint& j = input_net.joints[z.joint];
      const CurveEnd& e0 = j.ends[z.sector];
      const CurveEnd& e1 = j.ends[(z.sector + 1) % j.ends.size()];
      both.side[e0.curve][e0.at_start ? 0 : 1] = false;  // the sector is Left of e0, Right of e1
      both.side[e1.curve][e1.at_start ? 1 : 0] = false;
    }
    for (const auto& sd : both.side) both.exterior_sides += !sd[0] + !sd[1];
    st.exterior_sides = both.exterior_sides;
    try {
      envelope_and_assemble(both, sides);
    } catch (const SideMismatch& again) {
      throw LimitError(std::string(again.what()) + ", also with envelopes on both sides (next to a zero angle)");
    }
  }
  if (result.mesh.triangles.size() > options.max_elements)
    throw LimitError("the mesh has " + std::to_string(result.mesh.triangles.size()) +
                     " elements, above --max-elements " + std::to_string(options.max_elements));
  result.mesh.params = {{"mu", to_fraction_string(options.mu)},
                        {"rho", to_fraction_string(options.rho)},
                        {"tan_phi", to_fraction_string(options.tan_phi)},
                        {"lambda", to_fraction_string(options.lambda)}};
  st.ms_total = ms_since(start);
  return result;
}

}  // namespace certmesh::pipeline
