// Tests of the exact constrained Delaunay triangulation.
#include <doctest/doctest.h>

#include "certmesh/cdt/regions.hpp"
#include "certmesh/cdt/triangulation.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/geom/circumcenter.hpp"
#include "certmesh/geom/predicates.hpp"
#include "certmesh/geom/segment.hpp"

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace certmesh;
using namespace certmesh::cdt;

namespace {

void require_valid(const Triangulation& t) {
  std::string why;
  const bool ok = t.is_valid(&why);
  INFO(why);
  REQUIRE(ok);
}

// Every triangle's circumcircle is empty of all live vertices (unconstrained Delaunay).
bool brute_force_delaunay(const Triangulation& t) {
  bool ok = true;
  t.for_each_triangle([&](TriangleId id) {
    const auto v = t.vertices(id);
    for (std::uint32_t k = 0; k < t.vertex_count() && ok; ++k) {
      const VertexId x{k};
      if (!t.is_vertex_live(x) || x == v[0] || x == v[1] || x == v[2]) continue;
      if (incircle(t.point(v[0]), t.point(v[1]), t.point(v[2]), t.point(x)) > 0) ok = false;
    }
  });
  return ok;
}

// Triangles (by points, rotated to start at the smallest) and constrained edges with owners:
// independent of slot numbering.
std::vector<std::string> canonical(const Triangulation& t) {
  std::vector<std::string> out;
  t.for_each_triangle([&](TriangleId id) {
    const auto v = t.vertices(id);
    std::array<Point2, 3> p{t.point(v[0]), t.point(v[1]), t.point(v[2])};
    const auto m = std::min_element(p.begin(), p.end()) - p.begin();
    std::rotate(p.begin(), p.begin() + m, p.end());
    std::ostringstream os;
    os << "T" << p[0] << p[1] << p[2];
    out.push_back(os.str());
    for (int i = 0; i < 3; ++i) {
      if (!t.is_constrained(id, i)) continue;
      Point2 a = t.point(v[(i + 1) % 3]), b = t.point(v[(i + 2) % 3]);
      if (b < a) std::swap(a, b);
      std::ostringstream es;
      es << "C" << a << b;
      for (ConstraintOwner o : t.owners(id, i)) es << ' ' << o;
      out.push_back(es.str());
    }
  });
  std::sort(out.begin(), out.end());
  return out;
}

Point2 ip(long x, long y) { return Point2(Rational(x), Rational(y)); }

bool edge_constrained(const Triangulation& t, VertexId a, VertexId b) {
  const auto e = t.find_edge(a, b);
  return e && t.is_constrained(e->t, e->edge);
}

}  // namespace

TEST_CASE("empty box is two valid triangles") {
  Triangulation t(ip(0, 0), ip(4, 3));
  require_valid(t);
  CHECK(t.triangle_count() == 2);
  CHECK(t.live_vertex_count() == 4);
  for (std::uint32_t i = 0; i < 4; ++i) CHECK(t.is_box_vertex(VertexId{i}));
}

TEST_CASE("random integer points are Delaunay (brute force)") {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<long> coord(-1000, 1000);
  Triangulation t(ip(-2000, -2000), ip(2000, 2000));
  std::vector<VertexId> ids;
  for (int i = 0; i < 300; ++i) {
    const Point2 p = ip(coord(rng), coord(rng));
    const VertexId v = t.insert_point(p);
    CHECK(t.point(v) == p);
    ids.push_back(v);
    if (i % 50 == 0) require_valid(t);
  }
  require_valid(t);
  CHECK(brute_force_delaunay(t));
  // Euler: a triangulation of a box with n vertices (4 on the hull) has 2n - 2 - 4 triangles.
  CHECK(t.triangle_count() == 2 * t.live_vertex_count() - 6);
}

TEST_CASE("random rational and large dyadic points (all predicate paths)") {
  std::mt19937 rng(777);
  std::uniform_int_distribution<long> num(-100000, 100000), den(51, 97);
  Triangulation t(ip(-2000, -2000), ip(2000, 2000));
  for (int i = 0; i < 120; ++i)
    t.insert_point(Point2(Rational(num(rng), den(rng)), Rational(num(rng), den(rng))));
  require_valid(t);
  CHECK(brute_force_delaunay(t));
  // Dyadic points with ~50-bit mantissas: the Integer fallback of incircle.
  Triangulation d(ip(-2, -2), ip(2, 2));
  std::uniform_int_distribution<long long> big(-(1LL << 50), 1LL << 50);
  const Rational scale = power_of_two(-50);
  for (int i = 0; i < 120; ++i) d.insert_point(Point2(Rational(big(rng)) * scale, Rational(big(rng)) * scale));
  // Near-cocircular tiny perturbations of one circle stress the exact signs.
  for (int i = 0; i < 40; ++i) {
    const long k = i % 4;
    const Rational eps = Rational(big(rng) % 5) * power_of_two(-56);
    const Point2 q = k == 0 ? Point2(Rational(1) + eps, Rational(0))
                   : k == 1 ? Point2(Rational(0), Rational(1) + eps)
                   : k == 2 ? Point2(Rational(-1), eps)
                            : Point2(eps, Rational(-1));
    d.insert_point(q);
  }
  require_valid(d);
  CHECK(brute_force_delaunay(d));
}

TEST_CASE("duplicates return the existing vertex") {
  Triangulation t(ip(0, 0), ip(10, 10));
  const VertexId a = t.insert_point(ip(3, 4));
  const VertexId b = t.insert_point(ip(6, 2));
  CHECK(t.insert_point(ip(3, 4)) == a);
  CHECK(t.insert_point(Point2(Rational(12, 2), Rational(2)), a) == b);
  CHECK(t.live_vertex_count() == 6);
  require_valid(t);
}

TEST_CASE("grid points (massively cocircular) and collinear sets") {
  Triangulation t(ip(-1, -1), ip(21, 21));
  std::mt19937 rng(99);
  std::vector<Point2> pts;
  for (long x = 0; x <= 20; ++x)
    for (long y = 0; y <= 20; ++y) pts.push_back(ip(x, y));
  std::shuffle(pts.begin(), pts.end(), rng);
  for (const Point2& p : pts) t.insert_point(p);
  require_valid(t);
  CHECK(brute_force_delaunay(t));
  CHECK(t.live_vertex_count() == 441 + 4);

  Triangulation c(ip(-1, -50), ip(101, 50));
  for (long x = 0; x <= 100; x += 3) c.insert_point(ip(x, 0));       // on one line
  for (long x = 100; x >= 0; x -= 7) c.insert_point(ip(x, 0));       // and again, between
  require_valid(c);
  CHECK(brute_force_delaunay(c));
}

TEST_CASE("hinted insertion gives the same triangulation") {
  std::mt19937 rng(5);
  std::uniform_int_distribution<long> coord(1, 999);
  std::vector<Point2> pts;
  for (int i = 0; i < 200; ++i) pts.push_back(ip(coord(rng), coord(rng)));
  Triangulation a(ip(0, 0), ip(1000, 1000)), b(ip(0, 0), ip(1000, 1000));
  VertexId last{0};
  for (const Point2& p : pts) {
    a.insert_point(p);
    last = b.insert_point(p, last);
  }
  require_valid(b);
  // Generic points (no four cocircular is not guaranteed, so compare Delaunay-ness only).
  CHECK(brute_force_delaunay(b));
  CHECK(a.triangle_count() == b.triangle_count());
}

TEST_CASE("constraint insertion: recovery, touching, conflicts leave the CDT unchanged") {
  std::mt19937 rng(2024);
  std::uniform_int_distribution<long> coord(1, 199);
  Triangulation t(ip(0, 0), ip(200, 200));
  for (int i = 0; i < 150; ++i) t.insert_point(ip(coord(rng), coord(rng)));
  const VertexId a = t.insert_point(Point2(Rational(1, 2), Rational(201, 2)));
  const VertexId b = t.insert_point(Point2(Rational(399, 2), Rational(203, 2)));
  REQUIRE(!t.insert_constraint(a, b, 7));
  require_valid(t);
  CHECK(edge_constrained(t, a, b));
  // Shared end point: touching is fine.
  const VertexId c = t.insert_point(Point2(Rational(571, 3), Rational(1, 2)));
  REQUIRE(!t.insert_constraint(b, c, 8));
  require_valid(t);
  // The same segment with another owner: both owners kept.
  REQUIRE(!t.insert_constraint(c, b, 9));
  {
    const auto e = t.find_edge(b, c);
    REQUIRE(e);
    CHECK(t.owners(e->t, e->edge) == std::vector<ConstraintOwner>{8, 9});
  }
  // Crossing: reported with the crossed edge and its owners; nothing changes.
  const VertexId d = t.insert_point(Point2(Rational(201, 2), Rational(1, 3)));
  const VertexId e = t.insert_point(Point2(Rational(201, 2), Rational(599, 3)));
  const auto before = canonical(t);
  const auto conflict = t.insert_constraint(d, e, 10);
  REQUIRE(conflict);
  CHECK(conflict->kind == Triangulation::Conflict::Kind::CrossesConstraint);
  CHECK(conflict->owners == std::vector<ConstraintOwner>{7});
  CHECK(segment_relation(t.point(conflict->a), t.point(conflict->b), t.point(a), t.point(b)) ==
        SegmentRelation::Overlapping);
  CHECK(canonical(t) == before);
  require_valid(t);
  // Passing through a vertex: reported, unchanged.
  const VertexId m = t.insert_point(ip(40, 40));
  const VertexId f = t.insert_point(ip(20, 20)), g = t.insert_point(ip(60, 60));
  const auto before2 = canonical(t);
  const auto c2 = t.insert_constraint(f, g, 11);
  REQUIRE(c2);
  CHECK(c2->kind == Triangulation::Conflict::Kind::PassesThroughVertex);
  CHECK(point_on_segment(t.point(c2->vertex), t.point(f), t.point(g)));
  CHECK(c2->vertex != f);
  CHECK(c2->vertex != g);
  CHECK(canonical(t) == before2);
  (void)m;
}

TEST_CASE("collinear overlapping constraints and points splitting constraints") {
  Triangulation t(ip(0, 0), ip(100, 100));
  const VertexId a = t.insert_point(ip(10, 50)), b = t.insert_point(ip(60, 50));
  REQUIRE(!t.insert_constraint(a, b, 1));
  const VertexId c = t.insert_point(ip(30, 50)), d = t.insert_point(ip(90, 50));
  // c split the constraint: both halves keep owner 1.
  CHECK(edge_constrained(t, a, c));
  CHECK(edge_constrained(t, c, b));
  require_valid(t);
  // Overlapping segment (c, d) passes through b.
  const auto before = canonical(t);
  const auto conflict = t.insert_constraint(c, d, 2);
  REQUIRE(conflict);
  CHECK(conflict->kind == Triangulation::Conflict::Kind::PassesThroughVertex);
  CHECK(conflict->vertex == b);
  CHECK(canonical(t) == before);
  // (b, d) continues it: fine.
  REQUIRE(!t.insert_constraint(b, d, 2));
  require_valid(t);
  CHECK(t.constrained_degree(b) == 2);
}

TEST_CASE("remove_constraint restores the Delaunay property") {
  std::mt19937 rng(31);
  std::uniform_int_distribution<long> coord(1, 499);
  Triangulation t(ip(0, 0), ip(500, 500));
  std::vector<VertexId> v;
  for (int i = 0; i < 200; ++i) v.push_back(t.insert_point(ip(coord(rng), coord(rng))));
  std::vector<std::pair<VertexId, VertexId>> cons;
  for (int i = 0; i + 1 < 60; i += 2) {
    if (v[i] == v[i + 1]) continue;
    if (!t.insert_constraint(v[i], v[i + 1], static_cast<ConstraintOwner>(i)))
      cons.push_back({v[i], v[i + 1]});
    require_valid(t);
  }
  REQUIRE(cons.size() >= 3);
  CHECK(!brute_force_delaunay(t));  // long random constraints do break plain Delaunay
  CHECK(!t.remove_constraint(cons[0].first, cons[0].second, 9999));
  for (std::size_t k = 0; k < cons.size(); ++k) {
    const auto& [a, b] = cons[k];
    // Find its owner: the index used at insertion.
    bool removed = false;
    for (ConstraintOwner o = 0; o < 60 && !removed; ++o) removed = t.remove_constraint(a, b, o);
    REQUIRE(removed);
    require_valid(t);
  }
  CHECK(brute_force_delaunay(t));
}

TEST_CASE("remove_vertex keeps a valid (constrained) Delaunay triangulation") {
  std::mt19937 rng(8);
  std::uniform_int_distribution<long> coord(1, 299);
  Triangulation t(ip(0, 0), ip(300, 300));
  std::vector<VertexId> v;
  for (int i = 0; i < 150; ++i) v.push_back(t.insert_point(ip(coord(rng), coord(rng))));
  const VertexId a = t.insert_point(ip(10, 150)), b = t.insert_point(ip(290, 151));
  REQUIRE(!t.insert_constraint(a, b, 0));
  CHECK_THROWS_AS(t.remove_vertex(a), std::invalid_argument);
  CHECK_THROWS_AS(t.remove_vertex(VertexId{0}), std::invalid_argument);
  std::set<std::uint32_t> gone;
  for (int i = 0; i < 150; i += 2) {
    if (gone.count(v[i].value) || t.constrained_degree(v[i]) != 0) continue;
    t.remove_vertex(v[i]);
    gone.insert(v[i].value);
    CHECK(!t.is_vertex_live(v[i]));
    require_valid(t);
  }
  CHECK(t.live_vertex_count() == t.vertex_count() - gone.size());
  // Also on a grid (cocircular cavities).
  Triangulation g(ip(-1, -1), ip(11, 11));
  std::vector<VertexId> gv;
  for (long x = 0; x <= 10; ++x)
    for (long y = 0; y <= 10; ++y) gv.push_back(g.insert_point(ip(x, y)));
  for (std::size_t i = 0; i < gv.size(); i += 3) {
    g.remove_vertex(gv[i]);
    require_valid(g);
  }
  CHECK(brute_force_delaunay(g));
}

TEST_CASE("replace_star: the caller's re-triangulation of a link, conforming but not Delaunay") {
  Triangulation t(ip(0, 0), ip(100, 100));
  // a hexagon around a centre vertex: the fan from its first link vertex replaces the star
  std::vector<VertexId> ring;
  for (const Point2& p : {ip(60, 50), ip(55, 59), ip(45, 59), ip(40, 50), ip(45, 41), ip(55, 41)})
    ring.push_back(t.insert_point(p));
  const VertexId c = t.insert_point(ip(50, 50));
  const VertexId a = ring[0], b = ring[1];
  REQUIRE(!t.insert_constraint(a, b, 7));
  const std::vector<VertexId> link = t.link(c);
  REQUIRE(link.size() == 6);
  std::vector<std::array<VertexId, 3>> fan;
  for (std::size_t i = 1; i + 1 < link.size(); ++i) fan.push_back({link[0], link[i], link[i + 1]});
  CHECK_THROWS_AS(t.replace_star(c, {fan[0]}), std::invalid_argument);  // does not cover the link
  CHECK_THROWS_AS(t.replace_star(a, fan), std::invalid_argument);       // on a constraint
  CHECK_THROWS_AS(t.link(VertexId{1}), std::invalid_argument);          // a box vertex
  const std::size_t before = t.triangle_count();
  t.replace_star(c, fan);
  CHECK(!t.is_vertex_live(c));
  CHECK(t.triangle_count() == before - 2);
  for (std::size_t i = 1; i + 1 < link.size(); ++i) CHECK(t.find_edge(link[0], link[i]).has_value());
  // the constraint on the link survives with its owner
  const auto e = t.find_edge(a, b);
  REQUIRE(e.has_value());
  CHECK(t.is_constrained(e->t, e->edge));
  CHECK(t.owners(e->t, e->edge) == std::vector<ConstraintOwner>{7});
  std::string why;
  CHECK_MESSAGE(t.is_valid(&why), why);  // topology and orientation, no Delaunay check now
}

TEST_CASE("flip_free_edge: flips a convex quadrilateral's diagonal, refuses the others") {
  Triangulation t(ip(0, 0), ip(100, 100));
  const VertexId a = t.insert_point(ip(40, 40)), b = t.insert_point(ip(60, 40)), c = t.insert_point(ip(60, 60));
  const VertexId d = t.insert_point(ip(41, 58));
  const auto e = t.find_edge(a, c).has_value() ? t.find_edge(a, c) : t.find_edge(b, d);
  REQUIRE(e.has_value());
  const auto v = t.vertices(e->t);
  const VertexId p = v[(e->edge + 1) % 3], q = v[(e->edge + 2) % 3];
  t.flip_free_edge(e->t, e->edge);
  CHECK(!t.find_edge(p, q).has_value());  // the old diagonal is gone, the other one is there
  CHECK((t.find_edge(a, c).has_value() != t.find_edge(b, d).has_value()));
  std::string why;
  CHECK_MESSAGE(t.is_valid(&why), why);
  // a constrained edge and a reflex quadrilateral are refused, leaving the mesh as it was
  REQUIRE(!t.insert_constraint(a, b, 3));
  const auto ab = t.find_edge(a, b);
  REQUIRE(ab.has_value());
  CHECK_THROWS_AS(t.flip_free_edge(ab->t, ab->edge), std::invalid_argument);
  CHECK(t.is_valid(&why));
  // on random points: every free interior edge flips iff its quadrilateral is strictly convex
  std::mt19937 rng(3);
  std::uniform_int_distribution<long> coord(1, 99);
  Triangulation g(ip(0, 0), ip(100, 100));
  for (int k = 0; k < 30; ++k) g.insert_point(ip(coord(rng), coord(rng)));
  std::size_t flipped = 0, reflex = 0;
  g.for_each_triangle([&](TriangleId s) {
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = g.neighbours(s)[i];
      if (!u.valid()) continue;
      const auto sv = g.vertices(s);
      VertexId o = g.vertices(u)[0];
      for (VertexId x : g.vertices(u))
        if (x != sv[(i + 1) % 3] && x != sv[(i + 2) % 3]) o = x;
      const bool convex = orient2d(g.point(sv[i]), g.point(sv[(i + 1) % 3]), g.point(o)) > 0 &&
                          orient2d(g.point(sv[i]), g.point(o), g.point(sv[(i + 2) % 3])) > 0;
      Triangulation copy = g;
      if (convex) {
        copy.flip_free_edge(s, i);
        CHECK(copy.is_valid(&why));
        ++flipped;
      } else {
        CHECK_THROWS_AS(copy.flip_free_edge(s, i), std::invalid_argument);
        ++reflex;
      }
    }
  });
  CHECK(flipped > 0);
  CHECK(reflex > 0);
}

namespace {

// Inserts the closed polygon as constraints owned by `owner`.
void add_loop(Triangulation& t, const std::vector<Point2>& loop, ConstraintOwner owner) {
  std::vector<VertexId> v;
  for (const Point2& p : loop) v.push_back(t.insert_point(p));
  for (std::size_t i = 0; i < v.size(); ++i)
    REQUIRE(!t.insert_constraint(v[i], v[(i + 1) % v.size()], owner));
}

std::vector<Point2> square(long x0, long y0, long x1, long y1) {
  return {ip(x0, y0), ip(x1, y0), ip(x1, y1), ip(x0, y1)};
}

Point2 centroid(const Triangulation& t, TriangleId id) {
  const auto v = t.vertices(id);
  return (t.point(v[0]) + t.point(v[1]) + t.point(v[2])) / Rational(3);
}

bool inside_square(const Point2& p, long x0, long y0, long x1, long y1) {
  return p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1;
}

}  // namespace

TEST_CASE("regions: holes and nested loops by parity, seeds, interfaces") {
  Triangulation t(ip(-10, -10), ip(110, 110));
  add_loop(t, square(0, 0, 100, 100), 0);
  add_loop(t, square(20, 20, 80, 80), 1);  // hole
  add_loop(t, square(40, 40, 60, 60), 2);  // island inside the hole
  std::mt19937 rng(3);
  std::uniform_int_distribution<long> coord(-5, 105);
  for (int i = 0; i < 200; ++i) t.insert_point(ip(coord(rng), coord(rng)));
  require_valid(t);
  const RegionLabels parity = classify_regions(t);
  CHECK(parity.region_count == 2);
  // Exact expectation from the geometry: centroid in outer ring or island <=> in domain.
  t.for_each_triangle([&](TriangleId x) {
    const Point2 c = centroid(t, x);
    const bool ring = inside_square(c, 0, 0, 100, 100) && !inside_square(c, 20, 20, 80, 80);
    const bool island = inside_square(c, 40, 40, 60, 60);
    CHECK(parity.in_domain(x) == (ring || island));
  });
  // Triangle's rule: no parity; seeds make holes.
  const Point2 seed = ip(30, 30);
  const RegionLabels seeds = classify_regions(t, std::span(&seed, 1), HoleRule::SeedsOnly);
  CHECK(seeds.region_count == 2);
  t.for_each_triangle([&](TriangleId x) {
    const Point2 c = centroid(t, x);
    const bool ring = inside_square(c, 0, 0, 100, 100) && !inside_square(c, 20, 20, 80, 80);
    const bool island = inside_square(c, 40, 40, 60, 60);
    CHECK(seeds.in_domain(x) == (ring || island));
  });
  const RegionLabels all = classify_regions(t, {}, HoleRule::SeedsOnly);
  CHECK(all.region_count == 3);
  // An interface chord splits the outer ring's left part off: one more region.
  const VertexId a = t.insert_point(ip(0, 50)), b = t.insert_point(ip(20, 50));
  REQUIRE(!t.insert_constraint(a, b, 3));
  const VertexId c = t.insert_point(ip(80, 50)), d = t.insert_point(ip(100, 50));
  REQUIRE(!t.insert_constraint(c, d, 3));
  require_valid(t);
  const RegionLabels split = classify_regions(t);
  CHECK(split.region_count == 3);
  std::set<int> top, bottom;
  t.for_each_triangle([&](TriangleId x) {
    const Point2 p = centroid(t, x);
    if (!split.in_domain(x) || inside_square(p, 40, 40, 60, 60)) return;
    (p.y > 50 ? top : bottom).insert(split.region_of_triangle[x.value]);
  });
  CHECK(top.size() == 1);
  CHECK(bottom.size() == 1);
  CHECK(*top.begin() != *bottom.begin());
  apply_region_tags(t, split);
  t.for_each_triangle([&](TriangleId x) { CHECK(t.region_tag(x) == split.region_of_triangle[x.value]); });
}

TEST_CASE("after removals the CDT equals a fresh one (general position)") {
  std::mt19937 rng(4242);
  std::uniform_int_distribution<long> coord(1, 999999);
  std::vector<Point2> pts;
  for (int i = 0; i < 150; ++i) pts.push_back(ip(coord(rng), coord(rng)));
  Triangulation t(ip(0, 0), ip(1000000, 1000000));
  std::vector<VertexId> v;
  for (const Point2& p : pts) v.push_back(t.insert_point(p));
  std::vector<std::array<int, 2>> accepted;
  for (int i = 0; i + 1 < 40; i += 2)
    if (!t.insert_constraint(v[i], v[i + 1], static_cast<ConstraintOwner>(i)))
      accepted.push_back({i, i + 1});
  REQUIRE(accepted.size() >= 4);
  // Remove every other accepted constraint and some free vertices.
  std::vector<std::array<int, 2>> kept;
  for (std::size_t k = 0; k < accepted.size(); ++k) {
    if (k % 2 == 0) {
      REQUIRE(t.remove_constraint(v[accepted[k][1]], v[accepted[k][0]],
                                  static_cast<ConstraintOwner>(accepted[k][0])));
      require_valid(t);
    } else {
      kept.push_back(accepted[k]);
    }
  }
  std::vector<char> removed(pts.size(), 0);
  for (std::size_t i = 40; i < pts.size(); i += 3) {
    t.remove_vertex(v[i]);
    removed[i] = 1;
    require_valid(t);
  }
  Triangulation fresh(ip(0, 0), ip(1000000, 1000000));
  std::vector<VertexId> w(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!removed[i]) w[i] = fresh.insert_point(pts[i]);
  for (const auto& [a, b] : kept) REQUIRE(!fresh.insert_constraint(w[a], w[b], static_cast<ConstraintOwner>(a)));
  CHECK(canonical(t) == canonical(fresh));
}

TEST_CASE("first_constraint_crossed: visibility behind a wall") {
  Triangulation t(ip(0, 0), ip(100, 100));
  const VertexId a = t.insert_point(ip(50, 10)), b = t.insert_point(ip(50, 90));
  for (long y = 10; y <= 90; y += 20) t.insert_point(ip(20, y)), t.insert_point(ip(80, y));
  REQUIRE(!t.insert_constraint(a, b, 5));
  const VertexId free_vertex = t.insert_point(ip(30, 50));
  require_valid(t);
  // A triangle left of the wall.
  TriangleId left = t.locate(Point2(Rational(25), Rational(101, 2)));
  // Points on the same side are visible, behind the wall not, on the wall blocked too.
  CHECK(!t.first_constraint_crossed(left, ip(10, 10)));
  CHECK(!t.first_constraint_crossed(left, ip(45, 95)));
  for (const Point2& behind : {ip(70, 50), ip(51, 11), ip(50, 30)}) {
    const auto e = t.first_constraint_crossed(left, behind);
    REQUIRE(e);
    CHECK(t.is_constrained(e->t, e->edge));
    CHECK(t.owners(e->t, e->edge) == std::vector<ConstraintOwner>{5});
  }
  // Outside the box: the box side is reported (not a constraint).
  const auto out = t.first_constraint_crossed(left, ip(-5, 50));
  REQUIRE(out);
  CHECK(!t.is_constrained(out->t, out->edge));
  // Through a free vertex exactly (30, 50) on the way from the left triangle: still visible.
  const TriangleId near = t.locate(ip(22, 50));
  CHECK(!t.first_constraint_crossed(near, ip(40, 50)));
  (void)free_vertex;
}

namespace {

// Every kernel predicate against geom's Rational one on the same points.
void check_kernel_predicates(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                             const Rational& tan_phi) {
  const KernelPoint ka = make_kernel_point(a), kb = make_kernel_point(b),
                    kc = make_kernel_point(c), kd = make_kernel_point(d);
  CHECK(kernel_orient(ka, kb, kc) == orient2d(a, b, c));
  CHECK(kernel_incircle(ka, kb, kc, kd) == incircle(a, b, c, d));
  CHECK(kernel_all_angles_at_least(ka, kb, kc, tan_phi) ==
        triangle_all_angles_at_least(a, b, c, tan_phi));
  if (a != b) CHECK(kernel_floor_log2_squared_distance(ka, kb) == floor_log2(squared_distance(a, b)));
  const Rational twice_area = cross(b - a, c - a);
  // bounds at the area, near it and a factor 2 or 4 off (where the prepared bound's bit
  // lengths decide alone, and just where they cannot)
  const Rational near_up = Rational((Integer(1) << 40) + 1, Integer(1) << 40);
  const Rational near_down = Rational((Integer(1) << 40) - 1, Integer(1) << 40);
  const Rational abs_area = abs(twice_area);
  for (const Rational& bound : {twice_area, twice_area + Rational(1, 1024), Rational(3, 7), abs_area * 2, abs_area / 2,
                                abs_area * 4, abs_area / 4, abs_area * 3, abs_area / 3, abs_area * near_up,
                                abs_area * near_down}) {
    CHECK(kernel_compare_twice_area(ka, kb, kc, bound) == sign_of(twice_area - bound));
    CHECK(kernel_compare_twice_area(ka, kb, kc, make_kernel_area_bound(bound)) == sign_of(twice_area - bound));
  }
  // MIPS parts from the aligned integers: a positive multiple of geom's, the same MIPS
  const std::optional<LinearMipsParts> km = kernel_mips_parts(ka, kb, kc), gm = linear_mips_parts(a, b, c);
  CHECK(km.has_value() == gm.has_value());
  if (km && gm) {
    CHECK(mips_squared_of(*km) == mips_squared_of(*gm));
    CHECK(compare_mips(*km, *gm) == 0);
  }
  const Rational dt = dot(b - a, c - a);
  CHECK(kernel_sharper_than_60(ka, kb, kc) == (dt > 0 && twice_area * twice_area < 3 * dt * dt));
  CHECK(kernel_forward(ka, kb, kc) == sign_of(dt));
  const Rational l[3] = {squared_distance(b, c), squared_distance(c, a), squared_distance(a, b)};
  const int shortest = l[1] < l[0] ? (l[2] < l[1] ? 2 : 1) : (l[2] < l[0] ? 2 : 0);
  CHECK(kernel_shortest_edge(ka, kb, kc) == shortest);
}

}  // namespace

TEST_CASE("kernel points: (mx, my) / (o 2^e) is the point, o 2^e the lcm of its denominators") {
  // One-limb coordinates take make_kernel_point's 64/128-bit route, wider ones the general
  // one; both must give this unique form.
  std::mt19937_64 rng(13);
  const auto random_coordinate = [&](int k) {
    const Integer big = Integer(static_cast<long long>(rng() >> 2)) << 70;
    Integer num(static_cast<long long>(rng() >> (k % 4 == 0 ? 1 : 20)));
    if (k % 5 == 0) num += big;
    if (k % 3 == 0) num = -num;
    if (k % 7 == 0) num = 0;
    Integer den(static_cast<long long>(((rng() % 2000) + 1) * ((rng() % 3) == 0 ? 3 : 1)));
    den <<= static_cast<unsigned>(rng() % 60);
    return Rational(num, den);
  };
  int small_points = 0;
  for (int k = 0; k < 400; ++k) {
    const Point2 p(random_coordinate(k), random_coordinate(k / 2 + 1));
    const KernelPoint kp = make_kernel_point(p);
    if (!kp.small) continue;
    ++small_points;
    CHECK(kp.o % 2 == 1);
    Integer den(static_cast<unsigned long long>(kp.o));
    den <<= static_cast<unsigned>(kp.e);
    CHECK(den == lcm_of(denominator_of(p.x), denominator_of(p.y)));
    CHECK(Rational(to_integer(kp.mx), den) == p.x);
    CHECK(Rational(to_integer(kp.my), den) == p.y);
    CHECK(kp.bits == static_cast<int>(std::max(bit_length(to_integer(kp.mx)), bit_length(to_integer(kp.my)))));
  }
  CHECK(small_points > 300);
}

TEST_CASE("kernel predicates agree with geom's Rational predicates on every path") {
  std::mt19937 rng(66);
  std::uniform_int_distribution<long long> small(-40, 40), big(-(1LL << 61), 1LL << 61);
  std::uniform_int_distribution<int> kind(0, 3), expo(0, 70);
  const auto random_point = [&]() {
    switch (kind(rng)) {
      case 0: return ip(small(rng), small(rng));  // tiny integers: many exact zeros
      case 1: {                                    // dyadic, possibly not aligned in 62 bits
        const Rational s = power_of_two(-expo(rng));
        return Point2(Rational(big(rng)) * s, Rational(big(rng)) * s);
      }
      case 2: return Point2(Rational(small(rng), 3), Rational(small(rng), 7));  // not dyadic
      default: return Point2(Rational(small(rng)) / 8, Rational(small(rng)) / 4);
    }
  };
  const Rational tan_phi(109, 200);
  for (int i = 0; i < 4000; ++i) {
    const Point2 a = random_point(), b = random_point(), c = random_point(), d = random_point();
    check_kernel_predicates(a, b, c, d, tan_phi);
  }
  // Cocircular and collinear exact zeros on large aligned coordinates.
  const Rational s = power_of_two(-40);
  const long long r = 1LL << 45;
  const Point2 p0(Rational(r) * s, Rational(0)), p1(Rational(0), Rational(r) * s),
      p2(Rational(-r) * s, Rational(0)), p3(Rational(0), Rational(-r) * s);
  CHECK(kernel_incircle(make_kernel_point(p0), make_kernel_point(p1), make_kernel_point(p2),
                        make_kernel_point(p3)) == 0);
  CHECK(kernel_orient(make_kernel_point(p0), make_kernel_point(p2), make_kernel_point(ip(0, 0))) == 0);
}

TEST_CASE("insert_points (Hilbert order) gives a valid Delaunay triangulation, ids in input order") {
  std::mt19937 rng(1001);
  std::uniform_int_distribution<long> coord(-999, 999);
  std::vector<Point2> pts;
  for (int i = 0; i < 400; ++i) pts.push_back(ip(coord(rng), coord(rng)));
  pts.push_back(pts[7]);  // a duplicate
  Triangulation t(ip(-1000, -1000), ip(1000, 1000));
  const std::vector<VertexId> ids = t.insert_points(pts);
  REQUIRE(ids.size() == pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) CHECK(t.point(ids[i]) == pts[i]);
  CHECK(ids.back() == ids[7]);
  require_valid(t);
  CHECK(brute_force_delaunay(t));
}

TEST_CASE("circumradius key orders triangles like their exact circumradii") {
  std::mt19937 rng(515);
  std::uniform_int_distribution<long long> c(-(1LL << 40), 1LL << 40);
  std::uniform_int_distribution<int> expo(0, 30);
  const auto tri = [&]() {
    const Rational s = power_of_two(-expo(rng));
    std::array<Point2, 3> p;
    for (Point2& q : p) q = Point2(Rational(c(rng)) * s, Rational(c(rng)) * s);
    return p;
  };
  int compared = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto p = tri(), q = tri();
    if (orient2d(p[0], p[1], p[2]) == 0 || orient2d(q[0], q[1], q[2]) == 0) continue;
    const Rational rp = circumradius_squared(p[0], p[1], p[2]),
                   rq = circumradius_squared(q[0], q[1], q[2]);
    const auto kp = kernel_circumradius_key(make_kernel_point(p[0]), make_kernel_point(p[1]),
                                            make_kernel_point(p[2]));
    const auto kq = kernel_circumradius_key(make_kernel_point(q[0]), make_kernel_point(q[1]),
                                            make_kernel_point(q[2]));
    // Within 62 bits the fine key at any width is the same number.
    CHECK(kernel_circumradius_key(make_kernel_point(p[0]), make_kernel_point(p[1]),
                                  make_kernel_point(p[2]), true) == kp);
    // Keys resolve ratios of R^2 beyond 2^-18 (granularity 2^-20 in log2, plus truncation).
    if (rp > rq * (1 + power_of_two(-18))) {
      CHECK(kp > kq);
      ++compared;
    }
    if (rq > rp * (1 + power_of_two(-18))) {
      CHECK(kq > kp);
      ++compared;
    }
  }
  CHECK(compared > 2000);
}

TEST_CASE("kernel on decimal, dyadic and wide points: predicates, keys, rounded circumcenters") {
  std::mt19937 rng(7070);
  std::uniform_int_distribution<int> kind(0, 4), expo(0, 60), fives(0, 16), bits(1, 240);
  const auto random_int = [&](int b) {
    Integer z = 0;
    for (int i = 0; i < b; i += 16) z = z * 65536 + Integer(rng() & 0xffffu);
    z = z % (Integer(1) << b);
    return (rng() & 1u) ? Integer(-z) : z;
  };
  const auto random_point = [&]() {
    switch (kind(rng)) {
      case 0: {  // decimal: m / (2^a 5^b), as the curved mesher's input
        Integer den = Integer(1) << expo(rng) % 20;
        for (int i = fives(rng); i > 0; --i) den *= 5;
        return Point2(Rational(random_int(60), den), Rational(random_int(60), den));
      }
      case 1: {  // dyadic Steiner point
        const Rational s = power_of_two(-expo(rng));
        return Point2(Rational(random_int(50)) * s, Rational(random_int(50)) * s);
      }
      case 2: {  // wide integers (17-digit input scaled by its common denominator)
        const int b = bits(rng);
        return Point2(Rational(random_int(b)), Rational(random_int(b)));
      }
      case 3: return Point2(Rational(random_int(20), 3), Rational(random_int(20), 7));
      default: return Point2(Rational(random_int(8)), Rational(random_int(8)));
    }
  };
  const Rational tan_phi(545217699, 1000000000);
  int centers = 0;
  for (int i = 0; i < 3000; ++i) {
    const Point2 a = random_point(), b = random_point(), c = random_point(), d = random_point();
    check_kernel_predicates(a, b, c, d, tan_phi);
    const KernelPoint ka = make_kernel_point(a), kb = make_kernel_point(b),
                      kc = make_kernel_point(c);
    const Rational twice_area = cross(b - a, c - a);
    if (twice_area.sign() == 0) continue;
    // The key is exact floor(log2(|ab|^2 |bc|^2 |ca|^2 / cross^2)) outside the fine form.
    const Rational r2 = squared_distance(a, b) * squared_distance(b, c) * squared_distance(c, a) /
                        (twice_area * twice_area);
    const std::int64_t key = kernel_circumradius_key(ka, kb, kc);
    CHECK((key >> 20) == floor_log2(r2));
    for (int k : {2, 20, 28}) {
      // nullopt only beyond the fixed tiers (the refiner then uses geom's function).
      const auto q = kernel_rounded_circumcenter(ka, kb, kc, k);
      if (!q) continue;
      CHECK(*q == rounded_circumcenter(a, b, c, k).p);
      ++centers;
    }
  }
  CHECK(centers > 5000);
  // Collinear points have no circumcenter.
  CHECK_FALSE(kernel_rounded_circumcenter(make_kernel_point(ip(0, 0)), make_kernel_point(ip(1, 1)),
                                          make_kernel_point(ip(2, 2)), 20));
}

TEST_CASE("fine circumradius key at any width orders wide triangles like their circumradii") {
  std::mt19937 rng(516);
  const auto wide = [&]() {
    Integer z = 0;
    for (int i = 0; i < 7; ++i) z = z * 65536 + Integer(rng() & 0xffffu);  // 112 bits
    return (rng() & 1u) ? Integer(-z) : z;
  };
  int compared = 0;
  for (int i = 0; i < 1000; ++i) {
    std::array<Point2, 3> p, q;
    for (Point2& x : p) x = Point2(Rational(wide()), Rational(wide()));
    for (Point2& x : q) x = Point2(Rational(wide()), Rational(wide()));
    if (orient2d(p[0], p[1], p[2]) == 0 || orient2d(q[0], q[1], q[2]) == 0) continue;
    const Rational rp = circumradius_squared(p[0], p[1], p[2]), rq = circumradius_squared(q[0], q[1], q[2]);
    const auto key = [](const std::array<Point2, 3>& t) {
      return kernel_circumradius_key(make_kernel_point(t[0]), make_kernel_point(t[1]), make_kernel_point(t[2]), true);
    };
    if (rp > rq * (1 + power_of_two(-18))) {
      CHECK(key(p) > key(q));
      ++compared;
    }
    if (rq > rp * (1 + power_of_two(-18))) {
      CHECK(key(q) > key(p));
      ++compared;
    }
  }
  CHECK(compared > 900);
}
