// Implementation of src/io/gmsh_msh_model.hpp: from our exact mesh to Gmsh's view of it
// (rules in include/certmesh/io/gmsh_msh.hpp).
#include "gmsh_msh_model.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "certmesh/exact/error.hpp"
#include "certmesh/io/lagrange_triangle.hpp"

namespace certmesh::io::msh {
namespace {

using Ids = std::vector<std::size_t>;

// Lagrange node ids of local edge l of a triangle (Gmsh node order), from v_l to v_(l+1).
Ids edge_along(const Ids& tri, int l, int n) {
  Ids along{tri[static_cast<std::size_t>(l)]};
  for (int s = 0; s < n - 1; ++s) along.push_back(tri[static_cast<std::size_t>(3 + l * (n - 1) + s)]);
  along.push_back(tri[static_cast<std::size_t>((l + 1) % 3)]);
  return along;
}

// The same edge seen from either side gives the same key.
Ids edge_key(Ids along) {
  Ids back(along.rbegin(), along.rend());
  return std::min(along, back);
}

struct Side {
  std::size_t triangle;
  int edge;
};

// One mesh edge lying on input curves.
struct CurveEdgeInfo {
  std::map<std::size_t, Ids> along_curve;  // per input curve: nodes in that curve's direction
  std::size_t first_seen = 0;              // index of its first entry in Mesh::curve_edges
  EdgeKind kind = EdgeKind::Boundary;
  std::vector<Side> sides;                 // the triangles having this edge
  std::size_t entity = 0;                  // index into Model::curves
};

void require_writable_order(int order) {
  if (order < 1 || order > kMaxLagrangeOrder)
    throw InputError("MSH output supports element orders 1.." + std::to_string(kMaxLagrangeOrder) +
                     ", the mesh has order " + std::to_string(order));
}

}  // namespace

const char* to_string(EdgeKind k) {
  switch (k) {
    case EdgeKind::Boundary: return "boundary";
    case EdgeKind::Interface: return "interface";
    case EdgeKind::Embedded: return "embedded";
  }
  return "boundary";
}

Model build_model(const Mesh& mesh) {
  require_writable_order(mesh.order);
  const int n = mesh.order;
  Model m;
  m.order = n;
  LagrangeMesh lagrange = lagrange_mesh(mesh);
  const std::vector<Ids>& tri = lagrange.elements;

  // Regions: surface s for the s-th distinct region id.
  std::set<int> region_set;
  for (const MeshElement& e : mesh.triangles) region_set.insert(e.region);
  const std::vector<int> regions(region_set.begin(), region_set.end());
  auto rank_of_region = [&](int region) {
    return static_cast<std::size_t>(std::lower_bound(regions.begin(), regions.end(), region) - regions.begin());
  };

  // Mesh edges on input curves, each once, with the curves it lies on.
  std::map<Ids, CurveEdgeInfo> edges;
  std::size_t max_curve_plus_one = 0;
  for (std::size_t i = 0; i < mesh.curve_edges.size(); ++i) {
    const CurveEdge& ce = mesh.curve_edges[i];
    if (ce.triangle >= mesh.triangles.size() || ce.edge < 0 || ce.edge > 2)
      throw InputError("curve edge of curve " + std::to_string(ce.curve) + " refers to a missing triangle/edge");
    Ids along = edge_along(tri[ce.triangle], ce.edge, n);
    if (ce.t1 < ce.t0) std::reverse(along.begin(), along.end());  // follow the curve
    auto [it, fresh] = edges.try_emplace(edge_key(along));
    if (fresh) it->second.first_seen = i;
    it->second.along_curve.emplace(ce.curve, std::move(along));
    max_curve_plus_one = std::max(max_curve_plus_one, ce.curve + 1);
  }
  for (std::size_t t = 0; t < tri.size(); ++t)
    for (int l = 0; l < 3; ++l)
      if (auto it = edges.find(edge_key(edge_along(tri[t], l, n))); it != edges.end())
        it->second.sides.push_back({t, l});
  for (auto& [key, info] : edges) {
    if (info.sides.size() < 2) info.kind = EdgeKind::Boundary;
    else if (mesh.triangles[info.sides[0].triangle].region != mesh.triangles[info.sides[1].triangle].region)
      info.kind = EdgeKind::Interface;
    else info.kind = EdgeKind::Embedded;
  }

  // Physical groups. C = 1 + largest curve index, K = number of regions.
  const int C = static_cast<int>(max_curve_plus_one), K = static_cast<int>(regions.size());
  std::map<std::pair<std::size_t, EdgeKind>, int> group_tag;
  {
    std::set<std::pair<std::size_t, EdgeKind>> present;
    for (const auto& [key, info] : edges)
      for (const auto& [curve, along] : info.along_curve) present.insert({curve, info.kind});
    int extra = C + K;
    std::size_t previous = static_cast<std::size_t>(-1);
    for (const auto& [curve, kind] : present) {
      const int tag = curve != previous ? static_cast<int>(curve) + 1 : ++extra;
      previous = curve;
      group_tag[{curve, kind}] = tag;
      m.groups.push_back({1, tag, "curve " + std::to_string(curve) + " " + to_string(kind)});
    }
  }
  for (int s = 0; s < K; ++s)
    m.groups.push_back({2, C + 1 + s, "region " + std::to_string(regions[static_cast<std::size_t>(s)])});
  std::sort(m.groups.begin(), m.groups.end(),
            [](const PhysicalGroup& a, const PhysicalGroup& b) { return std::tie(a.dim, a.tag) < std::tie(b.dim, b.tag); });

  // Curve entities: one per (kind, set of input curves); lines in first-seen order.
  using EntityKey = std::tuple<std::size_t, EdgeKind, std::vector<std::size_t>>;
  std::map<EntityKey, std::vector<CurveEdgeInfo*>> by_entity;
  for (auto& [key, info] : edges) {
    std::vector<std::size_t> curves;
    for (const auto& [curve, along] : info.along_curve) curves.push_back(curve);
    by_entity[{curves.front(), info.kind, curves}].push_back(&info);
  }
  for (auto& [key, infos] : by_entity) {
    std::sort(infos.begin(), infos.end(),
              [](const CurveEdgeInfo* a, const CurveEdgeInfo* b) { return a->first_seen < b->first_seen; });
    CurveEntity ent;
    ent.kind = std::get<1>(key);
    ent.curves = std::get<2>(key);
    for (std::size_t c : ent.curves) ent.physical_tags.push_back(group_tag.at({c, ent.kind}));
    for (CurveEdgeInfo* info : infos) {
      info->entity = m.curves.size();
      // Gmsh line order: the end points, then the inner nodes, along the lowest curve.
      const Ids& along = info->along_curve.begin()->second;
      Ids line{along.front(), along.back()};
      line.insert(line.end(), along.begin() + 1, along.end() - 1);
      ent.lines.push_back(m.lines.size());
      m.lines.push_back(std::move(line));
      m.line_entity.push_back(m.curves.size());
    }
    m.curves.push_back(std::move(ent));
  }

  // Entity tags equal physical tags, so they are unique across dimensions too (getfem 5.4
  // takes the entity tags of MSH 4.1 files as its region numbers). A second entity of the
  // same lowest group (coinciding curves) gets a fresh tag after every physical tag.
  int fresh_tag = 0;
  for (const PhysicalGroup& g : m.groups) fresh_tag = std::max(fresh_tag, g.tag);
  std::set<int> used;
  for (CurveEntity& ent : m.curves) {
    ent.tag = used.insert(ent.physical_tags.front()).second ? ent.physical_tags.front() : ++fresh_tag;
    used.insert(ent.tag);
  }

  // Surface entities and the curve entities bounding them (sign: + where the line runs
  // counter-clockwise around the surface, as its triangle's own edge does).
  for (int s = 0; s < K; ++s)
    m.surfaces.push_back({C + 1 + s, regions[static_cast<std::size_t>(s)], C + 1 + s, {}, {}});
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    m.surfaces[rank_of_region(mesh.triangles[t].region)].triangles.push_back(t);
  std::vector<std::map<int, int>> bounding(m.surfaces.size());  // entity tag -> sign
  for (const auto& [key, info] : edges) {
    if (info.kind == EdgeKind::Embedded) continue;  // inside its surface, not bounding it
    const Ids& along = info.along_curve.begin()->second;
    for (const Side& side : info.sides) {
      const bool forward = tri[side.triangle][static_cast<std::size_t>(side.edge)] == along.front();
      const int tag = m.curves[info.entity].tag;
      bounding[rank_of_region(mesh.triangles[side.triangle].region)].emplace(tag, forward ? tag : -tag);
    }
  }
  for (std::size_t s = 0; s < m.surfaces.size(); ++s)
    for (const auto& [tag, signed_tag] : bounding[s]) m.surfaces[s].bounding_curves.push_back(signed_tag);

  // Nodes: each belongs to the first entity using it, curves before surfaces (MSH 4.1
  // lists them in blocks per entity); numbered by entity, then by first use.
  const std::size_t unowned = static_cast<std::size_t>(-1);
  std::vector<std::size_t> owner(lagrange.nodes.size(), unowned);
  for (std::size_t li = 0; li < m.lines.size(); ++li)
    for (std::size_t id : m.lines[li])
      if (owner[id] == unowned) owner[id] = m.line_entity[li];
  for (std::size_t s = 0; s < m.surfaces.size(); ++s)
    for (std::size_t t : m.surfaces[s].triangles)
      for (std::size_t id : tri[t])
        if (owner[id] == unowned) owner[id] = m.curves.size() + s;
  std::vector<std::size_t> order(lagrange.nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return owner[a] < owner[b]; });
  std::vector<std::size_t> renumber(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    renumber[order[k]] = k;
    m.nodes.push_back(std::move(lagrange.nodes[order[k]]));
    const std::size_t o = owner[order[k]];
    const bool on_curve = o < m.curves.size();
    const int dim = on_curve ? 1 : 2;
    const int tag = on_curve ? m.curves[o].tag : m.surfaces[o - m.curves.size()].tag;
    if (m.node_blocks.empty() || m.node_blocks.back().dim != dim || m.node_blocks.back().tag != tag)
      m.node_blocks.push_back({dim, tag, k, k});
    m.node_blocks.back().end = k + 1;
  }
  for (Ids& line : m.lines)
    for (std::size_t& id : line) id = renumber[id];
  m.triangle_nodes = std::move(lagrange.elements);
  for (Ids& ids : m.triangle_nodes)
    for (std::size_t& id : ids) id = renumber[id];
  return m;
}

}  // namespace certmesh::io::msh
