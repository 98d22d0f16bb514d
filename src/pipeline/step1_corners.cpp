// Step 1 of Sec. 5.2 (src/pipeline/step1_corners.hpp).
#include "step1_corners.hpp"

#include "certmesh/bezier/corner_angles.hpp"
#include "certmesh/bezier/curve_intersection.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/envelope/corner.hpp"
#include "certmesh/envelope/virtual_bisector.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/angle_degrees.hpp"

#include <algorithm>
#include <stdexcept>

namespace certmesh::pipeline {

namespace {

std::string approx(const Point2& p) { return "(" + to_decimal(p.x, 8) + ", " + to_decimal(p.y, 8) + ")"; }

bool sector_below(const CurveNetwork& net, const Joint& j, std::size_t k, const RationalAngle& a) {
  if (net.sector_is_full_turn(j, k)) return false;
  const Point2 u = net.outgoing_tangent(j.ends[k]);
  const Point2 v = net.outgoing_tangent(j.ends[(k + 1) % j.ends.size()]);
  return compare_ccw_angle(u, v, a) < 0;
}

Rational smallest_width_squared(const CurveNetwork& net, const Joint& j) {
  Rational w2_min = -1;
  for (const CurveEnd& e : j.ends) {
    const Rational w2 = width_squared(net.curves[e.curve].curve);
    if (w2_min < 0 || w2 < w2_min) w2_min = w2;
  }
  return w2_min;
}

// A straight segment from the joint along direction w, about half the shortest incident
// width long on a dyadic scale, shortened until it meets nothing but its joint.
NetworkCurve virtual_bisector_segment(const CurveNetwork& net, const Joint& j, const Point2& w, std::size_t input_curves) {
  Rational scale = power_of_two(floor_log2(smallest_width_squared(net, j) / (4 * squared_length(w))) / 2);
  for (int attempt = 0; attempt <= 60; ++attempt, scale /= 2) {
    // from the joint's weight to 1 at its free end
    WeightedCurve seg = domain::weighted_segment(j.point, j.point + scale * w, net.joint_weight(j), Rational(1), net.order);
    bool clear = true;
    for (std::size_t c = 0; c < input_curves && clear; ++c) {
      auto x = intersect(seg.curve, net.curves[c].curve, 24, seg.weights, net.curves[c].weights);
      clear = x.kind == IntersectionKind::Disjoint || x.kind == IntersectionKind::MeetAtSharedEndpoints;
    }
    if (clear) return {std::move(seg.curve), kNone, Rational(0), Rational(1), -1, true, {}, std::move(seg.weights)};
  }
  throw InputError("no room for a virtual bisector at the joint " + approx(j.point));
}

// Per-end parameters of the new corner: where q lies on each curve, and the edges of the
// corner triangles that lie on curves.
void record_corner(EnvelopeSet& set, const CurveNetwork& net, std::size_t ji, const envelope::CornerResult& res,
                   const std::vector<std::optional<Rational>>& limits, const Rational& tan_phi) {
  const Joint& j = net.joints[ji];
  JointCorners& jc = set.joints[ji];
  jc.r_squared = res.r_squared;
  std::fill(jc.end_in_corner.begin(), jc.end_in_corner.end(), false);
  for (std::size_t s = 0; s < jc.sectors.size(); ++s) {
    const std::size_t k = static_cast<std::size_t>(jc.sectors[s]);
    jc.end_in_corner[k] = jc.end_in_corner[(k + 1) % j.ends.size()] = true;
    CornerTriangle& ct = set.corners[jc.corner_ids[s]];
    ct.tri = res.triangles[s];
    ++ct.generation;
    ct.sharp = envelope::corner_is_sharp(ct.tri, tan_phi);
    ct.mips_limit = limits[s];
  }
  for (std::size_t k = 0; k < j.ends.size(); ++k)
    if (jc.end_in_corner[k]) {
      const Rational tau = res.t_q[k] * jc.limit[k];  // parameter on the whole curve
      jc.s_q[k] = j.ends[k].at_start ? tau : Rational(1) - tau;
    }
  auto at_joint = [&](std::size_t e) { return j.ends[e].at_start ? Rational(0) : Rational(1); };
  for (std::size_t s = 0; s < jc.sectors.size(); ++s) {
    const std::size_t i = static_cast<std::size_t>(jc.sectors[s]);
    const std::size_t k = (i + 1) % j.ends.size();
    CornerTriangle& ct = set.corners[jc.corner_ids[s]];
    ct.on_curve[0] = EdgeOnCurve{j.ends[i].curve, at_joint(i), jc.s_q[i]};
    ct.on_curve[1].reset();
    ct.on_curve[2] = EdgeOnCurve{j.ends[k].curve, jc.s_q[k], at_joint(k)};
  }
}

// --min-angle DEG for a corner element not exempt from mu (its warp is the element): the
// smallest curved corner angle (between first control legs, bezier/corner_angles.hpp) must
// be >= DEG. The angle at the joint is the input corner angle at every radius, so one below
// DEG is refused; the angles at q_i, q_j tend to those of the straight triangle, at least
// 90 - 2 phi > DEG for sectors up to 4 phi (wider ones have virtual bisectors), so halving the
// radius reaches DEG at the others.
bool keeps_min_angle(const envelope::EnvelopeTriangle& tri, const Rational& degrees, const Joint& j) {
  const std::optional<Rational> at_joint = corner_angle_cots(tri.warp)[0];
  if (!at_joint || !cot_angle_at_least(*at_joint, degrees))
    throw InputError("--min-angle " + to_decimal(degrees, 6) + " cannot be met: the corner at the joint " +
                         approx(j.point) + " is narrower" +
                         (at_joint ? " (" + to_decimal(cot_angle_degrees_below(*at_joint, 100), 5) + " degrees)" : "") +
                         " and --mu's compensation covers it, so it is not exempt; ask for a smaller angle",
                     item_site("--min-angle"));
  const std::optional<Rational> smallest = smallest_corner_angle_cot(tri.warp);
  return smallest && cot_angle_at_least(*smallest, degrees);
}

// Radius halvings a corner sharper than phi spends on Sec. 5.4.1's compensation before it
// is left exempt from mu (the limit tends to 2 as mu_phi(corner angle) approaches mu, and
// the halvings needed grow without bound); a corner that is not sharp is never exempt.
constexpr int kSharpCompensationHalvings = 16;

// Runs Algorithm 1 at joint ji from r2_start, halving until every corner warp passes:
// scaled Jacobian >= rho, and MIPS <= the corner's own compensated limit (Sec. 5.4.1,
// envelope::corner_mips_limit) unless the corner is sharp and mu_phi(corner angle) >= mu,
// or its compensation ran out of halvings; such corners alone are exempt from mu. With
// p.chords_keep_phi, a corner that is not sharp must not be sharp by its chords either
// (envelope::corner_chords_sharp).
void compute_corner(EnvelopeSet& set, const CurveNetwork& net, std::size_t ji, Rational r2_start, const MeshParams& p,
                    const RunObserver& obs) {
  const Joint& j = net.joints[ji];
  JointCorners& jc = set.joints[ji];
  std::vector<BezierCurve> oriented;
  std::vector<std::vector<Rational>> weights;  // empty entries: polynomial curves
  const auto restrict_end = [&](std::size_t k) {
    WeightedCurve c{net.oriented_from(j.ends[k]), net.oriented_weights(j.ends[k])};
    if (jc.limit[k] != 1) c = restrict_to(c.curve, c.weights, Rational(0), jc.limit[k]);
    oriented[k] = std::move(c.curve);
    weights[k] = std::move(c.weights);
  };
  oriented.resize(j.ends.size());
  weights.resize(j.ends.size());
  for (std::size_t k = 0; k < j.ends.size(); ++k) restrict_end(k);
  // a corner edge is the piece of the network curve there (piece_curve), at the network's
  // parameters: point weights near 1 depend on them, not on the restricted curve's
  const envelope::CornerEdge corner_edge = [&](std::size_t k, const Rational& from, const Rational& to) {
    const auto network_parameter = [&](const Rational& local) {
      const Rational tau = local * jc.limit[k];
      return j.ends[k].at_start ? tau : Rational(1) - tau;
    };
    return piece_curve(net, j.ends[k].curve, network_parameter(from), network_parameter(to));
  };
  int sharp_compensation_failures = 0;
  for (int attempt = 0;; ++attempt) {
    obs.check_time();
    if (attempt > 200)
      throw LimitError("corner envelope at the joint " + approx(j.point) +
                       " did not reach the quality bounds after 200 radius halvings");
    const envelope::CornerResult res =
        envelope::corner_envelopes(j.point, oriented, jc.sectors, r2_start, p.quality, 200, weights, corner_edge);
    std::vector<std::optional<Rational>> limits(jc.sectors.size());
    bool ok = true, sharp_failed = false;
    for (std::size_t s = 0; s < jc.sectors.size() && ok; ++s) {
      const envelope::EnvelopeTriangle& tri = res.triangles[s];
      if (!net_within_size(tri.warp, p.options)) {
        ok = false;
        ++set.stats.fail_size;
        break;
      }
      const bool sharp = envelope::corner_is_sharp(tri, p.tan_phi);
      if (p.chords_keep_phi && !sharp && envelope::corner_chords_sharp(tri, p.tan_inside)) {
        ok = false;
        ++set.stats.fail_mips;
        break;
      }
      const bool compensate = !sharp || (sharp_compensation_failures < kSharpCompensationHalvings &&
                                         envelope::corner_mips_limit_at_zero_radius(tri, p.options.mu, p.tan_inside));
      limits[s] = compensate ? envelope::corner_mips_limit(tri, p.options.mu, p.tan_inside) : std::nullopt;
      // --min-angle: the triangles inside a corner envelope keep DEG only under the warp
      // limit that keeps it for every envelope (mu_g, lowered by Appendix E's relation)
      if (limits[s] && p.options.min_angle_degrees && p.mu_g < *limits[s]) limits[s] = p.mu_g;
      envelope::WarpCheck chk{false, envelope::WarpCheck::Mips};
      if (!compensate || limits[s]) chk = envelope::check_corner_warp(tri, p.quality, limits[s]);
      if (chk.ok && limits[s] && p.options.min_angle_degrees && !keeps_min_angle(tri, *p.options.min_angle_degrees, j))
        chk = {false, envelope::WarpCheck::Mips};
      if (chk.ok) continue;
      ok = false;
      if (chk.reason == envelope::WarpCheck::ScaledJacobian) {
        ++set.stats.fail_sj;
      } else {
        ++set.stats.fail_mips;
        sharp_failed = sharp_failed || sharp;
      }
    }
    if (ok) return record_corner(set, net, ji, res, limits, p.tan_phi);
    sharp_compensation_failures += sharp_failed;
    // Algorithm 1 takes the first q that passes its angle tests, whatever the radius, so
    // a smaller radius alone can return the same q (seen at a 90° corner of strongly
    // curved arcs); confining the search to the failed corner pieces halves them at least.
    for (std::size_t k = 0; k < j.ends.size(); ++k) {
      if (res.t_q[k] >= 1) continue;  // not in a corner sector
      jc.limit[k] *= res.t_q[k];
      restrict_end(k);
    }
    r2_start = res.r_squared / 2;
    ++set.stats.radius_halvings;
  }
}

// Sides of a corner piece (curve end k at joint ji) covered by corner triangles.
void assign_corner_sides(EnvelopeSet& set, const CurveNetwork& net, Piece& p, std::size_t ji, std::size_t k) {
  const Joint& j = net.joints[ji];
  const JointCorners& jc = set.joints[ji];
  const bool at_start = j.ends[k].at_start;
  const std::size_t m = j.ends.size();
  for (std::size_t s = 0; s < jc.sectors.size(); ++s) {
    const std::size_t sec = static_cast<std::size_t>(jc.sectors[s]);
    // sector k lies Left of end k's outgoing direction; sector k-1 lies Right of it
    if (sec == k) p.corner_side[at_start ? 0 : 1] = jc.corner_ids[s];
    if ((sec + 1) % m == k) p.corner_side[at_start ? 1 : 0] = jc.corner_ids[s];
  }
  p.corner_joint = ji;
}

void add_corner_piece(EnvelopeSet& set, const CurveNetwork& net, std::size_t curve, const Rational& s0,
                      const Rational& s1, std::size_t ji, std::size_t k) {
  set.add_piece(net, curve, s0, s1);
  assign_corner_sides(set, net, set.pieces.back(), ji, k);
}

std::size_t end_index(const CurveNetwork& net, std::size_t ji, std::size_t curve, bool at_start) {
  const Joint& j = net.joints[ji];
  for (std::size_t k = 0; k < j.ends.size(); ++k)
    if (j.ends[k].curve == curve && j.ends[k].at_start == at_start) return k;
  throw std::logic_error("curve end not at its joint");
}

void make_pieces(EnvelopeSet& set, const CurveNetwork& net) {
  for (std::size_t c = 0; c < net.curves.size(); ++c) {
    const std::size_t js = net.start_joint[c], je = net.end_joint[c];
    const std::size_t ks = end_index(net, js, c, true), ke = end_index(net, je, c, false);
    const bool cs = set.joints[js].end_in_corner[ks], ce = set.joints[je].end_in_corner[ke];
    const Rational a = cs ? set.joints[js].s_q[ks] : Rational(0);
    const Rational b = ce ? set.joints[je].s_q[ke] : Rational(1);
    if (cs) add_corner_piece(set, net, c, 0, a, js, ks);
    set.add_piece(net, c, a, b);
    if (ce) add_corner_piece(set, net, c, b, 1, je, ke);
  }
}

}  // namespace

bool sector_in_domain(const DomainSides& sides, const Joint& j, std::size_t k) {
  return sides.borders_domain(j.ends[k].curve, j.ends[k].at_start ? 0 : 1);
}

std::size_t add_virtual_bisectors(CurveNetwork& net, const DomainSides& sides, const MeshParams& p) {
  const RationalAngle wide = supplement(multiply_angle(p.phi, 2));
  if (compare_angles(wide, p.four_phi) >= 0) return 0;  // phi <= 30°: no such sector exists
  const std::size_t input_curves = net.curves.size();
  std::vector<NetworkCurve> added;
  for (const Joint& j : net.joints) {
    if (j.ends.size() < 2) continue;
    for (std::size_t k = 0; k < j.ends.size(); ++k) {
      if (!sector_in_domain(sides, j, k) || !sector_below(net, j, k, p.four_phi) || sector_below(net, j, k, wide))
        continue;
      const Point2 u = net.outgoing_tangent(j.ends[k]);
      const Point2 v = net.outgoing_tangent(j.ends[(k + 1) % j.ends.size()]);
      if (auto w = envelope::virtual_bisector(u, v, p.tan_phi)) added.push_back(virtual_bisector_segment(net, j, *w, input_curves));
    }
  }
  for (auto& c : added) net.curves.push_back(std::move(c));
  if (!added.empty()) net.rebuild_joints();
  return added.size();
}

void build_corner_envelopes(EnvelopeSet& set, const CurveNetwork& net, const MeshParams& p, const RunObserver& obs) {
  set.joints.assign(net.joints.size(), {});
  for (std::size_t ji = 0; ji < net.joints.size(); ++ji) {
    const Joint& j = net.joints[ji];
    JointCorners& jc = set.joints[ji];
    jc.end_in_corner.assign(j.ends.size(), false);
    jc.s_q.assign(j.ends.size(), Rational(0));
    jc.limit.assign(j.ends.size(), Rational(1));
    if (j.ends.size() < 2) continue;
    for (std::size_t k = 0; k < j.ends.size(); ++k)
      if (sector_in_domain(set.sides, j, k) && sector_below(net, j, k, p.four_phi)) jc.sectors.push_back(static_cast<int>(k));
    if (jc.sectors.empty()) continue;
    for (int k : jc.sectors) {
      jc.corner_ids.push_back(set.corners.size());
      set.corners.push_back({ji, static_cast<std::size_t>(k), {}, false, {}, {}, 0});
    }
    compute_corner(set, net, ji, smallest_width_squared(net, j), p, obs);
  }
  make_pieces(set, net);
}

void shrink_corner(EnvelopeSet& set, const CurveNetwork& net, std::size_t ji, const MeshParams& p,
                   const RunObserver& obs) {
  ++set.stats.radius_halvings;
  const Joint& j = net.joints[ji];
  JointCorners& jc = set.joints[ji];
  const std::vector<Rational> old_s = jc.s_q;
  const std::vector<bool> old_in = jc.end_in_corner;
  // Algorithm 1 may keep a q that is still outside the smaller circle, so the search is
  // also confined to the current corner pieces: corner_envelopes accepts only t_q < 1/2
  // of the curves it is given, hence every corner piece at least halves.
  for (std::size_t k = 0; k < j.ends.size(); ++k)
    if (old_in[k]) jc.limit[k] = j.ends[k].at_start ? old_s[k] : Rational(1) - old_s[k];
  compute_corner(set, net, ji, jc.r_squared / 2, p, obs);
  for (std::size_t k = 0; k < j.ends.size(); ++k) {
    if (!old_in[k]) continue;
    const CurveEnd& e = j.ends[k];
    auto alive_corner_piece = std::find_if(set.pieces.begin(), set.pieces.end(), [&](const Piece& q) {
      return q.alive && q.curve == e.curve && q.corner_joint == ji && (e.at_start ? q.s0 == 0 : q.s1 == 1);
    });
    if (alive_corner_piece == set.pieces.end()) throw std::logic_error("corner piece lost at joint " + approx(j.point));
    alive_corner_piece->alive = false;
    const Rational s_new = jc.s_q[k];
    if (e.at_start) {
      add_corner_piece(set, net, e.curve, 0, s_new, ji, k);
      set.add_piece(net, e.curve, s_new, old_s[k]);
    } else {
      set.add_piece(net, e.curve, old_s[k], s_new);
      add_corner_piece(set, net, e.curve, s_new, 1, ji, k);
    }
  }
}

}  // namespace certmesh::pipeline
