// certmesh/cdt/triangulation.hpp — exact constrained Delaunay triangulation of a box.
//
// Paper Sec. 5.2 steps 2e and 3 (the linear mesh) and Sec. 5.2.2 (the incremental CDT of the
// envelope intersection test: constraints are tried one by one, a conflicting one is
// reported and leaves the triangulation unchanged, and constraints can be taken out again).
//
// Conventions
//   Triangle t has vertices v0, v1, v2 in counter-clockwise order; neighbour i and edge i are
//   opposite vertex i, so edge i runs from v(i+1) to v(i+2):
//
//              v2
//             /  \            edge 0 = (v1, v2), neighbour 0 beyond it
//     edge 1 /    \ edge 0    edge 1 = (v2, v0)
//           /  t   \          edge 2 = (v0, v1)
//         v0 ------ v1
//            edge 2
//
//   The box [lo, hi] given at construction has its corners as vertices 0..3 (lo, (hi.x, lo.y),
//   hi, (lo.x, hi.y)); all later points lie strictly inside it, so the triangles always cover
//   the box, and the neighbour beyond a box side is kNoTriangle. Box sides are not constraints.
//
//   Constrained edges carry a sorted list of owners (caller tags); an edge may have several.
//
//   Tie rule (cocircular points): an edge is flipped only when the opposite vertex is strictly
//   inside the circumcircle (incircle > 0). So with cocircular points the result depends on the
//   insertion order only — deterministic, never on addresses or hash order. Every triangle's
//   circumcircle has no visible vertex strictly inside (constrained Delaunay property).
//
//   Region tags: every triangle carries an int tag (0 initially). Splits and flips copy the tag
//   of the triangle they replace; classify_regions() (regions.hpp) writes region ids into them,
//   and refinement uses them to know which new triangles belong to the domain.
//
// Not thread-safe, not even for queries: locate() remembers its last triangle and a seed.
// All predicates are exact (cdt/kernel.hpp). Misuse by the caller (points outside the box,
// removing a constrained vertex) throws std::invalid_argument naming the item.
#pragma once

#include "certmesh/cdt/ids.hpp"
#include "certmesh/cdt/kernel.hpp"
#include "certmesh/geom/point.hpp"

#include <array>
#include <initializer_list>
#include <cstddef>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace certmesh::cdt {

class Triangulation {
 public:
  Triangulation(const Point2& lo, const Point2& hi);

  // Inserts p, or returns the vertex already at exactly p. hint: a nearby vertex (location
  // starts in one of its triangles); otherwise the walk starts at the last touched triangle.
  // A point on a constrained edge splits it; both halves keep its owners.
  VertexId insert_point(const Point2& p, std::optional<VertexId> hint = std::nullopt);
  // The same for a point already in kernel form (make_kernel_point(p)); taken by value so
  // that a temporary is moved into the vertex table, not copied.
  VertexId insert_point(KernelPoint p, std::optional<VertexId> hint = std::nullopt);

  // Inserts many points in a spatially coherent order (Hilbert curve on a 2^16 grid of the
  // box), each located from the previous one: near-linear instead of O(n^1.5) walks for
  // scattered input. Returns the ids in input order. Same result as inserting them one by one
  // in that order (the order matters only for cocircular ties).
  std::vector<VertexId> insert_points(const std::vector<Point2>& points);

  struct Conflict {
    enum class Kind { CrossesConstraint, PassesThroughVertex } kind;
    VertexId a, b;                        // CrossesConstraint: the constrained edge crossed
    std::vector<ConstraintOwner> owners;  // its owners
    VertexId vertex;                      // PassesThroughVertex: the vertex inside the segment
  };
  // Makes segment (a, b) a constrained edge owned by `owner`. The walk from a to b checks for
  // conflicts before anything is modified: on conflict the triangulation is unchanged.
  std::optional<Conflict> insert_constraint(VertexId a, VertexId b, ConstraintOwner owner);
  // Removes one ownership; with no owner left the edge is free and the Delaunay property is
  // restored by flips. False if (a, b) is not a constrained edge with that owner (also when a
  // point inserted on it has split it: remove the pieces then).
  bool remove_constraint(VertexId a, VertexId b, ConstraintOwner owner);
  // Removes a free vertex (not a box vertex, on no constrained edge); its cavity is
  // re-triangulated and made constrained Delaunay again. The id is never reused.
  void remove_vertex(VertexId v);
  // The link polygon of a free vertex v (the other corners of its star, CCW), the polygon
  // that remove_vertex and replace_star re-triangulate.
  std::vector<VertexId> link(VertexId v) const;
  // Removes free vertex v (as remove_vertex) and triangulates its link polygon by `fresh`
  // (CCW triples of link vertices covering it, as the caller chose them) without Delaunay
  // flips: for bound-preserving coarsening (pipeline), which picks the re-triangulation by
  // quality instead. The triangulation stays conforming and constrained but is no longer
  // constrained Delaunay: is_valid() stops checking that property from then on.
  void replace_star(VertexId v, const std::vector<std::array<VertexId, 3>>& fresh);
  // Flips free interior edge i of t, whose two triangles must form a strictly convex
  // quadrilateral (std::invalid_argument otherwise), whatever the Delaunay property says:
  // the other quality-driven edit of coarsening; like replace_star it ends the Delaunay
  // checks of is_valid(). t and its neighbour keep their ids.
  void flip_free_edge(TriangleId t, int i);

  // ---- queries
  std::size_t vertex_count() const { return points_.size(); }  // ids ever issued
  std::size_t live_vertex_count() const { return live_vertices_; }
  bool is_vertex_live(VertexId v) const { return vertex_tri_[v.value].valid(); }
  const Point2& point(VertexId v) const { return points_[v.value].p; }
  const KernelPoint& kernel_point(VertexId v) const { return points_[v.value]; }
  bool is_box_vertex(VertexId v) const { return v.value < 4; }
  // Number of constrained edges at v (0 for a free vertex).
  std::size_t constrained_degree(VertexId v) const { return constrained_degree_[v.value]; }

  std::size_t triangle_count() const { return live_triangles_; }
  std::size_t triangle_capacity() const { return tris_.size(); }  // bound of TriangleId values
  bool is_triangle_live(TriangleId t) const { return tris_[t.value].live; }
  std::array<VertexId, 3> vertices(TriangleId t) const { return tris_[t.value].v; }
  std::array<TriangleId, 3> neighbours(TriangleId t) const { return tris_[t.value].n; }
  bool is_constrained(TriangleId t, int edge_i) const {
    return (tris_[t.value].constrained >> edge_i) & 1u;
  }
  // Owners of edge i of t (empty for a free edge).
  const std::vector<ConstraintOwner>& owners(TriangleId t, int edge_i) const;
  int region_tag(TriangleId t) const { return tris_[t.value].region; }
  void set_region_tag(TriangleId t, int tag) { tris_[t.value].region = tag; }

  // f(TriangleId) for every live triangle, in increasing id order (deterministic).
  template <class F>
  void for_each_triangle(F&& f) const {
    for (std::uint32_t i = 0; i < tris_.size(); ++i)
      if (tris_[i].live) f(TriangleId{i});
  }

  // Triangles around v in counter-clockwise order (for a box vertex: from one box side to the
  // other).
  std::vector<TriangleId> star(VertexId v) const;
  // A triangle t and index i with edge i of t = (a, b) in this direction, if (a, b) is an edge.
  struct EdgeRef {
    TriangleId t;
    int edge;
  };
  std::optional<EdgeRef> find_edge(VertexId a, VertexId b) const;

  // Triangle containing p (p may be on its boundary); walking from hint (or the last one).
  TriangleId locate(const Point2& p, std::optional<TriangleId> hint = std::nullopt) const;

  // Walks the segment from the centroid of `from` to p. Returns the first constrained edge
  // that the segment crosses or touches (p on it counts; so does passing exactly through a
  // vertex on a constrained edge: that edge is returned), or the box side it would leave
  // through (is_constrained false there), or nullopt when p is visible from `from`.
  std::optional<EdgeRef> first_constraint_crossed(TriangleId from, const Point2& p) const;
  std::optional<EdgeRef> first_constraint_crossed(TriangleId from, const KernelPoint& p) const;

  // Topology, orientation, coverage of the box and the constrained Delaunay property (unless
  // replace_star was used), all exact. On failure `why` (if given) says what and where.
  bool is_valid(std::string* why = nullptr) const;

  // Journal of changed triangles: while enabled, every triangle slot written is appended
  // (refinement drains it to find the new triangles). Slots may repeat or be dead by then.
  void set_journal(bool on) { journal_on_ = on; journal_.clear(); }
  std::vector<TriangleId> take_journal() { return std::exchange(journal_, {}); }
  // The same into `out` (its old contents dropped), keeping both buffers' capacity: no
  // allocation per refinement step.
  void take_journal(std::vector<TriangleId>& out) {
    out.swap(journal_);
    journal_.clear();
  }

 private:
  struct Tri {
    std::array<VertexId, 3> v;
    std::array<TriangleId, 3> n;
    std::uint8_t constrained = 0;  // bit i: edge i
    bool live = false;
    int region = 0;
  };

  // predicates on vertices / points
  int orient(VertexId a, VertexId b, VertexId c) const {
    return kernel_orient(points_[a.value], points_[b.value], points_[c.value]);
  }
  int orient(VertexId a, VertexId b, const KernelPoint& c) const {
    return kernel_orient(points_[a.value], points_[b.value], c);
  }
  int incircle(VertexId a, VertexId b, VertexId c, VertexId d) const {
    return kernel_incircle(points_[a.value], points_[b.value], points_[c.value],
                           points_[d.value]);
  }

  TriangleId new_triangle();
  void free_triangle(TriangleId t);
  void write(TriangleId t, std::array<VertexId, 3> v, std::array<TriangleId, 3> n,
             std::uint8_t constrained, int region);
  // In neighbour u, the index of the edge (a, b) (either direction); -1 if none.
  int edge_index(TriangleId u, VertexId a, VertexId b) const;
  void relink(TriangleId outer, VertexId a, VertexId b, TriangleId now);
  static std::uint64_t edge_key(VertexId a, VertexId b);

  TriangleId locate_kernel(const KernelPoint& p, TriangleId start) const;
  VertexId add_vertex(KernelPoint&& kp);
  VertexId split_triangle(TriangleId t, KernelPoint&& kp);
  VertexId split_edge(TriangleId t, int i, KernelPoint&& kp);
  // Flips edge i of t (must be free and interior); returns the two new triangles, both with
  // the old vertex v_i of t at index 0.
  std::array<TriangleId, 2> flip(TriangleId t, int i);
  void legalize_around(VertexId p, std::initializer_list<TriangleId> first);
  bool edge_is_locally_delaunay(TriangleId t, int i) const;
  void legalize_edges(std::vector<std::array<VertexId, 2>> edges);
  // invalid_argument unless v is a live free vertex (`what` names the caller).
  void require_free_vertex(VertexId v, const char* what) const;
  // Replaces the triangles `old` by triangles `fresh` (CCW vertex triples) covering the same
  // polygon; neighbours are stitched by edges, constraint marks of the boundary kept.
  std::vector<TriangleId> replace(const std::vector<TriangleId>& old,
                                  const std::vector<std::array<VertexId, 3>>& fresh, int region);

  std::vector<KernelPoint> points_;
  std::vector<TriangleId> vertex_tri_;  // one triangle at each live vertex
  std::vector<std::uint32_t> constrained_degree_;
  std::vector<Tri> tris_;
  std::vector<std::uint32_t> free_tris_;
  std::unordered_map<std::uint64_t, std::vector<ConstraintOwner>> owners_;  // lookups only
  std::size_t live_triangles_ = 0, live_vertices_ = 0;
  Point2 lo_, hi_;
  mutable TriangleId last_{0};
  mutable std::uint64_t rng_ = 0x9e3779b97f4a7c15ull;
  bool journal_on_ = false;
  bool delaunay_ = true;  // false after replace_star
  std::vector<TriangleId> journal_;
  std::vector<TriangleId> legalize_stack_;  // legalize_around's, kept for its capacity
};

}  // namespace certmesh::cdt
