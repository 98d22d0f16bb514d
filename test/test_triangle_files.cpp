// Tests of io/triangle_files.hpp (Triangle's .poly/.node/.ele) and exact/tan_bounds.hpp
// (the rational tan(phi) behind `certmesh pslg --min-angle DEG`).
#include <doctest/doctest.h>

#include "test_util.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/tan_bounds.hpp"
#include "certmesh/geom/segment.hpp"
#include "certmesh/io/triangle_files.hpp"

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

using namespace certmesh;
using namespace certmesh::io;

namespace {

using certmesh::test::contains;
using certmesh::test::input_error_of;

// A random PSLG without crossings: an n x n grid of points, each moved by less than a
// quarter cell, joined by the outer loop and random grid-neighbour edges (such edges can
// only meet at shared end points). Coordinates are k/1000 (short decimals).
Pslg random_grid_pslg(std::mt19937& rng, int n, int first_index) {
  Pslg g;
  g.source_name = "random.poly";
  g.first_index = first_index;
  g.attribute_count = 1;
  g.has_vertex_markers = true;
  g.has_segment_markers = true;
  std::uniform_int_distribution<int> jitter(-240, 240), coin(0, 2), marker(0, 5);
  auto id = [n](int i, int j) { return static_cast<std::size_t>(i * n + j); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      PslgVertex v;
      v.p = Point2(Rational(1000 * i + jitter(rng), 1000), Rational(1000 * j + jitter(rng), 1000));
      v.attributes = {Rational(jitter(rng), 7)};
      v.marker = marker(rng);
      g.vertices.push_back(v);
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const bool border_i = i == 0 || i == n - 1, border_j = j == 0 || j == n - 1;
      if (j + 1 < n && (border_i || coin(rng) == 0)) {
        g.segments.push_back({id(i, j), id(i, j + 1), marker(rng), 0});
      }
      if (i + 1 < n && (border_j || coin(rng) == 0)) {
        g.segments.push_back({id(i, j), id(i + 1, j), marker(rng), 0});
      }
    }
  }
  g.holes.emplace_back(Rational(1, 2), Rational(1, 2));
  g.regions.push_back({Point2(Rational(3, 2), Rational(1, 2)), Rational(7), Rational(1, 10), 0});
  g.regions.push_back({Point2(Rational(5, 2), Rational(1, 2)), Rational(-3, 4), std::nullopt, 0});
  return g;
}

void check_same(const Pslg& a, const Pslg& b) {
  REQUIRE(a.vertices.size() == b.vertices.size());
  CHECK(a.first_index == b.first_index);
  CHECK(a.attribute_count == b.attribute_count);
  for (std::size_t k = 0; k < a.vertices.size(); ++k) {
    CHECK(a.vertices[k].p == b.vertices[k].p);
    CHECK(a.vertices[k].attributes == b.vertices[k].attributes);
    CHECK(a.vertices[k].marker == b.vertices[k].marker);
  }
  REQUIRE(a.segments.size() == b.segments.size());
  for (std::size_t k = 0; k < a.segments.size(); ++k) {
    CHECK(a.segments[k].a == b.segments[k].a);
    CHECK(a.segments[k].b == b.segments[k].b);
    CHECK(a.segments[k].marker == b.segments[k].marker);
  }
  CHECK(a.holes == b.holes);
  REQUIRE(a.regions.size() == b.regions.size());
  for (std::size_t k = 0; k < a.regions.size(); ++k) {
    CHECK(a.regions[k].p == b.regions[k].p);
    CHECK(a.regions[k].attribute == b.regions[k].attribute);
    CHECK(a.regions[k].max_area == b.regions[k].max_area);
  }
}

const char* const kSquare =
    "# a unit square with a hole\n"
    "8 2 0 1\n"
    "1 0 0 5\n"
    "2 1 0 5\n"
    "3 1 1 5\n"
    "4 0 1 5\n"
    "\n"
    "5 0.25 0.25 0  # inner loop\n"
    "6 0.75 0.25 0\n"
    "7 0.75 0.75 0\n"
    "8 0.25 0.75 0\n"
    "8 1\n"
    "1 1 2 1\n2 2 3 1\n3 3 4 1\n4 4 1 1\n"
    "5 5 6 2\n6 6 7 2\n7 7 8 2\n8 8 5 2\n"
    "1\n"
    "1 0.5 0.5\n";

}  // namespace

TEST_CASE("reads a Triangle .poly file with comments, 1-based numbering and markers") {
  const Pslg g = parse_poly(kSquare, "square.poly");
  CHECK(g.first_index == 1);
  REQUIRE(g.vertices.size() == 8);
  CHECK(g.vertices[4].p == Point2(Rational(1, 4), Rational(1, 4)));
  CHECK(g.vertices[4].source_line == 8);
  CHECK(g.vertices[0].marker == 5);
  REQUIRE(g.segments.size() == 8);
  CHECK(g.segments[3].a == 3);
  CHECK(g.segments[3].b == 0);
  CHECK(g.segments[7].marker == 2);
  REQUIRE(g.holes.size() == 1);
  CHECK(g.holes[0] == Point2(Rational(1, 2), Rational(1, 2)));
  CHECK(g.regions.empty());
}

TEST_CASE("CRLF line ends, tabs and a separate .node file") {
  const std::string poly = "0 2 0 0\r\n3 0\r\n0\t0 1\r\n1 1 2\r\n2 2 0\r\n0\r\n";
  const std::string node = "# vertices\n3 2 0 0\n0 0 0\n1 1e-3 0\n2 0 -3/7\n";
  const Pslg g = parse_poly(poly, "t.poly", node, "t.node");
  REQUIRE(g.vertices.size() == 3);
  CHECK(g.vertex_source == "t.node");
  CHECK(g.vertices[1].p.x == Rational(1, 1000));
  CHECK(g.vertices[2].p.y == Rational(-3, 7));
  CHECK(g.segments.size() == 3);
  CHECK(contains(input_error_of([&] { parse_poly(poly, "t.poly"); }), "separate .node file"));
}

TEST_CASE("random PSLGs round trip through the writers exactly (both number styles)") {
  std::mt19937 rng(20261212);
  for (int round = 0; round < 6; ++round) {
    const Pslg g = random_grid_pslg(rng, 3 + round, round % 2);
    // Exact style: everything comes back exactly.
    check_same(parse_poly(format_poly(g, NumberStyle::Exact, true), "a.poly"), g);
    // Decimal style: the coordinates are short decimals, so 17 digits are exact; the
    // attributes k/7 are not, and must come back within the 17-digit rounding.
    const Pslg d = parse_poly(format_poly(g, NumberStyle::Decimal17, false), "b.poly",
                              format_node(g, NumberStyle::Decimal17), "b.node");
    REQUIRE(d.vertices.size() == g.vertices.size());
    for (std::size_t k = 0; k < g.vertices.size(); ++k) {
      CHECK(d.vertices[k].p == g.vertices[k].p);
      const Rational a = g.vertices[k].attributes[0], b = d.vertices[k].attributes[0];
      CHECK(abs(a - b) <= abs(a) * Rational(1, 10000000000000000LL));
    }
  }
}

TEST_CASE("format_ele numbers from the base and writes the attribute column") {
  const std::vector<TriangleNodes> tris{{0, 1, 2}, {2, 1, 3}};
  const std::string one = format_ele(tris, {}, 1, NumberStyle::Decimal17);
  CHECK(one == "2 3 0\n1 1 2 3\n2 3 2 4\n");
  const std::string attr = format_ele(tris, {Rational(1, 3), Rational(2)}, 0, NumberStyle::Exact);
  CHECK(attr == "2 3 1\n0 0 1 2 1/3\n1 2 1 3 2\n");
}

TEST_CASE("regions section: attribute, optional and negative maximum area") {
  const std::string poly =
      "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 0\n0 0 1\n1 1 2\n2 2 0\n0\n2\n"
      "0 0.2 0.2 4 0.01\n1 0.1 0.1 -2.5 -1\n";
  const Pslg g = parse_poly(poly, "r.poly");
  REQUIRE(g.regions.size() == 2);
  CHECK(g.regions[0].attribute == 4);
  CHECK(g.regions[0].max_area == Rational(1, 100));
  CHECK(g.regions[1].attribute == Rational(-5, 2));
  CHECK(!g.regions[1].max_area);
}

TEST_CASE("bad .poly input: each error names the file, the line and the item") {
  struct Case {
    const char* text;
    const char* expected[3];
  };
  const Case cases[] = {
      {"4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 x1\n0 0\n0\n", {"bad.poly:5:", "vertex 3", "y coordinate"}},
      {"4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n", {"bad.poly:4:", "file ends before", "vertex 3"}},
      {"3 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0\n0 0 1\n1 1 12\n",
       {"bad.poly:7:", "segment 1 refers to vertex 12", "only 3 vertices"}},
      {"3 2 0 0\n1 0 0\n2 1 0\n3 1 1\n1 0\n1 1 0\n0\n",
       {"bad.poly:6:", "segment 1 refers to vertex 0", "numbered 1 to 3"}},
      {"3 2 0 0\n0 0 0\n1 1 0\n2 0 0\n0 0\n0\n", {"bad.poly:4:", "vertex 2", "vertex 0 (line 2)"}},
      {"3 2 0 0\n0 0 0\n1 1 0\n2 1 1\n1 0\n0 2 2\n0\n", {"bad.poly:6:", "segment 0", "zero length"}},
      {"4 2 0 0\n0 0 0\n1 2 2\n2 2 0\n3 0 2\n2 0\n0 0 1\n1 2 3\n0\n",
       {"bad.poly:8:", "segment 1 crosses segment 0 (line 7)", "at (1, 1)"}},
      // The same crossing at 300-bit coordinates (beyond the fixed-width tier of the sweep).
      {"4 2 0 0\n0 0 0\n1 2000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000 2000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000\n2 2000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000 0\n3 0 2000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000\n2 0\n0 0 1\n1 2 3\n0\n",
       {"bad.poly:8:", "segment 1 crosses segment 0 (line 7)", "at (1"}},
      {"3 2 0 0\n2 0 0\n3 1 0\n4 1 1\n0 0\n0\n", {"bad.poly:2:", "first vertex", "0 or 1"}},
      {"3 2 0 0\n0 0 0\n2 1 0\n3 1 1\n0 0\n0\n", {"bad.poly:3:", "consecutively", "expected vertex 1"}},
      {"3 3 0 0\n0 0 0 0\n1 1 0 0\n2 1 1 0\n0 0\n0\n", {"bad.poly:1:", "dimension", "found \"3\""}},
      {"3 2 0 1\n0 0 0 1\n1 1 0 1\n2 1 1\n0 0\n0\n", {"bad.poly:4:", "vertex 2", "boundary marker is missing"}},
      {"3 2 0 0\n0 0 0\n1 1 0\n2 1 1\n2 0\n0 0 1\n", {"bad.poly:6:", "file ends before", "segment 1"}},
      {"3 2 0 0\n0 0 0\n1 1 0\n2 1 1\n0 0\n", {"bad.poly:5:", "file ends before", "hole count"}},
      {"3 2 0 0\n0 0 0\n1 1 0\n2 1 1\n0 0\n1\n0 1/0 0\n", {"bad.poly:7:", "hole 0", "zero denominator"}},
      {"3 2 0 0\n0 0 0\n1 1 0\n2 1 1\n0 0\n0\n0\n7\n", {"bad.poly:8:", "unexpected content", "count"}},
      {"-3 2 0 0\n", {"bad.poly:1:", "number of vertices", "found \"-3\""}},
      {"3 2 0 0\n0 0 0\n1 1 0\n2 1 1\n1 0\n0 0 1.5\n0\n", {"bad.poly:6:", "segment 0", "endpoint 2 must be an integer"}},
  };
  for (const Case& c : cases) {
    CAPTURE(c.text);
    const std::string message = input_error_of([&] { parse_poly(c.text, "bad.poly"); });
    REQUIRE(!message.empty());
    for (const char* part : c.expected) {
      CAPTURE(message);
      CHECK(contains(message, part));
    }
  }
}

TEST_CASE("missing input files are input errors naming the path") {
  const std::string dir = std::filesystem::temp_directory_path() / "certmesh_tf_missing";
  std::filesystem::create_directories(dir);
  const std::string poly = dir + "/only.poly";
  CHECK(contains(input_error_of([&] { read_poly_file(dir + "/nothing.poly"); }), "nothing.poly"));
  {
    std::ofstream out(poly);
    out << "0 2 0 0\n0 0\n0\n";
  }
  CHECK(contains(input_error_of([&] { read_poly_file(poly); }), "only.node"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("T-junctions and collinear overlaps are accepted (Triangle splits there)") {
  // Vertex 3 lies inside segment 0; segments 2 and 3 overlap along [1,2] x {0}.
  const std::string poly =
      "5 2 0 0\n0 0 0\n1 4 0\n2 2 2\n3 2 0\n4 1 0\n4 0\n0 0 1\n1 3 2\n2 0 3\n3 4 3\n0\n";
  const Pslg g = parse_poly(poly, "t.poly");
  CHECK(g.segments.size() == 4);
}

TEST_CASE("the crossing sweep agrees with brute force on random segment sets") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(0, 12);
  int crossing_sets = 0;
  for (int round = 0; round < 300; ++round) {
    Pslg g;
    g.source_name = "r.poly";
    const int nv = 4 + round % 9;
    for (int k = 0; k < nv; ++k) {
      Point2 p(Rational(coord(rng), 3), Rational(coord(rng), 4));
      bool fresh = true;
      for (const auto& v : g.vertices) fresh = fresh && v.p != p;
      if (fresh) g.vertices.push_back({p, {}, 0, k + 1});
    }
    std::uniform_int_distribution<std::size_t> pick(0, g.vertices.size() - 1);
    for (int s = 0; s < 2 + round % 4; ++s) {
      const std::size_t a = pick(rng), b = pick(rng);
      if (a != b) g.segments.push_back({a, b, 0, s + 1});
    }
    bool brute = false;
    for (std::size_t i = 0; i < g.segments.size(); ++i) {
      for (std::size_t j = i + 1; j < g.segments.size(); ++j) {
        const auto &s = g.segments[i], &t = g.segments[j];
        brute = brute || segment_relation(g.vertices[s.a].p, g.vertices[s.b].p,
                                          g.vertices[t.a].p, g.vertices[t.b].p) ==
                             SegmentRelation::Crossing;
      }
    }
    const std::string message = input_error_of([&] { validate_pslg(g); });
    CHECK(brute == contains(message, "crosses"));
    crossing_sets += brute ? 1 : 0;
  }
  CHECK(crossing_sets > 20);  // the generator does produce crossings
  CHECK(crossing_sets < 280);
}

TEST_CASE("write_files_atomically: all files or none") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "certmesh_tf_atomic";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string a = (dir / "m.1.node").string(), b = (dir / "m.1.ele").string();
  write_files_atomically({{a, "1\n"}, {b, "2\n"}});
  CHECK(std::filesystem::exists(a));
  CHECK(std::filesystem::exists(b));
  std::filesystem::remove(a);
  std::filesystem::remove(b);
  // The second target's directory does not exist: the first file must be gone again.
  CHECK_THROWS_AS(write_files_atomically({{a, "1\n"}, {(dir / "no" / "x.ele").string(), "2\n"}}),
                  InputError);
  CHECK(!std::filesystem::exists(a));
  CHECK(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

namespace {

// Independent exact check of "atan(t) < a/b degrees" without any bound of pi: with
// z = q + i p (t = p/q > 0) the argument of z^k is k atan(t), and N = 180 b steps of
// less than 90 degrees each cross the real axis at most once per step. Counting the
// crossings (half turns) H gives floor(N atan(t) / pi); then
//   atan(t) < (a/b)°  <=>  N atan(t) < a pi  <=>  H <= a - 1.
// Returns -1, 0, +1 for atan(t) below, equal to, above the angle.
int compare_atan_with_degrees(const Rational& t, const Rational& degrees) {
  const Integer p = numerator_of(t), q = denominator_of(t);
  const Integer a = numerator_of(degrees), b = denominator_of(degrees);
  const long steps = (Integer(180) * b).convert_to<long>();
  Integer re = 1, im = 0;
  long half_turns = 0;
  for (long k = 1; k <= steps; ++k) {
    const Integer nre = re * q - im * p;
    const Integer nim = re * p + im * q;
    re = nre;
    im = nim;
    const int expected = half_turns % 2 == 0 ? 1 : -1;
    if (im.sign() == 0 || im.sign() != expected) ++half_turns;
  }
  const Integer h(half_turns);
  if (h <= a - 1) return -1;
  if (h == a && im.sign() == 0) return 0;
  return 1;
}

}  // namespace

TEST_CASE("the half-turn checker itself: tan 45° = 1 exactly, 30° and 60° bracketed") {
  CHECK(compare_atan_with_degrees(Rational(1), Rational(45)) == 0);
  CHECK(compare_atan_with_degrees(Rational(999, 1000), Rational(45)) == -1);
  CHECK(compare_atan_with_degrees(Rational(1001, 1000), Rational(45)) == 1);
  // tan 30° = 0.57735026..., tan 60° = 1.7320508...
  CHECK(compare_atan_with_degrees(Rational(57735, 100000), Rational(30)) == -1);
  CHECK(compare_atan_with_degrees(Rational(57736, 100000), Rational(30)) == 1);
  CHECK(compare_atan_with_degrees(Rational(173205, 100000), Rational(60)) == -1);
  CHECK(compare_atan_with_degrees(Rational(173206, 100000), Rational(60)) == 1);
}

TEST_CASE("tan of 28.6 degrees: a rational just below, proven by an independent check") {
  const Rational deg = parse_rational("28.6");
  const Rational t = tan_degrees_below(deg);
  CHECK(compare_atan_with_degrees(t, deg) == -1);
  CHECK(compare_atan_with_degrees(t + Rational(1, 1000000), deg) == 1);
  // The default target 109/200 is below too (DESIGN.md), but t is closer.
  CHECK(compare_atan_with_degrees(Rational(109, 200), deg) == -1);
  CHECK(t > Rational(109, 200));
  const Rational u = tan_degrees_above(deg);
  CHECK(compare_atan_with_degrees(u, deg) == 1);
  CHECK(u - t <= Rational(2, 1000000000));
}

TEST_CASE("tan bounds bracket random decimal angles, narrowly") {
  std::mt19937 rng(286);
  std::uniform_int_distribution<int> tenths(1, 899);
  for (int round = 0; round < 25; ++round) {
    const Rational deg(tenths(rng), 10);
    CAPTURE(to_decimal(deg));
    const TanBounds b = tan_degrees_bounds(deg, 40);
    CHECK(b.lower < b.upper);
    CHECK(b.upper - b.lower <= (b.lower > 1 ? b.lower : Rational(1)) * Rational(1, 1LL << 40));
    CHECK(compare_atan_with_degrees(b.lower, deg) == -1);
    CHECK(compare_atan_with_degrees(b.upper, deg) == 1);
    const Rational t = tan_degrees_below(deg, 6);
    CHECK(compare_atan_with_degrees(t, deg) == -1);
    CHECK(compare_atan_with_degrees(t + Rational(1, 1000000), deg) == 1);
  }
  CHECK_THROWS_AS(tan_degrees_bounds(Rational(90)), std::invalid_argument);
  CHECK_THROWS_AS(tan_degrees_bounds(Rational(0)), std::invalid_argument);
}
