// Domain sides of the curves from the faces of their arrangement (domain/domain_sides.hpp).
#include "certmesh/domain/domain_sides.hpp"

#include "face_arrangement.hpp"

#include "certmesh/bezier/control_hull.hpp"
#include "certmesh/bezier/curve_ray.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"

#include <deque>
#include <map>
#include <numeric>
#include <optional>
#include <stdexcept>

namespace certmesh::domain {

namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

// One curve's share of the winding numbers: crossing it from its Right to its Left side
// raises the winding number of `group` by `sign` (a CCW contour has its inside on the Left).
struct Contribution {
  std::size_t group;
  int sign;
};

// Nesting depth of every face: fewest loop curves crossed from the unbounded face (BFS).
std::vector<long> nesting_depths(const FaceArrangement& arr, const CurveNetwork& loops) {
  std::vector<std::vector<std::size_t>> adj(arr.face_count());
  for (std::size_t c = 0; c < loops.curves.size(); ++c) {
    const std::size_t a = arr.face_beside(c, 0), b = arr.face_beside(c, 1);
    if (a == b) continue;
    adj[a].push_back(b);
    adj[b].push_back(a);
  }
  std::vector<long> depth(adj.size(), -1);
  std::deque<std::size_t> q{0};
  depth[0] = 0;
  while (!q.empty()) {
    const std::size_t f = q.front();
    q.pop_front();
    for (std::size_t g : adj[f])
      if (depth[g] < 0) {
        depth[g] = depth[f] + 1;
        q.push_back(g);
      }
  }
  return depth;
}

// The nesting rule (curve JSON by default): odd depths are domain; an even face stays a
// hole only if every loop curve around it has the domain on its other side and no feature
// curve lies in it, so that no input curve ends up with the exterior on both sides.
std::vector<bool> nesting_rule(const FaceArrangement& arr, const CurveNetwork& loops, const std::vector<bool>& holds_curves,
                               std::size_t& kept) {
  const std::vector<long> depth = nesting_depths(arr, loops);
  std::vector<bool> odd(depth.size()), domain(depth.size());
  for (std::size_t f = 0; f < depth.size(); ++f) domain[f] = odd[f] = depth[f] % 2 == 1;
  auto keep = [&](std::size_t f) {
    if (f == 0 || domain[f]) return;
    domain[f] = true;
    ++kept;
  };
  for (std::size_t f = 1; f < depth.size(); ++f)
    if (holds_curves[f]) keep(f);
  for (std::size_t c = 0; c < loops.curves.size(); ++c) {
    const std::size_t a = arr.face_beside(c, 0), b = arr.face_beside(c, 1);
    if (odd[a] || odd[b]) continue;
    keep(a);
    keep(b);
  }
  return domain;
}

using Windings = std::map<std::size_t, long>;  // group -> winding number, zeros left out

Windings crossed(Windings w, const std::vector<Contribution>& along, int direction) {
  for (const Contribution& k : along) {
    long& v = w[k.group];
    v += direction * k.sign;
    if (v == 0) w.erase(k.group);
  }
  return w;
}

// Winding numbers of every face per group (BFS from the unbounded face, where all are 0),
// InputError when they are not defined (a group's curves are not closed oriented contours:
// two ways round give two numbers).
std::vector<Windings> face_windings(const FaceArrangement& arr, const CurveNetwork& loops,
                                    const std::vector<std::vector<Contribution>>& contributions,
                                    const std::vector<ContourGroup>& groups, const std::string& source) {
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> adj(arr.face_count());  // (face, curve)
  for (std::size_t c = 0; c < loops.curves.size(); ++c) {
    adj[arr.face_beside(c, 1)].push_back({arr.face_beside(c, 0), c});
    adj[arr.face_beside(c, 0)].push_back({arr.face_beside(c, 1), c});
  }
  std::vector<std::optional<Windings>> w(arr.face_count());
  w[0] = Windings{};
  std::deque<std::size_t> q{0};
  while (!q.empty()) {
    const std::size_t f = q.front();
    q.pop_front();
    for (const auto& [g, c] : adj[f]) {
      const int direction = arr.face_beside(c, 1) == f ? 1 : -1;  // Right to Left raises
      Windings there = crossed(*w[f], contributions[c], direction);
      if (!w[g]) {
        w[g] = std::move(there);
        q.push_back(g);
      } else if (*w[g] != there && g != f) {
        const std::size_t group = contributions[c].empty() ? 0 : contributions[c].front().group;
        throw InputError(source + ": the curves of " + (group < groups.size() ? groups[group].name : "the input") +
                             " do not form closed oriented contours (around " + loops.describe(c) +
                             " the winding number has two values), so its fill rule does not define a domain",
                         loops.site(source, {c}));
      }
    }
  }
  std::vector<Windings> out;
  for (auto& x : w) out.push_back(x ? std::move(*x) : Windings{});
  return out;
}

bool fills(FillRule rule, long winding) { return rule == FillRule::NonZero ? winding != 0 : winding % 2 != 0; }

}  // namespace

std::string DomainSides::is_valid(const CurveNetwork& net) const {
  if (side.size() > net.curves.size()) return "domain sides for more curves than the network has";
  for (std::size_t c = side.size(); c < net.curves.size(); ++c)
    if (!net.curves[c].is_virtual) return "no domain sides for " + net.describe(c);
  std::size_t exterior = 0;
  for (const auto& s : side) exterior += !s[0] + !s[1];
  if (exterior != exterior_sides) return "exterior_sides does not count the sides outside the domain";
  return {};
}

DomainSides all_sides_domain(const CurveNetwork& net) {
  DomainSides out;
  out.side.assign(net.curves.size(), {true, true});
  return out;
}

std::vector<bool> loop_curves(const CurveInput& input) {
  // vertices: distinct end points; edges: curves (a closed curve is a loop at one vertex).
  // A curve is on a cycle iff it is not a bridge: Tarjan's low-link, iteratively, by edge
  // so that parallel curves (two curves between the same points) form a cycle.
  std::map<Point2, std::size_t> vertex;
  std::vector<std::array<std::size_t, 2>> ends;
  for (const InputCurve& c : input.curves) {
    std::array<std::size_t, 2> e{};
    for (int k = 0; k < 2; ++k) {
      const Point2& p = k == 0 ? c.curve.poles.front() : c.curve.poles.back();
      e[static_cast<std::size_t>(k)] = vertex.emplace(p, vertex.size()).first->second;
    }
    ends.push_back(e);
  }
  std::vector<std::vector<std::size_t>> incident(vertex.size());
  for (std::size_t c = 0; c < ends.size(); ++c) {
    incident[ends[c][0]].push_back(c);
    if (ends[c][1] != ends[c][0]) incident[ends[c][1]].push_back(c);
  }
  std::vector<bool> on_cycle(ends.size(), true);
  std::vector<std::size_t> order(vertex.size(), kNone), low(vertex.size(), 0);
  std::size_t clock = 0;
  struct Frame {
    std::size_t v, via, next;  // vertex, edge it was reached by, next incident index
  };
  for (std::size_t root = 0; root < vertex.size(); ++root) {
    if (order[root] != kNone) continue;
    std::vector<Frame> stack{{root, kNone, 0}};
    order[root] = low[root] = clock++;
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.next < incident[f.v].size()) {
        const std::size_t e = incident[f.v][f.next++];
        if (e == f.via) continue;
        const std::size_t w = ends[e][0] == f.v ? ends[e][1] : ends[e][0];
        if (order[w] == kNone) {
          order[w] = low[w] = clock++;
          stack.push_back({w, e, 0});
        } else {
          low[f.v] = std::min(low[f.v], order[w]);
        }
        continue;
      }
      const Frame done = f;
      stack.pop_back();
      if (stack.empty()) break;
      Frame& parent = stack.back();
      low[parent.v] = std::min(low[parent.v], low[done.v]);
      if (low[done.v] > order[parent.v]) on_cycle[done.via] = false;  // a bridge
    }
  }
  return on_cycle;
}

namespace {

// Whether the input fills by winding numbers: it has contour groups, or a fill rule is asked.
bool by_winding(const CurveInput& input, const FaceRules& rules) { return !input.groups.empty() || rules.fill_rule; }

bool group_filled(const CurveInput& input, std::size_t input_curve) {
  if (input.groups.empty()) return true;
  const std::size_t g = input.curves[input_curve].group;
  return g < input.groups.size() && input.groups[g].filled;
}

// The group contributions of a loop-network curve: its own input curve and its aliases
// (coinciding input curves, domain/network.hpp), each by its direction along the curve.
std::vector<Contribution> contributions_of(const NetworkCurve& nc, const CurveInput& input) {
  std::vector<Contribution> out;
  auto add = [&](std::size_t input_curve, bool forward) {
    if (!group_filled(input, input_curve)) return;
    out.push_back({input.groups.empty() ? 0 : input.curves[input_curve].group, forward ? 1 : -1});
  };
  add(nc.input_index, nc.input_t0 < nc.input_t1);
  for (const CurveAlias& al : nc.aliases) add(al.input_index, al.input_t_start < al.input_t_end);
  return out;
}

// Domain faces by the groups' fill rules: inside some filled group.
std::vector<bool> winding_rule(const FaceArrangement& arr, const CurveNetwork& loops,
                               const std::vector<std::vector<Contribution>>& contributions, const CurveInput& input,
                               const FaceRules& rules) {
  const std::vector<Windings> w = face_windings(arr, loops, contributions, input.groups, rules.source);
  std::vector<bool> domain(arr.face_count(), false);
  for (std::size_t f = 1; f < w.size(); ++f)
    for (const auto& [group, winding] : w[f]) {
      const FillRule rule = rules.fill_rule ? *rules.fill_rule
                            : group < input.groups.size() ? input.groups[group].fill_rule
                                                          : FillRule::EvenOdd;
      if (fills(rule, winding)) domain[f] = true;
    }
  return domain;
}

// --hole points make their faces holes (InputError on a curve or outside every loop).
void apply_hole_points(std::vector<bool>& domain, const FaceArrangement& arr, const CurveNetwork& loops,
                       const FaceRules& rules) {
  for (const Point2& h : rules.hole_points) {
    const std::string where = "hole point (" + to_decimal(h.x, 8) + ", " + to_decimal(h.y, 8) + ")";
    ErrorSite site = item_site("--hole", rules.source);
    site.point = std::array<Rational, 2>{h.x, h.y};
    for (std::size_t c = 0; c < loops.curves.size(); ++c)
      if (point_on_curve(h, seen_from(loops.curves[c].curve, loops.curves[c].weights, h)))
        throw InputError(rules.source + ": " + where + " lies on " + loops.describe(c), site);
    const std::size_t f = arr.face_at(h);
    if (f == 0) throw InputError(rules.source + ": " + where + " lies outside every loop", site);
    domain[f] = false;
  }
}

}  // namespace

namespace {

// The faces of the loop curves of a network and which of them are domain.
struct FaceClassification {
  CurveNetwork loops;
  std::vector<std::size_t> in_loops;  // per network curve: its index in loops, or kNone
  std::vector<std::size_t> feature_face;  // per network curve that is a feature curve
  std::optional<FaceArrangement> arr;
  std::vector<bool> domain;  // per face
  std::size_t kept_faces = 0;

  FaceClassification(const CurveNetwork& net, const CurveInput& input, const std::vector<bool>& loop_input,
                     const FaceRules& rules) {
    const bool winding = by_winding(input, rules);
    loops.order = net.order;
    in_loops.assign(net.curves.size(), kNone);
    std::vector<std::vector<Contribution>> contributions;
    for (std::size_t c = 0; c < net.curves.size(); ++c) {
      const NetworkCurve& nc = net.curves[c];
      if (nc.is_virtual || !loop_input.at(nc.input_index)) continue;
      if (winding && contributions_of(nc, input).empty()) continue;  // stroke only: a feature curve
      in_loops[c] = loops.curves.size();
      loops.curves.push_back(nc);
      contributions.push_back(contributions_of(nc, input));
    }
    loops.rebuild_joints();
    arr.emplace(loops);
    // feature curves touch loop curves at most at their ends: their middles lie in faces
    feature_face.assign(net.curves.size(), kNone);
    std::vector<bool> holds_curves(arr->face_count(), false);
    for (std::size_t c = 0; c < net.curves.size(); ++c)
      if (in_loops[c] == kNone && !net.curves[c].is_virtual) {
        feature_face[c] = arr->face_at(evaluate(net.curves[c].curve, net.curves[c].weights, Rational(1, 2)));
        holds_curves[feature_face[c]] = true;
      }
    domain = winding ? winding_rule(*arr, loops, contributions, input, rules)
                     : nesting_rule(*arr, loops, holds_curves, kept_faces);
    if (rules.all_faces)
      for (std::size_t f = 1; f < domain.size(); ++f) domain[f] = true;
    apply_hole_points(domain, *arr, loops, rules);
  }
};

}  // namespace

DomainSides classify_domain_sides(const CurveNetwork& net, const CurveInput& input, const std::vector<bool>& loop_input,
                                  const FaceRules& rules) {
  const FaceClassification fc(net, input, loop_input, rules);
  DomainSides out;
  out.kept_faces = fc.kept_faces;
  out.bounded_faces = fc.arr->bounded_faces();
  out.side.resize(net.curves.size());
  for (std::size_t c = 0; c < net.curves.size(); ++c) {
    if (fc.in_loops[c] != kNone) {
      out.side[c] = {fc.domain[fc.arr->face_beside(fc.in_loops[c], 0)], fc.domain[fc.arr->face_beside(fc.in_loops[c], 1)]};
    } else if (fc.feature_face[c] != kNone) {
      out.side[c] = {fc.domain[fc.feature_face[c]], fc.domain[fc.feature_face[c]]};
      out.unenclosed += fc.feature_face[c] == 0;
    } else {
      out.side[c] = {true, true};  // a virtual curve (none exist before step 1)
    }
    out.exterior_sides += !out.side[c][0] + !out.side[c][1];
  }
  return out;
}

std::vector<bool> points_in_domain(const CurveNetwork& net, const CurveInput& input, const std::vector<bool>& loop_input,
                                   const FaceRules& rules, const std::vector<Point2>& points) {
  const FaceClassification fc(net, input, loop_input, rules);
  std::vector<bool> out;
  for (const Point2& p : points) out.push_back(fc.domain[fc.arr->face_at(p)]);
  return out;
}

}  // namespace certmesh::domain
