// Constraint insertion/removal, vertex removal and the visibility walk of the CDT.
#include "certmesh/cdt/triangulation.hpp"

#include "certmesh/geom/predicates.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace certmesh::cdt {
namespace {

constexpr auto next = next_local;
constexpr auto prev = prev_local;

int index_in(const std::array<VertexId, 3>& v, VertexId x) {
  return v[0] == x ? 0 : (v[1] == x ? 1 : (v[2] == x ? 2 : -1));
}

}  // namespace

std::optional<Triangulation::Conflict> Triangulation::insert_constraint(VertexId a, VertexId b,
                                                                        ConstraintOwner owner) {
  for (VertexId v : {a, b})
    if (v.value >= points_.size() || !vertex_tri_[v.value].valid())
      throw std::invalid_argument("cdt::insert_constraint: unknown vertex " +
                                  std::to_string(v.value));
  if (a == b)
    throw std::invalid_argument("cdt::insert_constraint: zero-length segment at vertex " +
                                std::to_string(a.value));
  const auto mark = [&](EdgeRef e) {
    auto& list = owners_[edge_key(a, b)];
    const auto pos = std::lower_bound(list.begin(), list.end(), owner);
    if (pos == list.end() || *pos != owner) list.insert(pos, owner);
    Tri& t = tris_[e.t.value];
    if (!((t.constrained >> e.edge) & 1u)) {
      t.constrained |= static_cast<std::uint8_t>(1u << e.edge);
      const TriangleId u = t.n[e.edge];
      if (!u.valid()) throw std::logic_error("cdt: constraint on a box side");
      Tri& tu = tris_[u.value];
      tu.constrained |= static_cast<std::uint8_t>(1u << edge_index(u, a, b));
      ++constrained_degree_[a.value];
      ++constrained_degree_[b.value];
    }
  };
  if (const auto e = find_edge(a, b)) {
    if (!tris_[e->t.value].n[e->edge].valid())
      throw std::invalid_argument("cdt::insert_constraint: segment lies on the box");
    mark(*e);
    return std::nullopt;
  }
  const auto through = [&](VertexId v) {
    Conflict c{Conflict::Kind::PassesThroughVertex, kNoVertex, kNoVertex, {}, v};
    return c;
  };
  // 1. Walk from a to b, collecting crossed triangles; nothing is modified here.
  std::vector<TriangleId> crossed;
  std::vector<VertexId> left, right;  // chains on each side of a->b, in walk order
  TriangleId t = kNoTriangle;
  int exit_edge = -1;
  for (TriangleId s : star(a)) {
    const Tri& tr = tris_[s.value];
    const int i = index_in(tr.v, a);
    const VertexId u = tr.v[next(i)], w = tr.v[prev(i)];
    const int ou = orient(a, u, b), ow = orient(a, w, b);
    if (ou == 0 && kernel_forward(points_[a.value], points_[u.value], points_[b.value]) > 0) return through(u);
    if (ow == 0 && kernel_forward(points_[a.value], points_[w.value], points_[b.value]) > 0) return through(w);
    if (ou > 0 && ow < 0) {
      t = s;
      exit_edge = i;
      break;
    }
  }
  if (!t.valid()) throw std::logic_error("cdt: no triangle at the constraint's start");
  VertexId R = tris_[t.value].v[next(exit_edge)], L = tris_[t.value].v[prev(exit_edge)];
  right.push_back(R);
  left.push_back(L);
  for (;;) {
    crossed.push_back(t);
    const Tri& tr = tris_[t.value];
    if ((tr.constrained >> exit_edge) & 1u) {
      Conflict c{Conflict::Kind::CrossesConstraint, R, L,
                 owners_.at(edge_key(R, L)), kNoVertex};
      return c;
    }
    const TriangleId nb = tr.n[exit_edge];
    if (!nb.valid()) throw std::logic_error("cdt: constraint walk left the box");
    const Tri& tn = tris_[nb.value];
    const int j = edge_index(nb, R, L);
    const VertexId x = tn.v[j];
    t = nb;
    if (x == b) {
      crossed.push_back(nb);
      break;
    }
    const int o = orient(a, b, x);
    if (o == 0) return through(x);
    if (o > 0) {
      exit_edge = edge_index(nb, R, x);
      L = x;
      left.push_back(x);
    } else {
      exit_edge = edge_index(nb, x, L);
      R = x;
      right.push_back(x);
    }
  }
  // 2. Re-triangulate the two pseudo-polygons on either side of the new edge.
  std::vector<std::array<VertexId, 3>> fresh;
  struct Job {
    VertexId a, b;
    std::vector<VertexId> chain;
  };
  std::vector<Job> jobs;
  jobs.push_back({a, b, left});
  jobs.push_back({b, a, std::vector<VertexId>(right.rbegin(), right.rend())});
  while (!jobs.empty()) {
    Job job = std::move(jobs.back());
    jobs.pop_back();
    if (job.chain.empty()) continue;
    // Among vertices on the same side of (a, b), circles through a and b are nested, so one
    // pass finds the vertex whose circle is empty; ties keep the first (deterministic).
    std::size_t c = 0;
    for (std::size_t k = 1; k < job.chain.size(); ++k)
      if (incircle(job.a, job.b, job.chain[c], job.chain[k]) > 0) c = k;
    const VertexId vc = job.chain[c];
    fresh.push_back({job.a, job.b, vc});
    jobs.push_back({job.a, vc, std::vector<VertexId>(job.chain.begin(), job.chain.begin() + c)});
    jobs.push_back({vc, job.b, std::vector<VertexId>(job.chain.begin() + c + 1, job.chain.end())});
  }
  const int region = tris_[crossed.front().value].region;
  replace(crossed, fresh, region);
  const auto e = find_edge(a, b);
  if (!e) throw std::logic_error("cdt: recovered segment is missing");
  mark(*e);
  return std::nullopt;
}

bool Triangulation::remove_constraint(VertexId a, VertexId b, ConstraintOwner owner) {
  if (a.value >= points_.size() || b.value >= points_.size() || a == b) return false;
  if (!vertex_tri_[a.value].valid() || !vertex_tri_[b.value].valid()) return false;
  const auto e = find_edge(a, b);
  if (!e || !is_constrained(e->t, e->edge)) return false;
  const auto it = owners_.find(edge_key(a, b));
  auto& list = it->second;
  const auto pos = std::lower_bound(list.begin(), list.end(), owner);
  if (pos == list.end() || *pos != owner) return false;
  list.erase(pos);
  if (!list.empty()) return true;
  owners_.erase(it);
  Tri& t = tris_[e->t.value];
  t.constrained &= static_cast<std::uint8_t>(~(1u << e->edge));
  const TriangleId u = t.n[e->edge];
  tris_[u.value].constrained &= static_cast<std::uint8_t>(~(1u << edge_index(u, a, b)));
  --constrained_degree_[a.value];
  --constrained_degree_[b.value];
  // The two sides now form one region; the edge may no longer be Delaunay.
  legalize_edges({{a, b}});
  return true;
}

void Triangulation::require_free_vertex(VertexId v, const char* what) const {
  if (v.value >= points_.size() || !vertex_tri_[v.value].valid())
    throw std::invalid_argument(std::string("cdt::") + what + ": unknown vertex " + std::to_string(v.value));
  if (is_box_vertex(v) || constrained_degree_[v.value] != 0)
    throw std::invalid_argument(std::string("cdt::") + what + ": vertex " + std::to_string(v.value) +
                                " is not free (box vertex or on a constraint)");
}

std::vector<VertexId> Triangulation::link(VertexId v) const {
  require_free_vertex(v, "link");
  std::vector<VertexId> poly;
  for (TriangleId t : star(v)) poly.push_back(tris_[t.value].v[next(index_in(tris_[t.value].v, v))]);
  return poly;
}

void Triangulation::replace_star(VertexId v, const std::vector<std::array<VertexId, 3>>& fresh) {
  require_free_vertex(v, "replace_star");
  const std::vector<TriangleId> around = star(v);
  if (fresh.size() + 2 != around.size())
    throw std::invalid_argument("cdt::replace_star: " + std::to_string(fresh.size()) + " triangles for a link of " +
                                std::to_string(around.size()) + " vertices");
  const int region = tris_[around.front().value].region;
  vertex_tri_[v.value] = kNoTriangle;
  --live_vertices_;
  replace(around, fresh, region);
  delaunay_ = false;
}

void Triangulation::flip_free_edge(TriangleId t, int i) {
  if (t.value >= tris_.size() || !tris_[t.value].live || i < 0 || i > 2)
    throw std::invalid_argument("cdt::flip_free_edge: no edge " + std::to_string(i) + " of triangle " + std::to_string(t.value));
  const Tri& tr = tris_[t.value];
  if (((tr.constrained >> i) & 1u) || !tr.n[i].valid())
    throw std::invalid_argument("cdt::flip_free_edge: edge " + std::to_string(i) + " of triangle " + std::to_string(t.value) +
                                " is constrained or on the box");
  const VertexId a = tr.v[i], b = tr.v[next(i)], c = tr.v[prev(i)];
  const VertexId d = tris_[tr.n[i].value].v[edge_index(tr.n[i], b, c)];
  if (orient(a, b, d) <= 0 || orient(a, d, c) <= 0)
    throw std::invalid_argument("cdt::flip_free_edge: the quadrilateral around edge " + std::to_string(i) +
                                " of triangle " + std::to_string(t.value) + " is not strictly convex");
  flip(t, i);
  delaunay_ = false;
}

void Triangulation::remove_vertex(VertexId v) {
  std::vector<VertexId> poly = link(v);  // CCW; checks that v is free
  const std::vector<TriangleId> around = star(v);
  const int region = tris_[around.front().value].region;
  // Ear clipping: an ear is a strictly convex corner whose closed triangle holds no other
  // link vertex; a simple polygon always has one. Lawson flips then make it Delaunay.
  std::vector<std::array<VertexId, 3>> fresh;
  while (poly.size() > 3) {
    const std::size_t n = poly.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const VertexId p0 = poly[(i + n - 1) % n], p1 = poly[i], p2 = poly[(i + 1) % n];
      if (orient(p0, p1, p2) <= 0) continue;
      bool empty = true;
      for (std::size_t k = 0; k < n && empty; ++k) {
        const VertexId q = poly[k];
        if (q == p0 || q == p1 || q == p2) continue;
        if (orient(p0, p1, q) >= 0 && orient(p1, p2, q) >= 0 && orient(p2, p0, q) >= 0)
          empty = false;
      }
      if (!empty) continue;
      fresh.push_back({p0, p1, p2});
      poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) throw std::logic_error("cdt: no ear in a vertex cavity");
  }
  fresh.push_back({poly[0], poly[1], poly[2]});
  vertex_tri_[v.value] = kNoTriangle;
  --live_vertices_;
  const std::vector<TriangleId> ids = replace(around, fresh, region);
  std::vector<std::array<VertexId, 2>> edges;
  for (TriangleId t : ids) {
    const Tri& tr = tris_[t.value];
    for (int i = 0; i < 3; ++i) edges.push_back({tr.v[next(i)], tr.v[prev(i)]});
  }
  legalize_edges(std::move(edges));
}

std::optional<Triangulation::EdgeRef> Triangulation::first_constraint_crossed(
    TriangleId from, const Point2& p) const {
  return first_constraint_crossed(from, make_kernel_point(p));
}

std::optional<Triangulation::EdgeRef> Triangulation::first_constraint_crossed(
    TriangleId from, const KernelPoint& kp) const {
  const Point2& p = kp.p;
  const Tri& t0 = tris_[from.value];
  // An interior point (barycentric 1/4, 1/4, 1/2) with the same denominators as the corners,
  // made only when the walk leaves `from` (often p lies in it).
  std::optional<KernelPoint> start;
  const auto interior = [&]() -> const KernelPoint& {
    if (!start)
      start = kernel_interior_point(points_[t0.v[0].value], points_[t0.v[1].value], points_[t0.v[2].value]);
    return *start;
  };
  const auto side = [&](VertexId x) { return kernel_orient(interior(), kp, points_[x.value]); };

  // p inside the closed triangle t: blocked only by a constrained edge through p.
  const auto contains = [&](TriangleId t, std::optional<EdgeRef>& result) {
    const Tri& tr = tris_[t.value];
    int o[3];
    for (int i = 0; i < 3; ++i) {
      o[i] = orient(tr.v[next(i)], tr.v[prev(i)], kp);
      if (o[i] < 0) return false;
    }
    result = std::nullopt;
    for (int i = 0; i < 3; ++i)
      if (o[i] == 0 && point(tr.v[next(i)]) != p && point(tr.v[prev(i)]) != p &&
          ((tr.constrained >> i) & 1u))
        result = EdgeRef{t, i};
    return true;
  };
  const auto constrained_at = [&](VertexId x) -> EdgeRef {
    for (TriangleId t : star(x)) {
      const int i = index_in(tris_[t.value].v, x);
      if (is_constrained(t, next(i))) return EdgeRef{t, next(i)};
      if (is_constrained(t, prev(i))) return EdgeRef{t, prev(i)};
    }
    throw std::logic_error("cdt: constrained vertex without constrained edge");
  };

  std::optional<EdgeRef> result;
  TriangleId t = from;
  VertexId at = kNoVertex;  // set when the segment passes exactly through a vertex
  for (;;) {
    if (at.valid()) {
      if (constrained_degree_[at.value] > 0) return constrained_at(at);
      const KernelPoint& kx = points_[at.value];
      bool found = false;
      for (TriangleId s : star(at)) {
        if (contains(s, result)) return result;
        const Tri& tr = tris_[s.value];
        const int i = index_in(tr.v, at);
        const VertexId u = tr.v[next(i)], w = tr.v[prev(i)];
        const int ou = orient(at, u, kp), ow = orient(at, w, kp);
        if (ou == 0 && kernel_forward(kx, points_[u.value], kp) > 0) { at = u; found = true; break; }
        if (ow == 0 && kernel_forward(kx, points_[w.value], kp) > 0) { at = w; found = true; break; }
        if (ou > 0 && ow < 0) {
          if (((tr.constrained >> i) & 1u) || !tr.n[i].valid()) return EdgeRef{s, i};
          t = tr.n[i];
          at = kNoVertex;
          found = true;
          break;
        }
      }
      if (!found) throw std::logic_error("cdt: visibility walk lost at a vertex");
      continue;
    }
    if (contains(t, result)) return result;
    const Tri& tr = tris_[t.value];
    int s[3];
    for (int k = 0; k < 3; ++k) s[k] = side(tr.v[k]);
    bool vertex_event = false;
    for (int k = 0; k < 3; ++k)
      if (s[k] == 0 && kernel_forward(interior(), points_[tr.v[k].value], kp) > 0) {
        at = tr.v[k];
        vertex_event = true;
        break;
      }
    if (vertex_event) continue;
    int exit_edge = -1;
    for (int i = 0; i < 3; ++i)
      if (s[next(i)] < 0 && s[prev(i)] > 0) exit_edge = i;
    if (exit_edge < 0) throw std::logic_error("cdt: visibility walk found no exit edge");
    if (((tr.constrained >> exit_edge) & 1u) || !tr.n[exit_edge].valid())
      return EdgeRef{t, exit_edge};
    t = tr.n[exit_edge];
  }
}

}  // namespace certmesh::cdt
