// Tests of pipeline/pslg_mesher.hpp (the engine of `certmesh pslg`) on seeded random PSLGs:
// exact area, angles, segment coverage, markers, exact attribute interpolation, determinism.
#include <doctest/doctest.h>

#include "certmesh/geom/angle.hpp"
#include "certmesh/geom/segment.hpp"
#include "certmesh/io/triangle_files.hpp"
#include "certmesh/pipeline/pslg_mesher.hpp"

#include <map>
#include <random>

using namespace certmesh;

namespace {

Rational linear_attribute(const Point2& p) { return 3 * p.x - p.y + Rational(1, 7); }

// An n x n grid moved by less than a tenth of a cell (so segments meet at angles > 60°),
// the outer loop as segments (marker 7 on the bottom row, else 0) and random interior grid
// edges (marker 3). Attribute: a linear function of the position.
Pslg random_domain(std::mt19937& rng, int n) {
  Pslg g;
  g.source_name = "random.poly";
  g.attribute_count = 1;
  g.has_segment_markers = true;
  std::uniform_int_distribution<int> jitter(-90, 90), coin(0, 2);
  auto id = [n](int i, int j) { return static_cast<std::size_t>(i * n + j); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      PslgVertex v;
      v.p = Point2(Rational(1000 * i + jitter(rng), 1000), Rational(1000 * j + jitter(rng), 1000));
      v.attributes = {linear_attribute(v.p)};
      g.vertices.push_back(v);
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const bool edge_i = i == 0 || i == n - 1, edge_j = j == 0 || j == n - 1;
      if (j + 1 < n && (edge_i || coin(rng) == 0)) {
        g.segments.push_back({id(i, j), id(i, j + 1), edge_i ? 0 : 3, 0});
      }
      if (i + 1 < n && (edge_j || coin(rng) == 0)) {
        g.segments.push_back({id(i, j), id(i + 1, j), j == 0 ? 7 : (edge_j ? 0 : 3), 0});
      }
    }
  }
  io::validate_pslg(g);
  return g;
}

// Doubled area of the outer loop (grid boundary, counter-clockwise).
Rational outer_area2(const Pslg& g, int n) {
  std::vector<Point2> loop;
  for (int i = 0; i < n; ++i) loop.push_back(g.vertices[static_cast<std::size_t>(i * n)].p);
  for (int j = 1; j < n; ++j) loop.push_back(g.vertices[static_cast<std::size_t>((n - 1) * n + j)].p);
  for (int i = n - 2; i >= 0; --i) loop.push_back(g.vertices[static_cast<std::size_t>(i * n + n - 1)].p);
  for (int j = n - 2; j > 0; --j) loop.push_back(g.vertices[static_cast<std::size_t>(j)].p);
  Rational a2 = 0;
  for (std::size_t k = 0; k < loop.size(); ++k) a2 += cross(loop[k], loop[(k + 1) % loop.size()]);
  return a2;
}

}  // namespace

TEST_CASE("random PSLG domains: exact area, angles, segment coverage, markers, attributes") {
  std::mt19937 rng(31337);
  for (int round = 0; round < 6; ++round) {
    const int n = 3 + round;
    const Pslg g = random_domain(rng, n);
    pipeline::PslgMeshOptions options;
    if (round % 2 == 1) options.max_area = Rational(1, 5);
    const pipeline::PslgMesh mesh = pipeline::mesh_pslg(g, options);
    const auto& v = mesh.output.vertices;
    REQUIRE(v.size() >= g.vertices.size());
    for (std::size_t k = 0; k < g.vertices.size(); ++k) CHECK(v[k].p == g.vertices[k].p);

    Rational area2 = 0;
    for (const auto& t : mesh.triangles) {
      const Point2 &a = v[t[0]].p, &b = v[t[1]].p, &c = v[t[2]].p;
      const Rational d = cross(b - a, c - a);
      CHECK(d > 0);
      CHECK(triangle_all_angles_at_least(a, b, c, options.tan_min_angle));
      if (options.max_area) CHECK(d <= 2 * *options.max_area);
      area2 += d;
    }
    CHECK(area2 == outer_area2(g, n));

    // Every output segment lies on an input segment with that marker (or 1/0 when the
    // input marker is 0), and the pieces on each input segment cover it exactly once.
    std::map<std::size_t, Rational> covered;
    for (const PslgSegment& s : mesh.output.segments) {
      bool found = false;
      for (std::size_t k = 0; k < g.segments.size() && !found; ++k) {
        const Point2 &a = g.vertices[g.segments[k].a].p, &b = g.vertices[g.segments[k].b].p;
        if (!point_on_segment(v[s.a].p, a, b) || !point_on_segment(v[s.b].p, a, b)) continue;
        found = true;
        const Rational len2 = squared_distance(a, b);
        covered[k] += abs(dot(v[s.b].p - v[s.a].p, b - a)) / len2;
        const long long want = g.segments[k].marker;
        if (want != 0) CHECK(s.marker == want);
        else CHECK((s.marker == 1 || s.marker == 0));
      }
      CHECK(found);
    }
    CHECK(covered.size() == g.segments.size());
    for (const auto& [k, fraction] : covered) CHECK(fraction == 1);

    // Steiner points: exact linear interpolation reproduces the linear attribute; vertex
    // markers: on a marker-7 segment -> 7 (bottom row).
    for (std::size_t k = 0; k < v.size(); ++k) {
      REQUIRE(v[k].attributes.size() == 1);
      CHECK(v[k].attributes[0] == linear_attribute(v[k].p));
    }
    for (const PslgSegment& s : mesh.output.segments) {
      if (s.marker == 7) {
        CHECK(v[s.a].marker != 0);
        CHECK(v[s.b].marker != 0);
      }
    }
    // The certified printed angle is a true bound: every triangle passes at its tan upper bound.
    CHECK(pipeline::certified_min_angle_degrees(mesh) >= Rational(285, 10));

    // Deterministic: the same input gives the same output.
    const pipeline::PslgMesh again = pipeline::mesh_pslg(g, options);
    CHECK(again.triangles == mesh.triangles);
    CHECK(io::format_node(again.output, io::NumberStyle::Exact) ==
          io::format_node(mesh.output, io::NumberStyle::Exact));
  }
}

TEST_CASE("holes, regions and the Triangle-style split at a vertex inside a segment") {
  // Square [0,4]^2 split by x = 2 into two regions (attributes 5 and 6), a hole [2.5,3.5]^2 in
  // the right one, and vertex (2, 0) lying inside the bottom segment (0,0)-(4,0).
  const std::string text =
      "11 2 0 0\n0 0 0\n1 4 0\n2 4 4\n3 0 4\n4 2 0\n5 2 4\n"
      "6 2.5 2.5\n7 3.5 2.5\n8 3.5 3.5\n9 2.5 3.5\n10 1 1\n"
      "9 1\n0 0 1 4\n1 1 2 0\n2 2 3 0\n3 3 0 0\n4 4 5 9\n5 6 7 0\n6 7 8 0\n7 8 9 0\n8 9 6 0\n"
      "1\n0 3 3\n2\n0 1 2 5 -1\n1 3 1 6 -1\n";
  const Pslg g = io::parse_poly(text, "rh.poly");
  pipeline::PslgMeshOptions options;
  options.max_area = Rational(1, 2);
  const pipeline::PslgMesh mesh = pipeline::mesh_pslg(g, options);
  const auto& v = mesh.output.vertices;
  Rational area2 = 0;
  std::map<std::string, Rational> area_by_attribute;
  REQUIRE(mesh.triangle_attributes.size() == mesh.triangles.size());
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    const auto& t = mesh.triangles[k];
    const Rational d = cross(v[t[1]].p - v[t[0]].p, v[t[2]].p - v[t[0]].p);
    area2 += d;
    area_by_attribute[mesh.triangle_attributes[k].str()] += d;
  }
  CHECK(area2 == 2 * (16 - 1));
  CHECK(area_by_attribute["5"] == 2 * 8);
  CHECK(area_by_attribute["6"] == 2 * 7);
  // The bottom segment (marker 4) is split at (2, 0): the output has a segment ending there
  // on each side, both with marker 4. Vertex (2, 0) lies on segments with markers 4 and 9
  // (Triangle: either); the free vertex (1, 1) gets 0.
  int at_split = 0;
  for (const PslgSegment& s : mesh.output.segments) {
    if ((s.a == 4 || s.b == 4) && v[s.a].p.y == 0 && v[s.b].p.y == 0) {
      ++at_split;
      CHECK(s.marker == 4);
    }
  }
  CHECK(at_split == 2);
  CHECK((v[4].marker == 4 || v[4].marker == 9));
  CHECK(v[10].marker == 0);
}
