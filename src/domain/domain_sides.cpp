// Domain sides of the curves from the faces of their arrangement (domain/domain_sides.hpp).
#include "certmesh/domain/domain_sides.hpp"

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

struct Cycle {
  std::vector<std::size_t> darts;  // dart d: curve d / 2, forward iff d is even
  Rational area;                   // signed, CCW positive
  BoundingBox box;
  std::size_t component = 0;
};

class FaceFinder {
 public:
  explicit FaceFinder(const CurveNetwork& net) : net_(net) {}

  // Faces and their domain flags; then side[c] for every curve of the network.
  DomainSides run(const FaceRules& rules) {
    trace_cycles();
    find_components();
    face_ = faces_of_cycles();
    domain_ = face_depths_odd();
    if (rules.all_faces)
      for (std::size_t f = 1; f < domain_.size(); ++f) domain_[f] = true;
    for (const Point2& h : rules.hole_points) {
      const std::string where = "hole point (" + to_decimal(h.x, 8) + ", " + to_decimal(h.y, 8) + ")";
      ErrorSite site = item_site("--hole", rules.source);
      site.point = std::array<Rational, 2>{h.x, h.y};
      for (std::size_t c = 0; c < net_.curves.size(); ++c)
        if (point_on_curve(h, net_.curves[c].curve))
          throw InputError(rules.source + ": " + where + " lies on " + net_.describe(c), site);
      const std::size_t f = face_at(h).first;
      if (f == 0) throw InputError(rules.source + ": " + where + " lies outside every loop", site);
      domain_[f] = false;
    }
    DomainSides out;
    out.side.resize(net_.curves.size());
    for (std::size_t c = 0; c < net_.curves.size(); ++c)
      for (int s = 0; s < 2; ++s)
        out.side[c][static_cast<std::size_t>(s)] = domain_[face_[cycle_of_[2 * c + static_cast<std::size_t>(s)]]];
    out.bounded_faces = bounded_count_;
    return out;
  }

  // The face (0: unbounded) holding a point on no curve: the innermost bounded cycle that
  // contains it (cycles are nested or apart), and whether that face is domain.
  std::pair<std::size_t, bool> face_at(const Point2& p) const {
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < cycles_.size(); ++i) {
      const Cycle& cy = cycles_[i];
      if (cy.area <= 0 || !in_box(p, cy.box)) continue;
      if (best && cycles_[*best].area <= cy.area) continue;
      if (inside(p, cy)) best = i;
    }
    const std::size_t f = best ? face_[*best] : 0;
    return {f, domain_[f]};
  }

 private:
  const CurveNetwork& net_;
  std::vector<Cycle> cycles_;
  std::vector<std::size_t> cycle_of_;        // per dart
  std::vector<std::size_t> outer_of_;        // per component: its outer cycle
  std::size_t bounded_count_ = 0;
  std::vector<std::size_t> face_;            // per cycle
  std::vector<bool> domain_;                 // per face

  std::size_t end_position(std::size_t joint, std::size_t curve, bool at_start) const {
    const Joint& j = net_.joints[joint];
    for (std::size_t k = 0; k < j.ends.size(); ++k)
      if (j.ends[k].curve == curve && j.ends[k].at_start == at_start) return k;
    throw std::logic_error("curve end missing at its joint");
  }

  // The dart that continues the boundary of the face on the Left of dart d.
  std::size_t next_dart(std::size_t d) const {
    const std::size_t c = d / 2;
    const bool forward = d % 2 == 0;
    const std::size_t ji = forward ? net_.end_joint[c] : net_.start_joint[c];
    const Joint& j = net_.joints[ji];
    const std::size_t k = end_position(ji, c, !forward);
    const CurveEnd& e = j.ends[(k + j.ends.size() - 1) % j.ends.size()];
    return 2 * e.curve + (e.at_start ? 0 : 1);
  }

  void trace_cycles() {
    const std::size_t darts = 2 * net_.curves.size();
    cycle_of_.assign(darts, kNone);
    for (std::size_t d0 = 0; d0 < darts; ++d0) {
      if (cycle_of_[d0] != kNone) continue;
      Cycle cy;
      std::vector<Point2> poles;
      for (std::size_t d = d0; cycle_of_[d] == kNone; d = next_dart(d)) {
        cycle_of_[d] = cycles_.size();
        cy.darts.push_back(d);
        const BezierCurve& c = net_.curves[d / 2].curve;
        cy.area += d % 2 == 0 ? x_dy_integral(c) : -x_dy_integral(c);
        poles.insert(poles.end(), c.poles.begin(), c.poles.end());
      }
      cy.box = bounding_box(poles);
      cycles_.push_back(std::move(cy));
    }
  }

  void find_components() {
    std::vector<std::size_t> parent(net_.joints.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](std::size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (std::size_t c = 0; c < net_.curves.size(); ++c) parent[find(net_.start_joint[c])] = find(net_.end_joint[c]);
    std::vector<std::size_t> id(net_.joints.size(), kNone);
    std::size_t count = 0;
    for (Cycle& cy : cycles_) {
      const std::size_t root = find(net_.start_joint[cy.darts.front() / 2]);
      if (id[root] == kNone) id[root] = count++;
      cy.component = id[root];
    }
    outer_of_.assign(count, kNone);
    for (std::size_t i = 0; i < cycles_.size(); ++i) {
      if (cycles_[i].area > 0) {
        ++bounded_count_;
        continue;
      }
      if (outer_of_[cycles_[i].component] != kNone)
        throw std::logic_error("two outer boundaries in one component of the curve network");
      outer_of_[cycles_[i].component] = i;
    }
  }

  // Whether p lies inside the closed chain of curves of a cycle, by the parity of the
  // crossings of a ray; rays that are degenerate for some curve are replaced by the next
  // direction of a fixed sequence (only finitely many directions from p are degenerate).
  bool inside(const Point2& p, const Cycle& cy) const {
    for (long i = 0; i < 4096; ++i) {
      const Point2 dir(Rational(1), Rational(i % 2 == 0 ? i / 2 : -(i + 1) / 2));
      std::size_t crossings = 0;
      bool degenerate = false;
      for (std::size_t d : cy.darts) {
        const auto n = ray_crossings(p, dir, net_.curves[d / 2].curve);
        if (!n) {
          degenerate = true;
          break;
        }
        crossings += static_cast<std::size_t>(*n);
      }
      if (!degenerate) return crossings % 2 == 1;
    }
    throw std::logic_error("no ray from a joint avoids the joints and tangents of a curve loop");
  }

  static bool in_box(const Point2& p, const BoundingBox& b) {
    return b.lo.x <= p.x && p.x <= b.hi.x && b.lo.y <= p.y && p.y <= b.hi.y;
  }

  // Face index per cycle: 0 the unbounded face, then one per bounded cycle.
  std::vector<std::size_t> faces_of_cycles() const {
    std::vector<std::size_t> face(cycles_.size(), 0);
    std::size_t next = 1;
    for (std::size_t i = 0; i < cycles_.size(); ++i)
      if (cycles_[i].area > 0) face[i] = next++;
    for (std::size_t comp = 0; comp < outer_of_.size(); ++comp) {
      const std::size_t outer = outer_of_[comp];
      const Point2& p = net_.curves[cycles_[outer].darts.front() / 2].curve.front();
      std::optional<std::size_t> best;
      for (std::size_t i = 0; i < cycles_.size(); ++i) {
        const Cycle& cy = cycles_[i];
        if (cy.area <= 0 || cy.component == comp || !in_box(p, cy.box)) continue;
        if (best && cycles_[*best].area <= cy.area) continue;
        if (inside(p, cy)) best = i;
      }
      face[outer] = best ? face[*best] : 0;
    }
    return face;
  }

  // Depth = fewest curves crossed from the unbounded face (BFS over faces); odd depths are
  // the domain. Faces are indexed as in faces_of_cycles.
  std::vector<bool> face_depths_odd() const {
    std::vector<std::vector<std::size_t>> adj(bounded_count_ + 1);
    for (std::size_t c = 0; c < net_.curves.size(); ++c) {
      const std::size_t a = face_[cycle_of_[2 * c]], b = face_[cycle_of_[2 * c + 1]];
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
    std::vector<bool> odd(depth.size());
    for (std::size_t f = 0; f < depth.size(); ++f) odd[f] = depth[f] % 2 == 1;
    return odd;
  }
};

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

DomainSides classify_domain_sides(const CurveNetwork& net, const std::vector<bool>& loop_input,
                                  const FaceRules& rules) {
  CurveNetwork loops;
  loops.order = net.order;
  std::vector<std::size_t> in_loops(net.curves.size(), kNone);
  for (std::size_t c = 0; c < net.curves.size(); ++c) {
    const NetworkCurve& nc = net.curves[c];
    if (nc.is_virtual || !loop_input.at(nc.input_index)) continue;
    in_loops[c] = loops.curves.size();
    loops.curves.push_back(nc);
  }
  loops.rebuild_joints();
  FaceFinder faces(loops);
  const DomainSides of_loops = faces.run(rules);
  DomainSides out;
  out.bounded_faces = of_loops.bounded_faces;
  out.side.resize(net.curves.size());
  for (std::size_t c = 0; c < net.curves.size(); ++c) {
    if (in_loops[c] != kNone) {
      out.side[c] = of_loops.side[in_loops[c]];
    } else {
      // a feature curve touches loop curves at most at its ends: its middle lies in a face
      const auto [face, domain] = faces.face_at(evaluate(net.curves[c].curve, Rational(1, 2)));
      out.side[c] = {domain, domain};
      out.unenclosed += face == 0;
    }
    out.exterior_sides += !out.side[c][0] + !out.side[c][1];
  }
  return out;
}

}  // namespace certmesh::domain
