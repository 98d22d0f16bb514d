// Steps 1 and 2 of Sec. 5.2 (pipeline/envelope_set.hpp).
#include "certmesh/pipeline/envelope_set.hpp"

#include "certmesh/bezier/control_hull.hpp"
#include "certmesh/bezier/curve_intersection.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/envelope/apex.hpp"
#include "certmesh/envelope/corner.hpp"
#include "certmesh/envelope/overlap.hpp"
#include "certmesh/envelope/params.hpp"
#include "certmesh/envelope/virtual_bisector.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/geom/direction_order.hpp"
#include "certmesh/geom/predicates.hpp"
#include "certmesh/pipeline/failure.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>

namespace certmesh::pipeline {

namespace {

using envelope::EnvelopeTriangle;
using envelope::Side;

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

using Clock = std::chrono::steady_clock;
long long ms_since(Clock::time_point t0) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t0).count();
}

Side side_of(int s) { return s == 0 ? Side::Left : Side::Right; }

std::string approx(const Point2& p) { return "(" + to_decimal(p.x, 8) + ", " + to_decimal(p.y, 8) + ")"; }

// Corner state of one joint: which sectors have a corner triangle and where the curves
// are cut (network parameter of q per end).
struct JointCorners {
  std::vector<int> sectors;            // sector index k: from end k CCW to end k+1
  std::vector<std::size_t> corner_ids; // per entry of `sectors`, index in EnvelopeSet::corners
  std::vector<bool> end_in_corner;     // per end of the joint
  std::vector<Rational> s_q;           // per end: network parameter of q (if in a corner)
  // per end: Algorithm 1 searches q on the curve (oriented from the joint) over [0, limit]
  std::vector<Rational> limit;
  Rational r_squared;
};

// One envelope triangle as seen by the checks of steps 2b and 2e.
struct TriRef {
  std::array<Point2, 3> v;
  std::array<bool, 3> on_curve;
  std::array<bool, 3> exterior_beyond;  // edge l (v_l -> v_l+1) is a curve with the exterior beyond
  bool is_corner;
  std::size_t index;  // piece index (curve envelope) or corner index
  int side;           // curve envelope side
  std::size_t generation = 0;  // of a corner triangle
};

class Builder {
 public:
  Builder(CurveNetwork& net, const MeshOptions& o, const DomainSides& sides) : net_(net), opt_(o) {
    set_.sides = sides;
    params_.tan_phi = o.tan_phi;
    params_.rho = o.rho;
    params_.mu = o.mu;
    params_.quality_depth = o.quality_depth;
    params_.rounding_k = o.rounding_k;
    auto mu_g = envelope::mu_g_lower(o.mu, tan_smallest_angle(o));
    if (!mu_g)
      throw InputError("mu = " + to_decimal(o.mu, 8) + " is not above mu_phi = " +
                       to_decimal(envelope::mu_phi_upper(tan_smallest_angle(o)), 8) +
                       " (the worst linear triangle with angles >= phi, Appendix B; phi the smaller of the"
                       " envelope and linear-mesh angles): no mesh can guarantee it; choose a larger --mu"
                       " or larger angles (--tan-phi, --tan-phi-linear)");
    mu_g_ = *mu_g;
    phi_ = angle_from_tan(o.tan_phi);
    phi_outer_ = angle_from_tan(o.tan_phi_outer.value_or(o.tan_phi));
    four_phi_ = multiply_angle(phi_, 4);
  }

  EnvelopeSet run() {
    const auto t0 = Clock::now();
    add_virtual_bisectors();
    cusps_ = exterior_cusps();
    try {
      setup_corners();
      make_pieces();
      set_.stats.ms_step1 = ms_since(t0);
      loop();
    } catch (const LimitError& e) {
      FailureState state;
      state.step = "steps 1-2 (envelopes)";
      for (const TriRef& t : triangles()) {
        state.triangles.push_back(t.v);
        state.corner.push_back(t.is_corner);
      }
      throw MeshLimitError(e.what(), std::move(state));
    }
    EnvelopeSet out;
    for (Piece& p : set_.pieces)
      if (p.alive) out.pieces.push_back(std::move(p));
    std::sort(out.pieces.begin(), out.pieces.end(), [](const Piece& a, const Piece& b) {
      return a.curve < b.curve || (a.curve == b.curve && a.s0 < b.s0);
    });
    out.corners = std::move(set_.corners);
    out.stats = set_.stats;
    out.sides = std::move(set_.sides);
    return out;
  }

 private:
  CurveNetwork& net_;
  const MeshOptions& opt_;
  envelope::QualityParams params_;
  Rational mu_g_;
  RationalAngle phi_, phi_outer_, four_phi_;
  EnvelopeSet set_;
  std::vector<JointCorners> joints_;
  std::vector<std::pair<CurveEnd, CurveEnd>> cusps_;
  // Step 2e is incremental: envelope triangles never change once built (a bisection makes
  // new pieces, a radius halving new corner generations), and every pair of triangles
  // that survived a completed 2e pass is disjoint with margin, so later passes test only
  // pairs with a triangle that is new since then.
  std::vector<std::size_t> corner_generation_;
  std::vector<bool> checked_piece_side_;                   // per piece * 2 + side
  std::vector<std::optional<std::size_t>> checked_corner_;  // generation seen by the last pass

  void progress(const std::string& s) const {
    if (opt_.progress) opt_.progress(s);
  }

  // Sector k of a joint lies Left of end k's outgoing direction.
  bool sector_in_domain(const Joint& j, std::size_t k) const {
    return set_.sides.borders_domain(j.ends[k].curve, j.ends[k].at_start ? 0 : 1);
  }

  bool exterior_beyond(const std::optional<EdgeOnCurve>& oc) const {
    return oc && !set_.sides.borders_domain(oc->curve, side_beyond(*oc));
  }

  bool sector_below(const Joint& j, std::size_t k, const RationalAngle& a) const {
    if (net_.sector_is_full_turn(j, k)) return false;
    const Point2 u = net_.outgoing_tangent(j.ends[k]);
    const Point2 v = net_.outgoing_tangent(j.ends[(k + 1) % j.ends.size()]);
    return compare_ccw_angle(u, v, a) < 0;
  }

  // ---- Step 1a: virtual bisectors (Fig. 10), only for sectors in [180 - 2phi, 4phi).
  void add_virtual_bisectors() {
    const RationalAngle wide = supplement(multiply_angle(phi_, 2));
    if (compare_angles(wide, four_phi_) >= 0) return;  // phi <= 30°: no such sector exists
    const std::size_t input_curves = net_.curves.size();
    std::vector<NetworkCurve> added;
    for (const Joint& j : net_.joints) {
      if (j.ends.size() < 2) continue;
      Rational w2_min = -1;
      for (const CurveEnd& e : j.ends) {
        Rational w2 = width_squared(net_.curves[e.curve].curve);
        if (w2_min < 0 || w2 < w2_min) w2_min = w2;
      }
      for (std::size_t k = 0; k < j.ends.size(); ++k) {
        if (!sector_in_domain(j, k) || !sector_below(j, k, four_phi_) || sector_below(j, k, wide)) continue;
        const Point2 u = net_.outgoing_tangent(j.ends[k]);
        const Point2 v = net_.outgoing_tangent(j.ends[(k + 1) % j.ends.size()]);
        auto w = envelope::virtual_bisector(u, v, opt_.tan_phi);
        if (!w) continue;
        // Length about half the shortest incident width, on a dyadic scale, shortened until
        // the segment meets nothing but its joint.
        Rational scale = power_of_two(floor_log2(w2_min / (4 * squared_length(*w))) / 2);
        for (int attempt = 0;; ++attempt) {
          if (attempt > 60)
            throw InputError("no room for a virtual bisector at the joint " + approx(j.point));
          BezierCurve seg(std::vector<Point2>{j.point, j.point + scale * *w});
          seg = elevate(seg, net_.order);
          bool clear = true;
          for (std::size_t c = 0; c < input_curves && clear; ++c) {
            auto x = intersect(seg, net_.curves[c].curve, 24);
            clear = x.kind == IntersectionKind::Disjoint || x.kind == IntersectionKind::MeetAtSharedEndpoints;
          }
          if (clear) {
            added.push_back({std::move(seg), kNone, Rational(0), Rational(1), -1, true, {}});
            break;
          }
          scale /= 2;
        }
      }
    }
    set_.stats.virtual_curves = added.size();
    for (auto& c : added) net_.curves.push_back(std::move(c));
    if (!added.empty()) net_.rebuild_joints();
  }

  // ---- Step 1b: corner envelopes (Construction 4.3) at joints with sectors < 4 phi.
  void setup_corners() {
    joints_.assign(net_.joints.size(), {});
    for (std::size_t ji = 0; ji < net_.joints.size(); ++ji) {
      const Joint& j = net_.joints[ji];
      JointCorners& jc = joints_[ji];
      jc.end_in_corner.assign(j.ends.size(), false);
      jc.s_q.assign(j.ends.size(), Rational(0));
      jc.limit.assign(j.ends.size(), Rational(1));
      if (j.ends.size() < 2) continue;
      for (std::size_t k = 0; k < j.ends.size(); ++k)
        if (sector_in_domain(j, k) && sector_below(j, k, four_phi_)) jc.sectors.push_back(static_cast<int>(k));
      if (jc.sectors.empty()) continue;
      Rational r2 = -1;
      for (const CurveEnd& e : j.ends) {
        Rational w2 = width_squared(net_.curves[e.curve].curve);
        if (r2 < 0 || w2 < r2) r2 = w2;
      }
      for (int k : jc.sectors) {
        jc.corner_ids.push_back(set_.corners.size());
        corner_generation_.push_back(0);
        set_.corners.push_back({ji, static_cast<std::size_t>(k), {}, false, {}});
      }
      compute_corner(ji, r2);
    }
  }

  // Runs Algorithm 1 at joint ji from r2_start, halving until every corner warp passes.
  void compute_corner(std::size_t ji, Rational r2_start) {
    const Joint& j = net_.joints[ji];
    JointCorners& jc = joints_[ji];
    std::vector<BezierCurve> oriented;
    for (std::size_t k = 0; k < j.ends.size(); ++k) {
      BezierCurve c = net_.oriented_from(j.ends[k]);
      if (jc.limit[k] != 1) c = restrict_to(c, Rational(0), jc.limit[k]);
      oriented.push_back(std::move(c));
    }
    for (int attempt = 0;; ++attempt) {
      if (attempt > 200)
        throw LimitError("corner envelope at the joint " + approx(j.point) +
                         " did not reach the quality bounds after 200 radius halvings");
      envelope::CornerResult res =
          envelope::corner_envelopes(j.point, oriented, jc.sectors, r2_start, params_);
      bool ok = true;
      for (std::size_t s = 0; s < jc.sectors.size() && ok; ++s) {
        const envelope::WarpCheck chk = envelope::check_corner_warp(res.triangles[s], params_, mu_g_);
        if (!chk.ok) {
          ok = false;
          if (chk.reason == envelope::WarpCheck::ScaledJacobian) ++set_.stats.fail_sj;
          else ++set_.stats.fail_mips;
        }
      }
      if (ok) {
        jc.r_squared = res.r_squared;
        std::fill(jc.end_in_corner.begin(), jc.end_in_corner.end(), false);
        for (std::size_t s = 0; s < jc.sectors.size(); ++s) {
          const std::size_t k = static_cast<std::size_t>(jc.sectors[s]);
          const std::size_t k1 = (k + 1) % j.ends.size();
          jc.end_in_corner[k] = jc.end_in_corner[k1] = true;
          CornerTriangle& ct = set_.corners[jc.corner_ids[s]];
          ct.tri = res.triangles[s];
          ++corner_generation_[jc.corner_ids[s]];
          ct.sharp = envelope::corner_is_sharp(ct.tri, opt_.tan_phi);
        }
        for (std::size_t k = 0; k < j.ends.size(); ++k)
          if (jc.end_in_corner[k]) {
            const Rational tau = res.t_q[k] * jc.limit[k];  // parameter on the whole curve
            jc.s_q[k] = j.ends[k].at_start ? tau : Rational(1) - tau;
          }
        for (std::size_t s = 0; s < jc.sectors.size(); ++s) {
          const std::size_t i = static_cast<std::size_t>(jc.sectors[s]);
          const std::size_t k = (i + 1) % j.ends.size();
          auto at_joint = [&](std::size_t e) { return j.ends[e].at_start ? Rational(0) : Rational(1); };
          CornerTriangle& ct = set_.corners[jc.corner_ids[s]];
          ct.on_curve[0] = EdgeOnCurve{j.ends[i].curve, at_joint(i), jc.s_q[i]};
          ct.on_curve[1].reset();
          ct.on_curve[2] = EdgeOnCurve{j.ends[k].curve, jc.s_q[k], at_joint(k)};
        }
        return;
      }
      // Algorithm 1 takes the first q that passes its angle tests, whatever the radius, so
      // a smaller radius alone can return the same q (seen at a 90° corner of strongly
      // curved arcs); confining the search to the failed corner pieces halves them at least.
      for (std::size_t k = 0; k < j.ends.size(); ++k) {
        if (res.t_q[k] >= 1) continue;  // not in a corner sector
        jc.limit[k] *= res.t_q[k];
        oriented[k] = restrict_to(net_.oriented_from(j.ends[k]), Rational(0), jc.limit[k]);
      }
      r2_start = res.r_squared / 2;
      ++set_.stats.radius_halvings;
    }
  }

  // Sides of a corner piece (curve end k at joint ji) covered by corner triangles.
  void assign_corner_sides(Piece& p, std::size_t ji, std::size_t k) {
    const Joint& j = net_.joints[ji];
    const JointCorners& jc = joints_[ji];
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

  std::size_t end_index(std::size_t ji, std::size_t curve, bool at_start) const {
    const Joint& j = net_.joints[ji];
    for (std::size_t k = 0; k < j.ends.size(); ++k)
      if (j.ends[k].curve == curve && j.ends[k].at_start == at_start) return k;
    throw std::logic_error("curve end not at its joint");
  }

  void add_piece(std::size_t curve, const Rational& s0, const Rational& s1) {
    Piece p;
    p.curve = curve;
    p.s0 = s0;
    p.s1 = s1;
    p.bez = restrict_to(net_.curves[curve].curve, s0, s1);
    set_.pieces.push_back(std::move(p));
  }

  void make_pieces() {
    for (std::size_t c = 0; c < net_.curves.size(); ++c) {
      const std::size_t js = net_.start_joint[c], je = net_.end_joint[c];
      const std::size_t ks = end_index(js, c, true), ke = end_index(je, c, false);
      const bool cs = joints_[js].end_in_corner[ks], ce = joints_[je].end_in_corner[ke];
      const Rational a = cs ? joints_[js].s_q[ks] : Rational(0);
      const Rational b = ce ? joints_[je].s_q[ke] : Rational(1);
      if (cs) {
        add_piece(c, 0, a);
        assign_corner_sides(set_.pieces.back(), js, ks);
      }
      add_piece(c, a, b);
      if (ce) {
        add_piece(c, b, 1);
        assign_corner_sides(set_.pieces.back(), je, ke);
      }
    }
  }

  // ---- Step 2: bisection.
  void bisect(std::size_t pi) {
    if (++set_.stats.bisections > opt_.max_bisections)
      throw LimitError("more than " + std::to_string(opt_.max_bisections) +
                       " curve bisections (--max-bisections); last at " + net_.describe(set_.pieces[pi].curve));
    Piece& p = set_.pieces[pi];
    p.alive = false;
    const std::size_t curve = p.curve;
    const Rational s0 = p.s0, s1 = p.s1, mid = (p.s0 + p.s1) / 2;
    auto [a, b] = split(p.bez, Rational(1, 2));
    Piece left, right;
    left.curve = right.curve = curve;
    left.s0 = s0;
    left.s1 = right.s0 = mid;
    right.s1 = s1;
    left.bez = std::move(a);
    right.bez = std::move(b);
    set_.pieces.push_back(std::move(left));
    set_.pieces.push_back(std::move(right));
  }

  // "For a corner curve, recompute its corner envelope from a halved radius instead."
  void halve_joint(std::size_t ji) {
    ++set_.stats.radius_halvings;
    const Joint& j = net_.joints[ji];
    JointCorners& jc = joints_[ji];
    const std::vector<Rational> old_s = jc.s_q;
    const std::vector<bool> old_in = jc.end_in_corner;
    // Algorithm 1 may keep a q that is still outside the smaller circle, so the search is
    // also confined to the current corner pieces: corner_envelopes accepts only t_q < 1/2
    // of the curves it is given, hence every corner piece at least halves.
    for (std::size_t k = 0; k < j.ends.size(); ++k)
      if (old_in[k]) jc.limit[k] = j.ends[k].at_start ? old_s[k] : Rational(1) - old_s[k];
    compute_corner(ji, jc.r_squared / 2);
    for (std::size_t k = 0; k < j.ends.size(); ++k) {
      if (!old_in[k]) continue;
      const CurveEnd& e = j.ends[k];
      // the alive corner piece of this end
      std::size_t pi = kNone;
      for (std::size_t i = 0; i < set_.pieces.size(); ++i) {
        const Piece& p = set_.pieces[i];
        if (p.alive && p.curve == e.curve && p.corner_joint == ji &&
            (e.at_start ? p.s0 == 0 : p.s1 == 1)) {
          pi = i;
          break;
        }
      }
      if (pi == kNone) throw std::logic_error("corner piece lost at joint " + approx(j.point));
      const Rational s_new = jc.s_q[k];
      set_.pieces[pi].alive = false;
      if (e.at_start) {
        add_piece(e.curve, 0, s_new);
        assign_corner_sides(set_.pieces.back(), ji, k);
        add_piece(e.curve, s_new, old_s[k]);
      } else {
        add_piece(e.curve, old_s[k], s_new);
        add_piece(e.curve, s_new, 1);
        assign_corner_sides(set_.pieces.back(), ji, k);
      }
    }
  }

  struct Marks {
    std::set<std::size_t> pieces, joints;
    bool empty() const { return pieces.empty() && joints.empty(); }
  };

  void mark_piece(Marks& m, std::size_t pi) const {
    const Piece& p = set_.pieces[pi];
    if (p.corner_joint) m.joints.insert(*p.corner_joint);
    else m.pieces.insert(pi);
  }
  void mark_tri(Marks& m, const TriRef& t) const {
    if (t.is_corner) m.joints.insert(set_.corners[t.index].joint);
    else mark_piece(m, t.index);
  }
  bool is_marked(const Marks& m, const TriRef& t) const {
    if (t.is_corner) return m.joints.count(set_.corners[t.index].joint) > 0;
    const Piece& p = set_.pieces[t.index];
    return p.corner_joint ? m.joints.count(*p.corner_joint) > 0 : m.pieces.count(t.index) > 0;
  }

  // A corner triangle, or the curve envelope of a corner piece (neither can be bisected).
  bool is_corner_element(const TriRef& t) const {
    return t.is_corner || set_.pieces[t.index].corner_joint.has_value();
  }

  void apply(const Marks& m) {
    for (std::size_t pi : m.pieces) bisect(pi);
    for (std::size_t ji : m.joints) halve_joint(ji);
  }

  // Steps 2a, 2c, 2d for every side without a certified envelope.
  void build_missing(Marks& m) {
    for (std::size_t pi = 0; pi < set_.pieces.size(); ++pi) {
      Piece& p = set_.pieces[pi];
      if (!p.alive) continue;
      for (int s = 0; s < 2; ++s) {
        if (p.corner_side[s] || p.env[s] || !set_.sides.borders_domain(p.curve, s)) continue;
        auto o = envelope::apex(p.bez, side_of(s), params_);
        if (!o) {
          ++set_.stats.fail_apex;
          mark_piece(m, pi);
          break;
        }
        EnvelopeTriangle e = envelope::curve_envelope(p.bez, side_of(s), *o);
        const envelope::WarpCheck chk = envelope::check_warp(e, params_, mu_g_);
        if (!chk.ok) {
          if (chk.reason == envelope::WarpCheck::ScaledJacobian) ++set_.stats.fail_sj;
          else ++set_.stats.fail_mips;
          mark_piece(m, pi);
          break;
        }
        p.env[s] = std::move(e);
      }
    }
  }

  std::vector<TriRef> triangles() const {
    std::vector<TriRef> out;
    for (std::size_t pi = 0; pi < set_.pieces.size(); ++pi) {
      const Piece& p = set_.pieces[pi];
      if (!p.alive) continue;
      for (int s = 0; s < 2; ++s) {
        if (!p.env[s]) continue;
        out.push_back({p.env[s]->domain, {true, true, false}, {exterior_beyond(base_edge(p, s)), false, false}, false, pi, s});
      }
    }
    for (std::size_t ci = 0; ci < set_.corners.size(); ++ci) {
      const CornerTriangle& c = set_.corners[ci];
      out.push_back({c.tri.domain,
                     {true, true, true},
                     {exterior_beyond(c.on_curve[0]), exterior_beyond(c.on_curve[1]), exterior_beyond(c.on_curve[2])},
                     true,
                     ci,
                     0,
                     corner_generation_[ci]});
    }
    return out;
  }

  // Step 2b: around every on-curve vertex, the gaps between envelope triangles are >= phi
  // (or exactly zero where two triangles share an edge).
  void check_outer_angles(const std::vector<TriRef>& tris, Marks& m) {
    struct Wedge {
      Point2 from, to;
      std::size_t tri;
      bool opens_onto_exterior;  // the gap after `to` (CCW) is outside the domain
    };
    std::map<Point2, std::vector<Wedge>> at;
    for (std::size_t t = 0; t < tris.size(); ++t)
      for (int i = 0; i < 3; ++i) {
        if (!tris[t].on_curve[i]) continue;
        const Point2& v = tris[t].v[i];
        at[v].push_back({tris[t].v[(i + 1) % 3] - v, tris[t].v[(i + 2) % 3] - v, t,
                         tris[t].exterior_beyond[static_cast<std::size_t>((i + 2) % 3)]});
      }
    for (auto& [v, wedges] : at) {
      if (wedges.size() < 2) continue;
      std::sort(wedges.begin(), wedges.end(),
                [](const Wedge& a, const Wedge& b) { return direction_less(a.from, b.from); });
      for (std::size_t w = 0; w < wedges.size(); ++w) {
        const Wedge& a = wedges[w];
        const Wedge& b = wedges[(w + 1) % wedges.size()];
        if (a.opens_onto_exterior) continue;
        if (compare_directions(a.to, b.from) == 0) {
          if (a.to == b.from) continue;  // a shared edge
          // collinear edges of different lengths: a vertex on the other's edge
        } else if (compare_ccw_angle(a.to, b.from, phi_outer_) >= 0) {
          continue;
        }
        ++set_.stats.fail_outer_angle;
        const TriRef& ta = tris[a.tri];
        const TriRef& tb = tris[b.tri];
        if (ta.is_corner && tb.is_corner) mark_tri(m, ta);
        else if (ta.is_corner) mark_tri(m, tb);
        else if (tb.is_corner) mark_tri(m, ta);
        else {
          const int c = compare_angles(control_angle(set_.pieces[ta.index].bez),
                                       control_angle(set_.pieces[tb.index].bez));
          mark_tri(m, c >= 0 ? ta : tb);
        }
      }
    }
  }

  // Whether some edge of a with the exterior beyond it has all of b in its closed outer
  // half-plane (a is CCW: outer is the right side).
  static bool beyond_exterior_edge(const TriRef& a, const TriRef& b) {
    for (int l = 0; l < 3; ++l) {
      if (!a.exterior_beyond[static_cast<std::size_t>(l)]) continue;
      bool all = true;
      for (const Point2& q : b.v) all = all && orient2d(a.v[l], a.v[(l + 1) % 3], q) <= 0;
      if (all) return true;
    }
    return false;
  }

  // Curve ends that bound a zero-angle sector outside the domain, in pairs (end k, end k+1).
  std::vector<std::pair<CurveEnd, CurveEnd>> exterior_cusps() const {
    std::vector<std::pair<CurveEnd, CurveEnd>> out;
    for (const Joint& j : net_.joints)
      for (std::size_t k = 0; k < j.ends.size(); ++k)
        if (net_.sector_is_zero(j, k) && !sector_in_domain(j, k))
          out.push_back({j.ends[k], j.ends[(k + 1) % j.ends.size()]});
    return out;
  }

  // Both envelopes lie on the first quarter of the two curves of an exterior cusp: the
  // sliver between them is outside the domain and narrows to zero, so no margin can hold.
  bool across_cusp(const TriRef& a, const TriRef& b) const {
    if (a.is_corner || b.is_corner) return false;
    const Piece& p = set_.pieces[a.index];
    const Piece& q = set_.pieces[b.index];
    auto near = [](const Piece& x, const CurveEnd& e) {
      return x.curve == e.curve && (e.at_start ? x.s1 <= Rational(1, 4) : x.s0 >= Rational(3, 4));
    };
    for (const auto& [e0, e1] : cusps_)
      if ((near(p, e0) && near(q, e1)) || (near(p, e1) && near(q, e0))) return true;
    return false;
  }

  // Step 2e with the margin of Sec. 5.2.3: sweep over bounding boxes grown by the margin.
  // The margin leaves room for the linear mesh between envelopes; two envelopes that face
  // each other across their exterior sides have nothing to be meshed between them (and at
  // a zero angle outside the domain no margin could ever be met), so only overlap counts.
  void check_overlaps(const std::vector<TriRef>& tris, Marks& m) {
    std::vector<BoundingBox> boxes, tight;
    std::vector<Rational> area, longest2;
    for (const TriRef& t : tris) {
      BoundingBox b = bounding_box(std::vector<Point2>(t.v.begin(), t.v.end()));
      tight.push_back(b);
      longest2.push_back(std::max({squared_length(t.v[1] - t.v[0]), squared_length(t.v[2] - t.v[1]),
                                   squared_length(t.v[0] - t.v[2])}));
      // every edge is at most width + height long, so this covers lambda * longest edge
      const Rational grow = opt_.lambda * ((b.hi.x - b.lo.x) + (b.hi.y - b.lo.y));
      boxes.push_back({Point2(b.lo.x - grow, b.lo.y - grow), Point2(b.hi.x + grow, b.hi.y + grow)});
      area.push_back(abs(envelope::triangle_area2(t.v)));
    }
    std::vector<bool> checked(tris.size());
    for (std::size_t i = 0; i < tris.size(); ++i) checked[i] = was_checked(tris[i]);
    const Rational lambda2 = opt_.lambda * opt_.lambda;
    for (const auto& [i, j] : candidate_pairs(boxes, checked)) {
      // boxes at least the margin apart: neither overlap nor too close, without the exact
      // triangle tests (the expensive part of step 2e)
      const Rational dx = std::max({Rational(0), tight[j].lo.x - tight[i].hi.x, tight[i].lo.x - tight[j].hi.x});
      const Rational dy = std::max({Rational(0), tight[j].lo.y - tight[i].hi.y, tight[i].lo.y - tight[j].hi.y});
      if (dx * dx + dy * dy >= lambda2 * std::min(longest2[i], longest2[j]) && (dx > 0 || dy > 0)) continue;
      test_pair(tris, area, i, j, m);
    }
    for (const TriRef& t : tris) record_checked(t);
  }

  // Pairs (i < j) with overlapping boxes and at least one triangle not checked before, from
  // a hierarchy of uniform grids: a box lives at the level whose cell side (a power of two)
  // is the first >= its size, so it touches at most 2 x 2 cells there, and looks for
  // partners at its own and all coarser levels (a finer partner finds it from its side).
  // A sweep along one axis degenerates on long parallel boundaries (nested squares).
  std::vector<std::pair<std::size_t, std::size_t>> candidate_pairs(const std::vector<BoundingBox>& boxes,
                                                                   const std::vector<bool>& checked) const {
    using Cell = std::pair<long long, long long>;
    using Grids = std::map<int, std::map<Cell, std::vector<std::size_t>>>;
    const std::size_t n = boxes.size();
    std::vector<int> level(n);
    int finest = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Rational size = std::max(boxes[i].hi.x - boxes[i].lo.x, boxes[i].hi.y - boxes[i].lo.y);
      level[i] = size > 0 ? floor_log2(size) + 1 : 0;
      finest = i == 0 ? level[i] : std::min(finest, level[i]);
    }
    // box corners in units of the finest cell, so that coarser cells are shifts; far apart
    // scales (more than 2^60) coarsen the unit instead of overflowing
    std::vector<std::array<Integer, 4>> units(n);
    Integer widest = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Rational unit = power_of_two(finest);
      units[i] = {floor_to_integer(boxes[i].lo.x / unit), floor_to_integer(boxes[i].lo.y / unit),
                  floor_to_integer(boxes[i].hi.x / unit), floor_to_integer(boxes[i].hi.y / unit)};
      for (const Integer& u : units[i]) widest = std::max(widest, abs(u));
    }
    const int excess = std::max(0, static_cast<int>(bit_length(widest)) - 60);
    std::vector<std::array<long long, 4>> base(n);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 4; ++k) base[i][k] = static_cast<long long>(units[i][k] >> excess);
    finest += excess;
    auto for_cells = [&](std::size_t i, int lev, auto&& f) {
      const int shift = std::max(0, lev - finest);
      const auto& b = base[i];
      for (long long x = b[0] >> shift; x <= b[2] >> shift; ++x)
        for (long long y = b[1] >> shift; y <= b[3] >> shift; ++y) f(Cell{x, y});
    };
    Grids all, fresh;  // every box / the boxes not checked before, each at its level
    for (std::size_t i = 0; i < n; ++i) {
      const int lev = std::max(level[i], finest);
      for_cells(i, lev, [&](const Cell& c) { all[lev][c].push_back(i); });
      if (!checked[i]) for_cells(i, lev, [&](const Cell& c) { fresh[lev][c].push_back(i); });
    }
    std::vector<std::pair<std::size_t, std::size_t>> out;
    auto query = [&](std::size_t i, const Grids& grids) {
      for (auto it = grids.lower_bound(std::max(level[i], finest)); it != grids.end(); ++it)
        for_cells(i, it->first, [&](const Cell& c) {
          const auto cell = it->second.find(c);
          if (cell == it->second.end()) return;
          for (std::size_t j : cell->second)
            if (j != i && !(checked[i] && checked[j]) && !boxes_disjoint(boxes[i], boxes[j]))
              out.push_back({std::min(i, j), std::max(i, j)});
        });
    };
    // a pair is found from its finer box: new boxes look among all, old ones among the new
    for (std::size_t i = 0; i < n; ++i) query(i, checked[i] ? fresh : all);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  void test_pair(const std::vector<TriRef>& tris, const std::vector<Rational>& area, std::size_t i, std::size_t j,
                 Marks& m) {
    // Skip the exact tests when every triangle a violation could refine is refined anyway
    // (a long envelope beside many small ones): the marks, hence the result, are the same.
    const int c = area[i].compare(area[j]);
    const bool ci = is_corner_element(tris[i]), cj = is_corner_element(tris[j]);
    const bool useful = (c >= 0 && !is_marked(m, tris[i])) || (c <= 0 && !is_marked(m, tris[j])) ||
                        (ci != cj && !is_marked(m, ci ? tris[j] : tris[i]));
    if (!useful) return;
    bool adjacent = false;
    for (const Point2& a : tris[i].v)
      for (const Point2& b : tris[j].v) adjacent = adjacent || a == b;
    const bool overlap = envelope::interiors_overlap(tris[i].v, tris[j].v);
    const bool too_close = !overlap && !adjacent &&
                           !(beyond_exterior_edge(tris[i], tris[j]) && beyond_exterior_edge(tris[j], tris[i])) &&
                           !across_cusp(tris[i], tris[j]) &&
                           envelope::closer_than_margin(tris[i].v, tris[i].on_curve, tris[j].v, tris[j].on_curve,
                                                        opt_.lambda);
    if (!overlap && !too_close) return;
    ++set_.stats.fail_overlap;
    // A margin violation next to a corner is resolved by bisecting the ordinary envelope:
    // corner elements are the largest near their joint, and shrinking the corner for a
    // margin would bring the same configuration back at half the scale, forever (seen
    // at a 1° corner). Overlaps keep the paper's rule: the larger one is refined.
    if (too_close && ci != cj) {
      mark_tri(m, ci ? tris[j] : tris[i]);
      return;
    }
    if (c >= 0) mark_tri(m, tris[i]);
    if (c <= 0) mark_tri(m, tris[j]);
  }

  bool was_checked(const TriRef& t) const {
    if (t.is_corner)
      return t.index < checked_corner_.size() && checked_corner_[t.index] == t.generation;
    const std::size_t k = 2 * t.index + static_cast<std::size_t>(t.side);
    return k < checked_piece_side_.size() && checked_piece_side_[k];
  }

  void record_checked(const TriRef& t) {
    if (t.is_corner) {
      if (checked_corner_.size() <= t.index) checked_corner_.resize(t.index + 1);
      checked_corner_[t.index] = t.generation;
      return;
    }
    const std::size_t k = 2 * t.index + static_cast<std::size_t>(t.side);
    if (checked_piece_side_.size() <= k) checked_piece_side_.resize(k + 1, false);
    checked_piece_side_[k] = true;
  }

  void loop() {
    for (;;) {
      ++set_.stats.iterations;
      Marks m;
      auto t = Clock::now();
      build_missing(m);
      set_.stats.ms_2ad += ms_since(t);
      if (m.empty()) {
        const std::vector<TriRef> tris = triangles();
        t = Clock::now();
        check_outer_angles(tris, m);
        set_.stats.ms_2b += ms_since(t);
        t = Clock::now();
        if (m.empty()) check_overlaps(tris, m);
        set_.stats.ms_2e += ms_since(t);
        if (m.empty()) {
          progress("step 2: " + std::to_string(tris.size()) + " envelope triangles, done after " +
                   std::to_string(set_.stats.bisections) + " bisections");
          return;
        }
        const EnvelopeStats& st = set_.stats;
        progress("step 2: " + std::to_string(tris.size()) + " envelope triangles, " +
                 std::to_string(m.pieces.size()) + " to bisect, " + std::to_string(m.joints.size()) +
                 " corners to shrink (so far: no apex " + std::to_string(st.fail_apex) + ", sj " +
                 std::to_string(st.fail_sj) + ", mips " + std::to_string(st.fail_mips) + ", outer angle " +
                 std::to_string(st.fail_outer_angle) + ", overlap " + std::to_string(st.fail_overlap) + ")");
      }
      apply(m);
    }
  }
};

}  // namespace

EnvelopeSet build_envelopes(CurveNetwork& net, const MeshOptions& options, const DomainSides& sides) {
  return Builder(net, options, sides).run();
}

}  // namespace certmesh::pipeline
