// Storage, point location and point insertion (Lawson flips) of the CDT; the validator is
// in triangulation_valid.cpp.
#include "certmesh/cdt/triangulation.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/predicates.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace certmesh::cdt {
namespace {

constexpr auto next = next_local;
constexpr auto prev = prev_local;

const std::vector<ConstraintOwner>& no_owners() {
  static const std::vector<ConstraintOwner> none;
  return none;
}

}  // namespace

Triangulation::Triangulation(const Point2& lo, const Point2& hi) : lo_(lo), hi_(hi) {
  if (!(lo.x < hi.x) || !(lo.y < hi.y)) {
    std::ostringstream os;
    os << "cdt::Triangulation: empty box " << lo << " .. " << hi;
    throw std::invalid_argument(os.str());
  }
  for (const Point2& p : {lo, Point2(hi.x, lo.y), hi, Point2(lo.x, hi.y)}) {
    points_.push_back(make_kernel_point(p));
    vertex_tri_.push_back(kNoTriangle);
    constrained_degree_.push_back(0);
  }
  live_vertices_ = 4;
  const TriangleId t0 = new_triangle(), t1 = new_triangle();
  write(t0, {VertexId{0}, VertexId{1}, VertexId{2}}, {kNoTriangle, t1, kNoTriangle}, 0, 0);
  write(t1, {VertexId{0}, VertexId{2}, VertexId{3}}, {kNoTriangle, kNoTriangle, t0}, 0, 0);
}

std::uint64_t Triangulation::edge_key(VertexId a, VertexId b) {
  const std::uint32_t x = std::min(a.value, b.value), y = std::max(a.value, b.value);
  return (std::uint64_t{x} << 32) | y;
}

const std::vector<ConstraintOwner>& Triangulation::owners(TriangleId t, int edge_i) const {
  if (!is_constrained(t, edge_i)) return no_owners();
  const Tri& tr = tris_[t.value];
  const auto it = owners_.find(edge_key(tr.v[next(edge_i)], tr.v[prev(edge_i)]));
  return it == owners_.end() ? no_owners() : it->second;
}

TriangleId Triangulation::new_triangle() {
  ++live_triangles_;
  if (!free_tris_.empty()) {
    const TriangleId t{free_tris_.back()};
    free_tris_.pop_back();
    tris_[t.value].live = true;
    return t;
  }
  tris_.push_back(Tri{});
  tris_.back().live = true;
  return TriangleId{static_cast<std::uint32_t>(tris_.size() - 1)};
}

void Triangulation::free_triangle(TriangleId t) {
  tris_[t.value].live = false;
  --live_triangles_;
  free_tris_.push_back(t.value);
}

void Triangulation::write(TriangleId t, std::array<VertexId, 3> v, std::array<TriangleId, 3> n,
                          std::uint8_t constrained, int region) {
  Tri& tr = tris_[t.value];
  tr.v = v;
  tr.n = n;
  tr.constrained = constrained;
  tr.region = region;
  tr.live = true;
  for (VertexId x : v) vertex_tri_[x.value] = t;
  if (journal_on_) journal_.push_back(t);
}

int Triangulation::edge_index(TriangleId u, VertexId a, VertexId b) const {
  const Tri& tr = tris_[u.value];
  for (int i = 0; i < 3; ++i) {
    const VertexId p = tr.v[next(i)], q = tr.v[prev(i)];
    if ((p == a && q == b) || (p == b && q == a)) return i;
  }
  return -1;
}

void Triangulation::relink(TriangleId outer, VertexId a, VertexId b, TriangleId now) {
  if (!outer.valid()) return;
  const int k = edge_index(outer, a, b);
  if (k < 0) throw std::logic_error("cdt: broken adjacency while relinking");
  tris_[outer.value].n[k] = now;
}

std::vector<TriangleId> Triangulation::star(VertexId v) const {
  std::vector<TriangleId> out;
  const TriangleId start = vertex_tri_[v.value];
  if (!start.valid()) return out;
  // Turn clockwise to a box side first (only box vertices have one), then collect CCW.
  TriangleId t = start;
  for (;;) {
    const Tri& tr = tris_[t.value];
    const int i = tr.v[0] == v ? 0 : (tr.v[1] == v ? 1 : 2);
    const TriangleId cw = tr.n[prev(i)];  // across edge (v, v(i+1))
    if (!cw.valid() || cw == start) break;
    t = cw;
  }
  const TriangleId first = t;
  for (;;) {
    out.push_back(t);
    const Tri& tr = tris_[t.value];
    const int i = tr.v[0] == v ? 0 : (tr.v[1] == v ? 1 : 2);
    const TriangleId ccw = tr.n[next(i)];  // across edge (v(i+2), v)
    if (!ccw.valid() || ccw == first) break;
    t = ccw;
  }
  return out;
}

std::optional<Triangulation::EdgeRef> Triangulation::find_edge(VertexId a, VertexId b) const {
  for (TriangleId t : star(a)) {
    const Tri& tr = tris_[t.value];
    for (int i = 0; i < 3; ++i)
      if (tr.v[next(i)] == a && tr.v[prev(i)] == b) return EdgeRef{t, i};
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------- location

TriangleId Triangulation::locate_kernel(const KernelPoint& p, TriangleId start) const {
  // Remembering stochastic visibility walk: the random first edge makes cycles impossible
  // (with probability one) also in constrained triangulations; the generator is a fixed
  // xorshift so runs are reproducible.
  TriangleId t = start;
  TriangleId came_from = kNoTriangle;
  for (std::size_t steps = 0;; ++steps) {
    const Tri& tr = tris_[t.value];
    rng_ ^= rng_ << 13;
    rng_ ^= rng_ >> 7;
    rng_ ^= rng_ << 17;
    const int r = static_cast<int>(rng_ % 3);
    bool moved = false;
    for (int k = 0; k < 3; ++k) {
      const int i = (r + k) % 3;
      const TriangleId nb = tr.n[i];
      if (nb == came_from && nb.valid()) continue;
      if (orient(tr.v[next(i)], tr.v[prev(i)], p) < 0) {
        if (!nb.valid()) throw std::logic_error("cdt: point location left the box");
        came_from = t;
        t = nb;
        moved = true;
        break;
      }
    }
    if (!moved) {
      // came_from's edge was skipped: p is on its inner side by construction of the step.
      return t;
    }
  }
}

TriangleId Triangulation::locate(const Point2& p, std::optional<TriangleId> hint) const {
  if (!(lo_.x <= p.x && p.x <= hi_.x && lo_.y <= p.y && p.y <= hi_.y)) {
    std::ostringstream os;
    os << "cdt::locate: point " << p << " outside the box " << lo_ << " .. " << hi_;
    throw std::invalid_argument(os.str());
  }
  TriangleId start = hint && hint->valid() && tris_[hint->value].live ? *hint : last_;
  if (!tris_[start.value].live) start = vertex_tri_[0];
  const TriangleId t = locate_kernel(make_kernel_point(p), start);
  last_ = t;
  return t;
}

// ---------------------------------------------------------------------------- insertion

VertexId Triangulation::add_vertex(KernelPoint&& kp) {
  points_.push_back(std::move(kp));
  vertex_tri_.push_back(kNoTriangle);
  constrained_degree_.push_back(0);
  ++live_vertices_;
  return VertexId{static_cast<std::uint32_t>(points_.size() - 1)};
}

VertexId Triangulation::insert_point(const Point2& p, std::optional<VertexId> hint) {
  return insert_point(make_kernel_point(p), hint);
}

VertexId Triangulation::insert_point(KernelPoint kp, std::optional<VertexId> hint) {
  const Point2& p = kp.p;
  // Strictly inside the box (the sides are axis-parallel: orientation against a side is the
  // comparison of one coordinate).
  if (!(lo_.x < p.x && p.x < hi_.x && lo_.y < p.y && p.y < hi_.y)) {
    std::ostringstream os;
    os << "cdt::insert_point: point " << p << " is not strictly inside the box " << lo_
       << " .. " << hi_;
    throw std::invalid_argument(os.str());
  }
  TriangleId start = last_;
  if (hint && hint->valid() && hint->value < vertex_tri_.size() &&
      vertex_tri_[hint->value].valid())
    start = vertex_tri_[hint->value];
  if (!tris_[start.value].live) start = vertex_tri_[0];
  const TriangleId t = locate_kernel(kp, start);
  const Tri& tr = tris_[t.value];
  int zero_edges = 0, edge = -1;
  for (int i = 0; i < 3; ++i) {
    if (orient(tr.v[next(i)], tr.v[prev(i)], kp) == 0) {
      ++zero_edges;
      edge = i;
    }
  }
  // On two edge lines: at their common vertex (the only point of the closed triangle there).
  if (zero_edges > 1)
    for (int i = 0; i < 3; ++i)
      if (points_[tr.v[i].value].p == p) {
        last_ = t;
        return tr.v[i];
      }
  if (zero_edges > 1) throw std::logic_error("cdt: point on two edges but not a vertex");
  const VertexId v = zero_edges == 1 ? split_edge(t, edge, std::move(kp)) : split_triangle(t, std::move(kp));
  last_ = vertex_tri_[v.value];
  return v;
}

namespace {

// Position of cell (x, y) along the Hilbert curve of a 2^bits x 2^bits grid.
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int bits) {
  const std::uint32_t n = std::uint32_t{1} << bits;
  std::uint64_t d = 0;
  for (std::uint32_t s = n / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += std::uint64_t{s} * s * ((3 * rx) ^ ry);
    if (ry == 0) {  // rotate the quadrant so the curve stays continuous
      if (rx == 1) {
        x = n - 1 - x;
        y = n - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

}  // namespace

std::vector<VertexId> Triangulation::insert_points(const std::vector<Point2>& pts) {
  constexpr int kBits = 16;
  const Rational cells = power_of_two(kBits) - 1;
  const auto cell = [&](const Rational& v, const Rational& lo, const Rational& hi) {
    Integer c = floor_to_integer((v - lo) / (hi - lo) * cells);
    if (c < 0) c = 0;
    if (c > cells) c = numerator_of(cells);
    return static_cast<std::uint32_t>(c);
  };
  std::vector<std::pair<std::uint64_t, std::size_t>> order;
  order.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    order.push_back({hilbert_index(cell(pts[i].x, lo_.x, hi_.x), cell(pts[i].y, lo_.y, hi_.y), kBits), i});
  std::sort(order.begin(), order.end());
  std::vector<VertexId> ids(pts.size());
  std::optional<VertexId> hint;
  for (const auto& [key, i] : order) {
    ids[i] = insert_point(pts[i], hint);
    hint = ids[i];
  }
  return ids;
}

VertexId Triangulation::split_triangle(TriangleId t, KernelPoint&& kp) {
  const VertexId p = add_vertex(std::move(kp));
  const Tri old = tris_[t.value];
  const auto [a, b, c] = old.v;
  const TriangleId t1 = t, t2 = new_triangle(), t3 = new_triangle();
  const auto bit = [&](int i) -> std::uint8_t { return (old.constrained >> i) & 1u; };
  // t1 = (p, b, c), t2 = (p, c, a), t3 = (p, a, b): edge 0 of each is an old edge.
  write(t1, {p, b, c}, {old.n[0], t2, t3}, bit(0), old.region);
  write(t2, {p, c, a}, {old.n[1], t3, t1}, bit(1), old.region);
  write(t3, {p, a, b}, {old.n[2], t1, t2}, bit(2), old.region);
  relink(old.n[1], c, a, t2);
  relink(old.n[2], a, b, t3);
  legalize_around(p, {t1, t2, t3});
  return p;
}

VertexId Triangulation::split_edge(TriangleId t, int i, KernelPoint&& kp) {
  const Tri ot = tris_[t.value];
  const VertexId a = ot.v[i], b = ot.v[next(i)], c = ot.v[prev(i)];  // edge (b, c)
  const TriangleId u = ot.n[i];
  if (!u.valid()) throw std::logic_error("cdt: split of a box side");
  const Tri ou = tris_[u.value];
  const int j = edge_index(u, b, c);
  const VertexId d = ou.v[j];  // u = (d, c, b)
  const bool cons = (ot.constrained >> i) & 1u;
  const VertexId p = add_vertex(std::move(kp));
  const auto tb = [&](int k) -> std::uint8_t { return (ot.constrained >> k) & 1u; };
  const auto ub = [&](int k) -> std::uint8_t { return (ou.constrained >> k) & 1u; };
  // t side: (p, c, a) reuses t, (p, a, b) new; u side: (p, b, d) reuses u, (p, d, c) new.
  const TriangleId t1 = t, t2 = new_triangle(), u1 = u, u2 = new_triangle();
  const std::uint8_t cbit = cons ? 1u : 0u;
  // Edge indices: in (p, c, a): edge0 = (c,a) old t edge opposite b = index next(i);
  // edge1 = (a, p) inner; edge2 = (p, c) half of the split edge.
  write(t1, {p, c, a}, {ot.n[next(i)], t2, u2},
        static_cast<std::uint8_t>(tb(next(i)) | (cbit << 2)), ot.region);
  write(t2, {p, a, b}, {ot.n[prev(i)], u1, t1},
        static_cast<std::uint8_t>(tb(prev(i)) | (cbit << 1)), ot.region);
  // u = (d, c, b) with d at j: edge (b, d) is opposite c = index next(j), (d, c) opposite b.
  write(u1, {p, b, d}, {ou.n[next(j)], u2, t2},
        static_cast<std::uint8_t>(ub(next(j)) | (cbit << 2)), ou.region);
  write(u2, {p, d, c}, {ou.n[prev(j)], t1, u1},
        static_cast<std::uint8_t>(ub(prev(j)) | (cbit << 1)), ou.region);
  relink(ot.n[prev(i)], a, b, t2);
  relink(ou.n[prev(j)], d, c, u2);
  if (cons) {
    auto node = owners_.extract(edge_key(b, c));
    owners_[edge_key(b, p)] = node.mapped();
    owners_[edge_key(p, c)] = std::move(node.mapped());
    constrained_degree_[p.value] = 2;
  }
  legalize_around(p, {t1, t2, u1, u2});
  return p;
}

std::array<TriangleId, 2> Triangulation::flip(TriangleId t, int i) {
  const Tri ot = tris_[t.value];
  const VertexId a = ot.v[i], b = ot.v[next(i)], c = ot.v[prev(i)];
  const TriangleId u = ot.n[i];
  const Tri ou = tris_[u.value];
  const int j = edge_index(u, b, c);
  const VertexId d = ou.v[j];  // u = (d, c, b)
  const auto tb = [&](int k) -> std::uint8_t { return (ot.constrained >> k) & 1u; };
  const auto ub = [&](int k) -> std::uint8_t { return (ou.constrained >> k) & 1u; };
  // New t = (a, b, d): edge0 (b,d) from u (opposite c = next(j)), edge1 (d,a) inner,
  // edge2 (a,b) from t (opposite c = prev(i)).
  // New u = (a, d, c): edge0 (d,c) from u (opposite b = prev(j)), edge1 (c,a) from t
  // (opposite b = next(i)), edge2 (a,d) inner.
  const TriangleId n_bd = ou.n[next(j)], n_ab = ot.n[prev(i)];
  const TriangleId n_dc = ou.n[prev(j)], n_ca = ot.n[next(i)];
  write(t, {a, b, d}, {n_bd, u, n_ab},
        static_cast<std::uint8_t>(ub(next(j)) | (tb(prev(i)) << 2)), ot.region);
  write(u, {a, d, c}, {n_dc, n_ca, t},
        static_cast<std::uint8_t>(ub(prev(j)) | (tb(next(i)) << 1)), ot.region);
  relink(n_bd, b, d, t);
  relink(n_ca, c, a, u);
  return {t, u};
}

bool Triangulation::edge_is_locally_delaunay(TriangleId t, int i) const {
  const Tri& tr = tris_[t.value];
  if (((tr.constrained >> i) & 1u) || !tr.n[i].valid()) return true;
  const TriangleId u = tr.n[i];
  const int j = edge_index(u, tr.v[next(i)], tr.v[prev(i)]);
  return incircle(tr.v[0], tr.v[1], tr.v[2], tris_[u.value].v[j]) <= 0;
}

void Triangulation::legalize_around(VertexId p, std::initializer_list<TriangleId> first) {
  std::vector<TriangleId>& stack = legalize_stack_;
  stack.assign(first.begin(), first.end());
  while (!stack.empty()) {
    const TriangleId t = stack.back();
    stack.pop_back();
    const Tri& tr = tris_[t.value];
    if (!tr.live || tr.v[0] != p) continue;
    if (edge_is_locally_delaunay(t, 0)) continue;
    const auto [x, y] = flip(t, 0);
    stack.push_back(x);
    stack.push_back(y);
  }
}

void Triangulation::legalize_edges(std::vector<std::array<VertexId, 2>> edges) {
  // Lawson's algorithm: every edge that may have stopped being locally Delaunay is on the
  // stack; each flip puts the four edges of its quadrilateral back.
  while (!edges.empty()) {
    const auto [a, b] = edges.back();
    edges.pop_back();
    if (!vertex_tri_[a.value].valid() || !vertex_tri_[b.value].valid()) continue;
    const auto e = find_edge(a, b);
    if (!e || edge_is_locally_delaunay(e->t, e->edge)) continue;
    const Tri& tr = tris_[e->t.value];
    const VertexId c = tr.v[e->edge];
    const TriangleId u = tr.n[e->edge];
    const VertexId d = tris_[u.value].v[edge_index(u, a, b)];
    flip(e->t, e->edge);
    edges.push_back({a, d});
    edges.push_back({d, b});
    edges.push_back({b, c});
    edges.push_back({c, a});
  }
}

std::vector<TriangleId> Triangulation::replace(const std::vector<TriangleId>& old,
                                               const std::vector<std::array<VertexId, 3>>& fresh,
                                               int region) {
  struct Outer {
    VertexId a, b;  // directed as in the old (inner) triangle
    TriangleId outer;
    bool constrained;
  };
  std::vector<Outer> boundary;
  const auto is_old = [&](TriangleId x) {
    return std::find(old.begin(), old.end(), x) != old.end();
  };
  for (TriangleId t : old) {
    const Tri& tr = tris_[t.value];
    for (int i = 0; i < 3; ++i)
      if (!is_old(tr.n[i]) || !tr.n[i].valid())
        boundary.push_back(
            {tr.v[next(i)], tr.v[prev(i)], tr.n[i], static_cast<bool>((tr.constrained >> i) & 1u)});
  }
  for (TriangleId t : old) free_triangle(t);
  std::vector<TriangleId> ids;
  ids.reserve(fresh.size());
  for (std::size_t k = 0; k < fresh.size(); ++k) ids.push_back(new_triangle());
  for (std::size_t k = 0; k < fresh.size(); ++k) {
    std::array<TriangleId, 3> n{kNoTriangle, kNoTriangle, kNoTriangle};
    std::uint8_t cons = 0;
    for (int i = 0; i < 3; ++i) {
      const VertexId a = fresh[k][next(i)], b = fresh[k][prev(i)];
      bool found = false;
      for (std::size_t m = 0; m < fresh.size() && !found; ++m) {
        if (m == k) continue;
        for (int q = 0; q < 3; ++q)
          if (fresh[m][next(q)] == b && fresh[m][prev(q)] == a) {
            n[i] = ids[m];
            found = true;
            break;
          }
      }
      if (found) continue;
      for (const Outer& o : boundary)
        if (o.a == a && o.b == b) {
          n[i] = o.outer;
          if (o.constrained) cons |= static_cast<std::uint8_t>(1u << i);
          relink(o.outer, a, b, ids[k]);
          found = true;
          break;
        }
      if (!found) throw std::logic_error("cdt: re-triangulation does not match its cavity");
    }
    write(ids[k], fresh[k], n, cons, region);
  }
  return ids;
}

}  // namespace certmesh::cdt
