// Chew's second refinement algorithm on the exact CDT (see cdt/refine.hpp).
#include "certmesh/cdt/refine.hpp"

#include "offcenter.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/geom/circumcenter.hpp"
#include "certmesh/geom/predicates.hpp"
#include "certmesh/geom/segment.hpp"

#include <algorithm>
#include <queue>
#include <sstream>

namespace certmesh::cdt {
namespace {

constexpr auto next = next_local;
constexpr auto prev = prev_local;

// Angle at apex between the two directions is < 60°: dot > 0 and cross^2 < 3 dot^2.
bool sharper_than_60(const Point2& apex, const Point2& e1, const Point2& e2) {
  const Point2 u = e1 - apex, v = e2 - apex;
  const Rational d = dot(u, v);
  if (d.sign() <= 0) return false;
  const Rational c = cross(u, v);
  return c * c < 3 * d * d;
}

// Distances from the apex agree within relative 2^-10 (on squares: ratio in [1-2^-9, 1+2^-9]).
bool equidistant(const Point2& apex, const Point2& u, const Point2& w) {
  const Rational du = squared_distance(apex, u), dw = squared_distance(apex, w);
  const Rational tol = power_of_two(-9);
  return du <= (1 + tol) * dw && dw <= (1 + tol) * du;
}

// Index of the shortest edge of the triangle (ties: the lowest index).
int shortest_edge(const std::array<Point2, 3>& p) {
  int best = 0;
  Rational len = squared_distance(p[1], p[2]);
  for (int i = 1; i < 3; ++i) {
    const Rational l = squared_distance(p[next(i)], p[prev(i)]);
    if (l < len) {
      len = l;
      best = i;
    }
  }
  return best;
}

constexpr long kShellBits = kShellPrecisionBits;

// An input segment a vertex lies on: (A, B) with its parameter tau (point = A + tau (B - A)).
struct OnSegment {
  VertexId a, b;
  Rational tau;
};

class Refiner {
 public:
  Refiner(Triangulation& t, const RefineOptions& o) : t_(t), o_(o) {
    if (o_.tan_min_angle.sign() <= 0)
      throw std::invalid_argument("refine: tan(min angle) must be positive");
    if (o_.max_area && o_.max_area->sign() <= 0)
      throw std::invalid_argument("refine: max area must be positive");
    if (o_.rounding_k < 2 || o_.rounding_k > 200)
      throw std::invalid_argument("refine: rounding_k must be in [2, 200]");
    if (o_.max_edge && o_.max_edge->sign() <= 0)
      throw std::invalid_argument("refine: max edge must be positive");
    if (o_.max_area) twice_max_area_ = make_kernel_area_bound(2 * *o_.max_area);
    if (o_.max_edge) max_edge_squared_ = *o_.max_edge * *o_.max_edge;
    if (o_.offcenters) offcenter_scale_ = detail::offcenter_scale(o_.tan_min_angle);
    original_count_ = t_.vertex_count();
    input_segments_.resize(original_count_);
    sharp_.assign(original_count_, 0);
    for (std::uint32_t i = 0; i < original_count_; ++i) {
      const VertexId v{i};
      if (!t_.is_vertex_live(v) || t_.constrained_degree(v) == 0) continue;
      std::vector<VertexId>& ends = input_segments_[i];
      for (TriangleId s : t_.star(v)) {
        const auto tv = t_.vertices(s);
        const int k = tv[0] == v ? 0 : (tv[1] == v ? 1 : 2);
        if (t_.is_constrained(s, prev(k))) ends.push_back(tv[next(k)]);  // edge (v, v+1)
      }
      for (std::size_t x = 0; x < ends.size(); ++x)
        for (std::size_t y = x + 1; y < ends.size(); ++y)
          if (kernel_sharper_than_60(t_.kernel_point(v), t_.kernel_point(ends[x]),
                                     t_.kernel_point(ends[y])))
            sharp_[i] = 1;
    }
  }

  RefineStats run() {
    t_.set_journal(true);
    t_.for_each_triangle([&](TriangleId x) { consider(x); });
    while (!queue_.empty()) {
      const Entry e = queue_.top();
      queue_.pop();
      if (!t_.is_triangle_live(e.t) || t_.vertices(e.t) != e.v) continue;
      process(e);
      // Each changed triangle once, in the order of its first write.
      ++stamp_;
      if (seen_.size() < t_.triangle_capacity()) seen_.resize(t_.triangle_capacity(), 0);
      t_.take_journal(journal_);
      for (TriangleId x : journal_) {
        if (seen_[x.value] == stamp_) continue;
        seen_[x.value] = stamp_;
        if (t_.is_triangle_live(x)) consider(x);
      }
    }
    t_.set_journal(false);
    t_.for_each_triangle([&](TriangleId x) {
      if (in_domain(x) && skinny(x) && exempt(x)) ++stats_.exempt_triangles;
    });
    for (std::uint32_t i = 0; i < t_.vertex_count(); ++i) {
      const VertexId v{i};
      if (!t_.is_vertex_live(v)) continue;
      stats_.max_coordinate_bits =
          std::max({stats_.max_coordinate_bits, bit_length(t_.point(v).x), bit_length(t_.point(v).y)});
    }
    return stats_;
  }

 private:
  struct Entry {
    TriangleId t;
    std::array<VertexId, 3> v;
    std::int64_t key;      // larger first
    std::uint64_t serial;  // then first in, first out
    friend bool operator<(const Entry& a, const Entry& b) {
      return a.key != b.key ? a.key < b.key : a.serial > b.serial;
    }
  };

  bool in_domain(TriangleId x) const {
    return o_.in_domain ? o_.in_domain(x) : t_.region_tag(x) >= 0;
  }
  std::array<Point2, 3> points(TriangleId x) const {
    const auto v = t_.vertices(x);
    return {t_.point(v[0]), t_.point(v[1]), t_.point(v[2])};
  }
  bool skinny(TriangleId x) const {
    const auto v = t_.vertices(x);
    return !kernel_all_angles_at_least(t_.kernel_point(v[0]), t_.kernel_point(v[1]),
                                       t_.kernel_point(v[2]),
                                       o_.tan_min_angle_of ? o_.tan_min_angle_of(x) : o_.tan_min_angle);
  }
  bool too_large(TriangleId x) const {
    const auto v = t_.vertices(x);
    if (o_.max_edge)
      for (int i = 0; i < 3; ++i)
        if (squared_length(t_.point(v[next(i)]) - t_.point(v[i])) > max_edge_squared_) return true;
    if (!o_.max_area) return false;
    return kernel_compare_twice_area(t_.kernel_point(v[0]), t_.kernel_point(v[1]),
                                     t_.kernel_point(v[2]), twice_max_area_) > 0;
  }

  // Input segments through v: (A, B) pairs with v's parameter.
  std::vector<OnSegment> segments_of(VertexId v) const {
    std::vector<OnSegment> out;
    if (v.value < original_count_) {
      for (VertexId e : input_segments_[v.value]) out.push_back({v, e, Rational(0)});
    } else if (v.value - original_count_ < on_segment_.size() &&
               on_segment_[v.value - original_count_]) {
      out.push_back(*on_segment_[v.value - original_count_]);
    }
    return out;
  }

  // v lies on an input segment (an input vertex with constrained edges, or a split point).
  bool on_input_segment(VertexId v) const {
    if (v.value < original_count_) return !input_segments_[v.value].empty();
    const std::size_t i = v.value - original_count_;
    return i < on_segment_.size() && on_segment_[i].has_value();
  }

  bool exempt(TriangleId x) const {
    const auto v = t_.vertices(x);
    // Only vertices on input segments can be exempt; skip the rest cheaply.
    int on_segments = 0;
    for (VertexId y : v) on_segments += on_input_segment(y);
    if (on_segments < 2) return false;
    const int i = kernel_shortest_edge(t_.kernel_point(v[0]), t_.kernel_point(v[1]),
                                       t_.kernel_point(v[2]));
    const VertexId u = v[next(i)], w = v[prev(i)];
    if (!on_input_segment(u) || !on_input_segment(w)) return false;
    for (const OnSegment& su : segments_of(u))
      for (const OnSegment& sw : segments_of(w))
        for (VertexId apex : {su.a, su.b}) {
          if (apex == u || apex == w || apex.value >= original_count_ || !sharp_[apex.value])
            continue;
          const VertexId e1 = apex == su.a ? su.b : su.a;
          if (sw.a != apex && sw.b != apex) continue;
          const VertexId e2 = apex == sw.a ? sw.b : sw.a;
          if (e1 == e2) continue;
          if (!is_sharp_corner_pair(t_.point(apex), t_.point(e1), t_.point(e2), t_.point(u),
                                    t_.point(w)))
            continue;
          if (!o_.tan_exempt_corner_below ||
              !angle_at_least(t_.point(e1) - t_.point(apex), t_.point(e2) - t_.point(apex),
                              angle_from_tan(*o_.tan_exempt_corner_below)))
            return true;
        }
    return false;
  }

  void consider(TriangleId x) {
    if (!in_domain(x)) return;
    if (too_large(x) || (skinny(x) && !exempt(x))) {
      // Largest circumradius first (to 2^-20 in log2 R^2): on the benchmark PSLG this gives
      // about Triangle's point count, 11% fewer than first-in-first-out.
      const auto v = t_.vertices(x);
      const std::int64_t key = kernel_circumradius_key(
          t_.kernel_point(v[0]), t_.kernel_point(v[1]), t_.kernel_point(v[2]), o_.fine_order_at_any_width);
      queue_.push({x, v, key, serial_++});
    }
  }

  void count_insertion() {
    if (o_.on_insertion) o_.on_insertion();
    if (++inserted_ > o_.max_inserted_points) {
      std::ostringstream os;
      os << "refinement stopped: more than " << o_.max_inserted_points
         << " points inserted (limit " << o_.limit_name << "; a tiny max area or a very small "
            "feature?)";
      throw LimitError(os.str(), o_.limit_name);
    }
  }

  void process(const Entry& e) {
    // The rounded center must stay strictly inside the circumcircle (it is at most 2^-k r
    // from the center, so only small k can fail): retry finer grids, then the exact center.
    const auto tv = t_.vertices(e.t);
    const KernelPoint &ka = t_.kernel_point(tv[0]), &kb = t_.kernel_point(tv[1]),
                      &kc = t_.kernel_point(tv[2]);
    std::optional<KernelPoint> center;
    bool off = false;
    if (o_.offcenters && skinny(e.t)) {
      const int i = kernel_shortest_edge(ka, kb, kc);
      const KernelPoint* const v3[3] = {&ka, &kb, &kc};
      const Point2 &p = v3[next(i)]->p, &q = v3[prev(i)]->p;
      if (const auto o = detail::offcenter(p, q, v3[i]->p, offcenter_scale_)) {
        off = true;
        const Rational l2 = squared_distance(p, q);
        for (int k = o_.rounding_k; k <= o_.rounding_k + 24 && !center; k += 8) {
          KernelPoint kq = make_kernel_point(round_to_dyadic_grid(*o, grid_exponent_for(l2, k)));
          if (kernel_incircle(ka, kb, kc, kq) > 0) center = std::move(kq);
          else ++stats_.finer_rounding_retries;
        }
        if (!center) {
          center = make_kernel_point(*o);  // strictly between m and c: inside the circumcircle
          ++stats_.exact_center_fallbacks;
        }
      }
    }
    for (int k = o_.rounding_k; k <= o_.rounding_k + 24 && !center; k += 8) {
      std::optional<Point2> q = kernel_rounded_circumcenter(ka, kb, kc, k);
      if (!q) q = rounded_circumcenter(ka.p, kb.p, kc.p, k).p;
      KernelPoint kq = make_kernel_point(std::move(*q));
      if (kernel_incircle(ka, kb, kc, kq) > 0) center = std::move(kq);
      else ++stats_.finer_rounding_retries;
    }
    if (!center) {
      center = make_kernel_point(circumcenter(ka.p, kb.p, kc.p));
      ++stats_.exact_center_fallbacks;
    }
    const Point2& c = center->p;
    const auto blocked = t_.first_constraint_crossed(e.t, *center);
    if (!blocked) {
      count_insertion();
      const std::size_t before = t_.vertex_count();
      const VertexId v = t_.insert_point(std::move(*center), e.v[0]);
      if (t_.vertex_count() == before)
        throw std::logic_error("refine: a visible circumcenter coincides with a vertex");
      if (free_.size() <= v.value) free_.resize(v.value + 1, 0);
      free_[v.value] = 1;
      ++(off ? stats_.inserted_offcenters : stats_.inserted_circumcenters);
      return;
    }
    if (!t_.is_constrained(blocked->t, blocked->edge)) {
      std::ostringstream os;
      os << "refinement: the circumcenter " << c << " of a domain triangle lies outside the box; "
         << "the domain is not enclosed by constraints";
      throw InputError(os.str());
    }
    const auto bv = t_.vertices(blocked->t);
    split(bv[next(blocked->edge)], bv[prev(blocked->edge)]);
    // The triangle itself may survive the split; look at it again.
    if (t_.is_triangle_live(e.t) && t_.vertices(e.t) == e.v) consider(e.t);
  }

  // Parameter of v along input segment (A, B).
  Rational tau_of(VertexId v, VertexId a, VertexId b) const {
    if (v == a) return 0;
    if (v == b) return 1;
    return on_segment_[v.value - original_count_]->tau;
  }

  void split(VertexId u, VertexId w) {
    // The input segment (A, B) that the subsegment (u, w) belongs to.
    VertexId a = u, b = w;
    for (VertexId x : {u, w})
      if (x.value >= original_count_ && x.value - original_count_ < on_segment_.size() &&
          on_segment_[x.value - original_count_]) {
        a = on_segment_[x.value - original_count_]->a;
        b = on_segment_[x.value - original_count_]->b;
      }
    const Point2 &pa = t_.point(a), &pb = t_.point(b);
    const Rational tu = tau_of(u, a, b), tw = tau_of(w, a, b);
    Rational tau = (tu + tw) / 2;
    Point2 m = midpoint(t_.point(u), t_.point(w));
    const bool sharp_u = (u == a || u == b) && u.value < original_count_ && sharp_[u.value];
    const bool sharp_w = (w == a || w == b) && w.value < original_count_ && sharp_[w.value];
    if (sharp_u != sharp_w) {
      // Concentric shells: distance 2^j from the apex, 2^j in (L/3, 2L/3].
      const VertexId apex = sharp_u ? u : w;
      const Rational l2 = squared_distance(t_.point(u), t_.point(w));
      const long j = floor_log2(4 * l2 / 9) >= 0 ? floor_log2(4 * l2 / 9) / 2
                                                 : -((1 - floor_log2(4 * l2 / 9)) / 2);
      const Rational ab2 = squared_distance(pa, pb);
      const long e = floor_log2(ab2);
      const long h = e >= 0 ? e / 2 : -((1 - e) / 2);
      const Rational scaled = ab2 / power_of_two(2 * h);  // in [1, 16)
      const Rational ab_len = sqrt_lower(scaled, kShellBits + 8) * power_of_two(h);
      Rational rel = power_of_two(j) / ab_len;
      rel = round_to_dyadic(rel, kShellBits - floor_log2(rel));
      const Rational shell_tau = apex == a ? rel : 1 - rel;
      const Rational lo = std::min(tu, tw), hi = std::max(tu, tw);
      if (lo < shell_tau && shell_tau < hi) {
        tau = shell_tau;
        m = pa + tau * (pb - pa);
      }
    }
    count_insertion();
    const std::size_t before = t_.vertex_count();
    const VertexId v = t_.insert_point(m, u);
    if (t_.vertex_count() == before)
      throw std::logic_error("refine: subsegment split point already exists");
    if (on_segment_.size() <= v.value - original_count_)
      on_segment_.resize(v.value - original_count_ + 1);
    on_segment_[v.value - original_count_] = OnSegment{a, b, tau};
    ++stats_.split_segments;
    // Chew: delete the free vertices strictly inside the diametral circle of (u, w).
    const Point2 center = midpoint(t_.point(u), t_.point(w));
    const Rational r2 = squared_distance(t_.point(u), t_.point(w)) / 4;
    std::vector<VertexId> doomed, frontier{v};
    std::vector<VertexId> seen{v};
    while (!frontier.empty()) {
      const VertexId x = frontier.back();
      frontier.pop_back();
      for (TriangleId s : t_.star(x))
        for (VertexId y : t_.vertices(s)) {
          if (std::find(seen.begin(), seen.end(), y) != seen.end()) continue;
          seen.push_back(y);
          if (squared_distance(center, t_.point(y)) >= r2) continue;
          frontier.push_back(y);
          if (y.value < free_.size() && free_[y.value] && t_.constrained_degree(y) == 0)
            doomed.push_back(y);
        }
    }
    std::sort(doomed.begin(), doomed.end());
    for (VertexId y : doomed) {
      t_.remove_vertex(y);
      free_[y.value] = 0;
      ++stats_.deleted_vertices;
    }
  }

  Triangulation& t_;
  const RefineOptions& o_;
  KernelAreaBound twice_max_area_;
  Rational max_edge_squared_;
  Rational offcenter_scale_;  // s of src/cdt/offcenter.hpp
  std::size_t original_count_ = 0;
  std::vector<std::vector<VertexId>> input_segments_;  // other ends of constrained edges
  std::vector<char> sharp_;                            // original vertex is a sharp apex
  std::vector<std::optional<OnSegment>> on_segment_;   // by vertex id - original_count_
  std::vector<char> free_;                             // deletable circumcenter vertices
  std::priority_queue<Entry> queue_;
  std::uint64_t serial_ = 0;
  std::vector<std::uint64_t> seen_;  // journal de-duplication stamps by triangle slot
  std::vector<TriangleId> journal_;  // the changed triangles of one step
  std::uint64_t stamp_ = 0;
  std::size_t inserted_ = 0;
  RefineStats stats_;
};

}  // namespace

bool is_sharp_corner_pair(const Point2& apex, const Point2& end1, const Point2& end2,
                          const Point2& u, const Point2& w) {
  return sharper_than_60(apex, end1, end2) && equidistant(apex, u, w);
}

bool is_sharp_corner_triangle(const Triangulation& t, TriangleId tri,
                              const std::vector<std::array<Point2, 2>>& input_segments) {
  const auto v = t.vertices(tri);
  const std::array<Point2, 3> p{t.point(v[0]), t.point(v[1]), t.point(v[2])};
  const int i = shortest_edge(p);
  const Point2 &u = p[next(i)], &w = p[prev(i)];
  for (const auto& s1 : input_segments) {
    if (!point_on_segment(u, s1[0], s1[1])) continue;
    for (const auto& s2 : input_segments) {
      if (&s1 == &s2 || !point_on_segment(w, s2[0], s2[1])) continue;
      for (int k1 = 0; k1 < 2; ++k1)
        for (int k2 = 0; k2 < 2; ++k2) {
          const Point2& apex = s1[k1];
          if (apex != s2[k2] || apex == u || apex == w) continue;
          if (is_sharp_corner_pair(apex, s1[1 - k1], s2[1 - k2], u, w)) return true;
        }
    }
  }
  return false;
}

RefineStats refine(Triangulation& t, const RefineOptions& options) {
  return Refiner(t, options).run();
}

}  // namespace certmesh::cdt
