// The input preparation of Sec. 3.1 (domain/prepare.hpp).
#include "certmesh/domain/prepare.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/domain/split_crossings.hpp"
#include "certmesh/exact/error.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace certmesh::domain {

namespace {

void tell(const std::function<void(const std::string&)>& progress, const std::string& line) {
  if (progress) progress(line);
}

// Loop mode or the padded box, and the domain sides that follow. True when the box was
// chosen because some curves are enclosed by no loop (not asked for, no lack of loops).
bool decide_sides(PreparedDomain& d, const CurveInput& input, const DomainOptions& options,
                  const std::function<void(const std::string&)>& progress) {
  const std::vector<bool> loop_input = loop_curves(input);
  const bool loops = std::find(loop_input.begin(), loop_input.end(), true) != loop_input.end();
  if (!loops && options.box == BoxMode::Refuse)
    throw InputError(input.source_name + ": the curves bound no closed domain (--no-box)",
                     item_site("--no-box", input.source_name));
  d.box_mode = options.box == BoxMode::Force || !loops;
  bool for_unenclosed = false;
  if (!d.box_mode) {
    d.sides = classify_domain_sides(d.net, input, loop_input,
                                    FaceRules{options.all_faces, options.hole_points, input.source_name, options.fill_rule});
    if (d.sides.unenclosed > 0 && options.box == BoxMode::Auto) {
      // "curves not enclosed by any loop get a padded bounding box"
      tell(progress, std::to_string(d.sides.unenclosed) + " curve pieces are enclosed by no loop");
      d.box_mode = for_unenclosed = true;
    }
  }
  if (d.box_mode) {
    if (!options.hole_points.empty() || options.all_faces)
      throw InputError(input.source_name + ": --hole and --all-faces need loops that bound the domain, not the padded box",
                       item_site(options.all_faces ? "--all-faces" : "--hole", input.source_name));
    d.sides = all_sides_domain(d.net);
  }
  return for_unenclosed;
}

// A curve with the exterior on both sides (in a hole, or outside with --no-box) would
// silently vanish from the mesh: under the nesting rule refuse it, naming the input curves
// (whole or partly). Filled by winding numbers (a drawing), such pieces are what the
// drawing means: a piece between two unfilled areas bounds nothing and is left out.
void refuse_curves_outside(PreparedDomain& d, const CurveInput& input, const DomainOptions& options) {
  std::map<std::size_t, std::pair<std::size_t, std::size_t>> pieces_outside;  // input -> (outside, all)
  for (std::size_t c = 0; c < d.sides.side.size(); ++c) {
    auto& [out, all] = pieces_outside[d.net.curves[c].input_index];
    ++all;
    if (!d.sides.side[c][0] && !d.sides.side[c][1]) ++out, ++d.curves_outside;
  }
  std::set<std::size_t> partly;  // with the aliases: coinciding input curves left out too
  for (std::size_t c = 0; c < d.sides.side.size(); ++c)
    if (!d.sides.side[c][0] && !d.sides.side[c][1]) {
      partly.insert(d.net.curves[c].input_index);
      for (const CurveAlias& al : d.net.curves[c].aliases) partly.insert(al.input_index);
    }
  d.partly_outside.assign(partly.begin(), partly.end());
  if (!input.groups.empty() || options.fill_rule) return;
  std::string outside;
  std::size_t named = 0;
  ErrorSite site = file_site(input.source_name);
  for (const auto& [input_index, count] : pieces_outside) {
    if (count.first == 0) continue;
    site.curves.push_back(input_index);
    if (++named > 3) continue;
    outside += std::string(outside.empty() ? "" : ", ") + "curve " + std::to_string(input_index) + " (curve_id " +
               std::to_string(input.curves[input_index].id) + (count.first < count.second ? ", partly)" : ")");
  }
  if (named > 0)
    throw InputError(input.source_name + ": " + outside + (named > 3 ? " and others" : "") +
                         (named == 1 ? " lies" : " lie") + " outside the domain (" +
                         (options.box == BoxMode::Refuse ? "in a hole, or outside every loop with --no-box"
                                                         : "in a hole") +
                         "): nothing to mesh there; remove them, or mesh the padded box (--box)",
                     std::move(site));
}

}  // namespace

PreparedDomain prepare_domain(const CurveInput& input, const DomainOptions& options,
                              const std::function<void(const std::string&)>& progress) {
  if (input.curves.empty()) throw InputError(input.source_name + ": no curves", file_site(input.source_name));
  PreparedDomain d;
  const std::vector<bool> skip = strokes_outside_fill(input, options);
  for (std::size_t i = 0; i < skip.size(); ++i)
    if (skip[i]) d.skipped_curves.push_back(i);
  if (!d.skipped_curves.empty())
    tell(progress, std::to_string(d.skipped_curves.size()) + " stroke-only curves outside every filled shape left out");
  d.net = build_network(input, options.order, &skip);
  if (d.net.curves.empty()) throw InputError(input.source_name + ": no curves left to mesh", file_site(input.source_name));
  d.split_points = split_straight_crossings(d.net);
  d.merged_duplicates = merge_duplicate_curves(d.net);
  balance_rational_speeds(d.net);
  if (d.net.pieces == PieceWeights::NearUnitEnds) share_joint_weights(d.net, input.source_name);
  d.zero_angles = validate_network(d.net, input.source_name);
  const bool boxed_for_unenclosed = decide_sides(d, input, options, progress);
  tell(progress, "validated " + std::to_string(input.curves.size()) + " curves" +
                     (d.box_mode ? "; meshing a padded bounding box" : "; meshing the closed domain"));
  try {
    refuse_zero_angles_in_domain(d.net, d.zero_angles, d.sides, input.source_name);
  } catch (const InputError& e) {
    // say why the box is meshed when the user did not ask for it
    if (!boxed_for_unenclosed) throw;
    throw InputError(std::string(e.what()) + "; the padded box is meshed because some curves are enclosed by no"
                     " loop (--no-box meshes the loops only)", e.site());
  }
  refuse_curves_outside(d, input, options);
  return d;
}

std::vector<bool> curves_not_required(const CurveInput& input, const DomainOptions& options) {
  std::vector<bool> out(input.curves.size(), false);
  try {
    const PreparedDomain d = prepare_domain(input, options);
    for (std::size_t i : d.skipped_curves) out[i] = true;
    for (std::size_t i : d.partly_outside) out[i] = true;
  } catch (const InputError&) {
    // an input the mesher refuses: every curve's cover is asked, as for any mesh
  }
  return out;
}

std::vector<bool> strokes_outside_fill(const CurveInput& input, const DomainOptions& options) {
  std::vector<bool> outside(input.curves.size(), false);
  if (input.groups.empty()) return outside;
  CurveInput filled;
  filled.source_name = input.source_name;
  filled.groups = input.groups;
  std::vector<std::size_t> strokes;
  for (std::size_t i = 0; i < input.curves.size(); ++i) {
    const std::size_t g = input.curves[i].group;
    if (g < input.groups.size() && input.groups[g].filled) filled.curves.push_back(input.curves[i]);
    else strokes.push_back(i);
  }
  if (filled.curves.empty() || strokes.empty()) return outside;
  CurveNetwork net = build_network(filled, options.order);
  split_straight_crossings(net);
  merge_duplicate_curves(net);
  validate_network(net, input.source_name);
  std::vector<Point2> middles;
  for (std::size_t i : strokes) middles.push_back(evaluate(input.curves[i].curve, input.curves[i].weights, Rational(1, 2)));
  const std::vector<bool> inside = points_in_domain(
      net, filled, loop_curves(filled),
      FaceRules{options.all_faces, options.hole_points, input.source_name, options.fill_rule}, middles);
  for (std::size_t k = 0; k < strokes.size(); ++k) outside[strokes[k]] = !inside[k];
  return outside;
}

DomainSides both_sides_except_zero_sectors(const PreparedDomain& d) {
  // no envelope fits into a sector of angle zero: the two sides facing it get none
  DomainSides both = all_sides_domain(d.net);
  for (const ZeroAngle& z : d.zero_angles) {
    const Joint& j = d.net.joints[z.joint];
    const CurveEnd& e0 = j.ends[z.sector];
    const CurveEnd& e1 = j.ends[(z.sector + 1) % j.ends.size()];
    both.side[e0.curve][e0.at_start ? 0 : 1] = false;  // the sector is Left of e0, Right of e1
    both.side[e1.curve][e1.at_start ? 1 : 0] = false;
  }
  for (const auto& sd : both.side) both.exterior_sides += !sd[0] + !sd[1];
  return both;
}

std::string PreparedDomain::is_valid() const {
  if (sides.side.size() != net.curves.size())
    return "domain sides for " + std::to_string(sides.side.size()) + " curves, the network has " +
           std::to_string(net.curves.size());
  if (std::string why = sides.is_valid(net); !why.empty()) return why;
  for (const ZeroAngle& z : zero_angles) {
    if (z.joint >= net.joints.size() || z.sector >= net.joints[z.joint].ends.size())
      return "a zero angle at a joint sector that does not exist";
    if (!net.sector_is_zero(net.joints[z.joint], z.sector)) return "a recorded zero angle whose sector is not zero";
  }
  if (std::string why = net.is_valid(); !why.empty()) return why;
  for (const ZeroAngle& z : zero_angles) {
    const CurveEnd& e0 = net.joints[z.joint].ends[z.sector];
    if (sides.borders_domain(e0.curve, e0.at_start ? 0 : 1)) return "a zero angle inside the domain";
  }
  if (box_mode)
    for (const auto& s : sides.side)
      if (!s[0] || !s[1]) return "box mode with a curve side outside the domain";
  return {};
}

}  // namespace certmesh::domain
