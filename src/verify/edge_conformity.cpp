// Shared edges of a mesh (verify/edge_conformity.hpp).
#include "certmesh/verify/edge_conformity.hpp"

#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/decimal.hpp"

#include <algorithm>
#include <map>

namespace certmesh::verify {

namespace {

std::string point_text(const Point2& p) { return "(" + to_decimal(p.x, 6) + ", " + to_decimal(p.y, 6) + ")"; }

}  // namespace

EdgeConformity check_shared_edges(const Mesh& mesh) {
  EdgeConformity r;
  struct Use {
    std::size_t t;
    int l;
  };
  std::map<std::pair<Point2, Point2>, std::vector<Use>> edges;
  std::vector<BezierTriangle> nets;
  std::vector<BernsteinTriangle<Rational>> weights;  // rational meshes only
  const bool rational = mesh.is_rational();
  nets.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    nets.push_back(mesh.element(t));
    if (rational) weights.push_back(mesh.rational_element(t).weights);
    const int n = nets.back().degree;
    for (int l = 0; l < 3; ++l) {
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
      r.boundary_edges.push_back({uses[0].t, uses[0].l});
      continue;
    }
    if (uses.size() > 2) {
      ++r.non_manifold;
      note("edge " + point_text(key.first) + "-" + point_text(key.second) + " is used by " +
           std::to_string(uses.size()) + " elements");
      continue;
    }
    ++r.interior;
    const auto ea = edge_net(nets[uses[0].t], uses[0].l);
    auto eb = edge_net(nets[uses[1].t], uses[1].l);
    const std::string who = "elements " + std::to_string(uses[0].t) + " (edge " + std::to_string(uses[0].l) +
                            ") and " + std::to_string(uses[1].t) + " (edge " + std::to_string(uses[1].l) + ")";
    if (ea.front() == eb.front()) {
      ++r.same_direction;
      note(who + " run their shared edge in the same direction (overlap or inconsistent orientation)");
      continue;
    }
    std::reverse(eb.begin(), eb.end());
    if (ea != eb) {
      ++r.mismatched;
      note(who + " share end points but not their edge control points (a gap or overlap)");
      continue;
    }
    if (!rational) continue;
    // Equal poles and equal weights, in the same order: the simple sufficient rule (an edge
    // reweighted by a Möbius map would trace the same points, but we do not accept that).
    const auto wa = edge_net(weights[uses[0].t], uses[0].l);
    auto wb = edge_net(weights[uses[1].t], uses[1].l);
    std::reverse(wb.begin(), wb.end());
    if (wa != wb) {
      ++r.mismatched;
      note(who + " share their edge control points but not their weights (a gap or overlap)");
    }
  }
  return r;
}

}  // namespace certmesh::verify
