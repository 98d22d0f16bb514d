// The whole algorithm of Sec. 5.2 (pipeline/mesher.hpp).
#include "certmesh/pipeline/mesher.hpp"
#include "certmesh/pipeline/guarantees.hpp"
#include "certmesh/pipeline/min_angle.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "mesh_params.hpp"
#include "step2_loop.hpp"
#include "step3_coarsen.hpp"
#include "step3_linear_mesh.hpp"
#include "step4_warp.hpp"

#include <algorithm>
#include <optional>

namespace certmesh::pipeline {

namespace {

FailureState steps34_failure(const EnvelopeSet& env) {
  FailureState state;
  state.step = "steps 3-4 (linear mesh, warping)";
  for (const Piece& p : env.pieces)
    for (const auto& e : p.env)
      if (e) {
        state.triangles.push_back(e->domain);
        state.corner.push_back(false);
      }
  for (const CornerTriangle& c : env.corners) {
    state.triangles.push_back(c.tri.domain);
    state.corner.push_back(true);
  }
  return state;
}

void count_envelopes(MeshStats& st, const CurveNetwork& net, const EnvelopeSet& env) {
  st.network_curves = net.curves.size();
  st.joints = net.joints.size();
  st.envelopes = env.stats;
  st.curve_envelopes = 0;
  for (const Piece& p : env.pieces) st.curve_envelopes += p.env[0].has_value() + p.env[1].has_value();
  st.corner_envelopes = env.corners.size();
}

// Steps 1-4 with envelopes on `envelope_sides`; nullopt when step 3's face check fails
// (the message is in `mismatch`).
std::optional<Mesh> envelope_and_mesh(const domain::PreparedDomain& prepared, const DomainSides& envelope_sides,
                                      const MeshParams& params, MeshStats& st, RunObserver& obs, std::string& mismatch,
                                      const std::string& source) {
  CurveNetwork net = prepared.net;
  EnvelopeSet env;
  {
    auto timer = obs.time(&StepTimes::steps_1_2);
    env = construct_envelopes(net, envelope_sides, params, obs, source);
  }
  count_envelopes(st, net, env);
  obs.progress("step 2: " + std::to_string(st.curve_envelopes) + " curve envelopes, " +
               std::to_string(st.corner_envelopes) + " corner envelopes");
  st.elements = {};
  try {
    std::optional<LinearMesh> linear;
    {
      auto timer = obs.time(&StepTimes::step3_cdt);
      obs.enter("step 3 (constrained triangulation)");
      LinearMeshOutcome outcome = constrained_linear_mesh(net, env, prepared.sides, prepared.box_mode, st.elements);
      mismatch = outcome.face_mismatch;
      linear = std::move(outcome.mesh);
    }
    if (!linear) return std::nullopt;
    {
      auto timer = obs.time(&StepTimes::step3_refine);
      obs.enter("step 3 (Chew's refinement)");
      refine_linear_mesh(*linear, params, st.elements, obs);
    }
    if (params.options.coarsen) {
      auto timer = obs.time(&StepTimes::step3_coarsen);
      obs.enter("step 3 (coarsening)");
      st.elements.coarsened_vertices = coarsen_linear_mesh(*linear, params, obs);
    }
    auto timer = obs.time(&StepTimes::step4_warp);
    obs.enter("step 4 (warping)");
    return warp_linear_mesh(*linear, net, params, st.elements, obs);
  } catch (const LimitError&) {
    obs.set_failure(steps34_failure(env));
    throw;
  }
}

// An element of a corner envelope that misses mu (guarantees.hpp would refuse the mesh).
bool corner_element_misses_mu(const Mesh& mesh, const Rational& mu) {
  return std::any_of(mesh.triangles.begin(), mesh.triangles.end(),
                     [&](const MeshElement& e) { return e.tag == ElementTag::Corner && misses_mu(e, mu); });
}

void record_preparation(MeshStats& st, const CurveInput& input, const domain::PreparedDomain& d) {
  st.input_curves = input.curves.size();
  st.split_points = d.split_points;
  st.merged_duplicates = d.merged_duplicates;
  st.box_mode = d.box_mode;
  st.zero_angles = d.zero_angles.size();
  st.bounded_faces = d.sides.bounded_faces;
  st.curves_outside = d.curves_outside;
  st.exterior_sides = d.sides.exterior_sides;
  st.skipped_curves = d.skipped_curves.size();
  st.kept_faces = d.sides.kept_faces;
}

MeshResult mesh_without_total_time(const CurveInput& input, const MeshOptions& options, RunObserver& obs) {
  MeshParams params = derive_params(options);  // the options refused before any work on the domain
  std::optional<domain::PreparedDomain> prepared;
  {
    auto timer = obs.time(&StepTimes::validate);
    prepared = domain::prepare_domain(
        input, domain::DomainOptions{options.order, options.box, options.all_faces, options.hole_points, options.fill_rule},
        [&obs](const std::string& s) { obs.progress(s); });
  }
  if (prepared->net.pieces == PieceWeights::NearUnitEnds) params = derive_params(options, true);
  MeshResult result;
  MeshStats& st = result.stats;
  record_preparation(st, input, *prepared);
  std::string mismatch;
  std::optional<Mesh> mesh = envelope_and_mesh(*prepared, prepared->sides, params, st, obs, mismatch, input.source_name);
  std::optional<DomainSides> both;
  if (!mesh) {
    // The degree argument behind one-sided envelopes needs the straight envelope edges to
    // bound the same faces as the curves; enveloping both sides always does.
    obs.progress(mismatch + "; enveloping both sides of every curve instead");
    st.both_sides_fallback = true;
    both = domain::both_sides_except_zero_sectors(*prepared);
    st.exterior_sides = both->exterior_sides;
    mesh = envelope_and_mesh(*prepared, *both, params, st, obs, mismatch, input.source_name);
    if (!mesh) throw LimitError(mismatch + ", also with envelopes on both sides (next to a zero angle)");
  }
  if (corner_element_misses_mu(*mesh, options.mu)) {
    // Step 3's concentric shells can keep a triangle narrower than a corner whose chords,
    // not its tangents, meet below phi: beyond what that corner's warp limit compensates
    // (envelope::corner_chords_sharp). Such corners are shrunk in a second run, so that
    // every mesh that needs no retry stays as it was.
    obs.progress("a corner element missed mu; steps 1-4 again with corners that are sharp by their chords shrunk");
    params.chords_keep_phi = true;
    st.chord_corner_retry = true;
    mesh = envelope_and_mesh(*prepared, both ? *both : prepared->sides, params, st, obs, mismatch, input.source_name);
    if (!mesh) throw LimitError(mismatch + " (steps 1-4 again, corners shrunk)");
  }
  result.mesh = std::move(*mesh);
  if (result.mesh.triangles.size() > options.max_elements)
    throw LimitError("the mesh has " + std::to_string(result.mesh.triangles.size()) +
                         " elements, above --max-elements " + std::to_string(options.max_elements),
                     "--max-elements");
  result.mesh.params = {{"mu", to_fraction_string(options.mu)},
                        {"rho", to_fraction_string(options.rho)},
                        {"tan_phi", to_fraction_string(options.tan_phi)},
                        {"lambda", to_fraction_string(options.lambda)}};
  if (options.max_edge) result.mesh.params["max_edge"] = to_fraction_string(*options.max_edge);
  if (options.coarsen) result.mesh.params["coarsen"] = "1";
  if (options.merge_envelopes) result.mesh.params["merge_envelopes"] = "1";
  if (options.split == SplitRule::Curvature) result.mesh.params["split"] = "curvature";
  result.mesh.params["tan_phi_linear"] = to_fraction_string(params.tan_linear);
  require_mu_away_from_sharp_corners(result.mesh, options.mu);
  require_rho(result.mesh, options.rho);
  if (options.min_angle_degrees) {
    result.mesh.params["min_angle"] = to_fraction_string(*options.min_angle_degrees);
    check_min_angle(result.mesh, *options.min_angle_degrees);
  }
  return result;
}

}  // namespace

MeshResult mesh_curves(const CurveInput& input, const MeshOptions& options, RunObserver& obs) {
  MeshResult result;
  {
    auto total = obs.time(&StepTimes::total);
    result = mesh_without_total_time(input, options, obs);
  }
  result.stats.ms = obs.times();
  return result;
}

MeshResult mesh_curves(const CurveInput& input, const MeshOptions& options) {
  RunObserver observer;
  return mesh_curves(input, options, observer);
}

}  // namespace certmesh::pipeline
