// The validator of the CDT (cdt/triangulation.hpp is_valid): topology, then exact geometry.
#include "certmesh/cdt/triangulation.hpp"

#include "certmesh/geom/predicates.hpp"

#include <sstream>

namespace certmesh::cdt {

namespace {
constexpr auto next = next_local;
constexpr auto prev = prev_local;
}  // namespace

bool Triangulation::is_valid(std::string* why) const {
  const auto fail = [&](const std::string& msg) {
    if (why) *why = msg;
    return false;
  };
  std::vector<char> used(points_.size(), 0);
  std::size_t live = 0;
  Rational area2 = 0;
  std::size_t constrained_sides = 0;
  std::vector<std::uint32_t> degree(points_.size(), 0);
  for (std::uint32_t ti = 0; ti < tris_.size(); ++ti) {
    const Tri& tr = tris_[ti];
    if (!tr.live) continue;
    ++live;
    const std::string name = "triangle " + std::to_string(ti);
    for (int i = 0; i < 3; ++i) {
      const VertexId v = tr.v[i];
      if (v.value >= points_.size() || !vertex_tri_[v.value].valid())
        return fail(name + " uses a dead or unknown vertex");
      used[v.value] = 1;
    }
    if (tr.v[0] == tr.v[1] || tr.v[1] == tr.v[2] || tr.v[0] == tr.v[2])
      return fail(name + " repeats a vertex");
    if (orient(tr.v[0], tr.v[1], tr.v[2]) <= 0) return fail(name + " is not counter-clockwise");
    area2 += cross(point(tr.v[1]) - point(tr.v[0]), point(tr.v[2]) - point(tr.v[0]));
    for (int i = 0; i < 3; ++i) {
      const VertexId a = tr.v[next(i)], b = tr.v[prev(i)];
      const TriangleId u = tr.n[i];
      const bool cons = (tr.constrained >> i) & 1u;
      const bool has_owners = owners_.count(edge_key(a, b)) != 0;
      if (cons != has_owners) return fail(name + ": constraint mark and owner list disagree");
      if (cons) {
        ++constrained_sides;
        ++degree[a.value];
        ++degree[b.value];
        if (owners_.at(edge_key(a, b)).empty()) return fail(name + ": constraint without owner");
      }
      if (!u.valid()) {
        const Point2 &pa = point(a), &pb = point(b);
        const bool on_side = (pa.x == pb.x && (pa.x == lo_.x || pa.x == hi_.x)) ||
                             (pa.y == pb.y && (pa.y == lo_.y || pa.y == hi_.y));
        if (!on_side) return fail(name + " has no neighbour across an inner edge");
        if (cons) return fail(name + ": a box side is marked constrained");
        continue;
      }
      if (u.value >= tris_.size() || !tris_[u.value].live)
        return fail(name + " has a dead neighbour");
      const Tri& tu = tris_[u.value];
      int j = -1;
      for (int q = 0; q < 3; ++q)
        if (tu.v[next(q)] == b && tu.v[prev(q)] == a) j = q;
      if (j < 0 || tu.n[j] != TriangleId{ti})
        return fail(name + ": neighbour " + std::to_string(u.value) + " is not symmetric");
      if ((((tu.constrained >> j) & 1u) != 0) != cons)
        return fail(name + ": constraint mark differs between the two sides");
      if (!cons && delaunay_ && incircle(tr.v[0], tr.v[1], tr.v[2], tu.v[j]) > 0)
        return fail(name + ": not constrained Delaunay across edge " + std::to_string(i));
    }
  }
  if (live != live_triangles_) return fail("live triangle count is wrong");
  if (constrained_sides != 2 * owners_.size())
    return fail("owner lists exist for edges that are not in the triangulation");
  std::size_t live_v = 0;
  for (std::uint32_t v = 0; v < points_.size(); ++v) {
    if (!vertex_tri_[v].valid()) continue;
    ++live_v;
    if (!used[v]) return fail("vertex " + std::to_string(v) + " is in no triangle");
    const Tri& tr = tris_[vertex_tri_[v].value];
    if (!tr.live || (tr.v[0].value != v && tr.v[1].value != v && tr.v[2].value != v))
      return fail("vertex " + std::to_string(v) + " points to a triangle without it");
    if (degree[v] != 2 * constrained_degree_[v])
      return fail("vertex " + std::to_string(v) + " has a wrong constrained degree");
  }
  if (live_v != live_vertices_) return fail("live vertex count is wrong");
  const Rational box2 = 2 * (hi_.x - lo_.x) * (hi_.y - lo_.y);
  if (area2 != box2) return fail("the triangles do not cover the box exactly");
  return true;
}

}  // namespace certmesh::cdt
