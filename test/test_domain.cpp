// The input preparation of Sec. 3.1 (domain/): the network and its joints, straight
// segments split exactly at their crossings (domain/split_crossings.hpp), loops and the
// domain sides of every curve (domain/domain_sides.hpp), prepare_domain's postconditions.
#include <doctest/doctest.h>

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/jacobian.hpp"
#include "certmesh/geom/segment.hpp"
#include "certmesh/bezier/curve_regularity.hpp"
#include "certmesh/domain/prepare.hpp"
#include "certmesh/domain/repair_handles.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/domain/split_crossings.hpp"
#include "certmesh/domain/validate.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/pipeline/mesher.hpp"
#include "mesh_checks.hpp"
#include "test_util.hpp"

#include <algorithm>
#include <map>
#include <random>
#include <set>

using namespace certmesh;
using namespace certmesh::domain;
using certmesh::pipeline::MeshOptions;
using certmesh::pipeline::MeshResult;
using certmesh::pipeline::mesh_curves;
using certmesh::test::add_polygon;
using certmesh::test::check_mesh;
using certmesh::test::contains;
using certmesh::test::input_error_of;
using certmesh::test::segment;

namespace {

void add(CurveInput& in, std::vector<Point2> poles) {
  const auto id = static_cast<long long>(100 + in.curves.size());
  in.curves.push_back(InputCurve{id, BezierCurve(std::move(poles)), 0});
}

void add_line(CurveInput& in, Rational x0, Rational y0, Rational x1, Rational y1) {
  add(in, {Point2(std::move(x0), std::move(y0)), Point2(std::move(x1), std::move(y1))});
}

const Joint* joint_at(const CurveNetwork& net, const Point2& p) {
  for (const Joint& j : net.joints)
    if (j.point == p) return &j;
  return nullptr;
}

// Every network curve is its input curve restricted to its range, the ranges of each input
// curve tile [0, 1] without gaps, and no two straight curves cross or form a T-junction.
void check_split_network(const CurveInput& in, const CurveNetwork& net) {
  std::map<std::size_t, std::vector<std::pair<Rational, Rational>>> ranges;
  for (const NetworkCurve& nc : net.curves) {
    REQUIRE(nc.input_index < in.curves.size());
    REQUIRE(nc.input_t0 < nc.input_t1);
    const BezierCurve expect = elevate(restrict_to(in.curves[nc.input_index].curve, nc.input_t0, nc.input_t1), net.order);
    CHECK(nc.curve.poles == expect.poles);
    CHECK(nc.id == in.curves[nc.input_index].id);
    CHECK_FALSE(nc.is_virtual);
    ranges[nc.input_index].push_back({nc.input_t0, nc.input_t1});
  }
  CHECK(ranges.size() == in.curves.size());
  for (auto& [index, r] : ranges) {
    std::sort(r.begin(), r.end());
    CHECK(r.front().first == 0);
    CHECK(r.back().second == 1);
    for (std::size_t k = 1; k < r.size(); ++k) CHECK(r[k - 1].second == r[k].first);
  }
  std::vector<std::size_t> straight;
  for (std::size_t i = 0; i < net.curves.size(); ++i)
    if (is_straight(net.curves[i].curve)) straight.push_back(i);
  std::size_t crossings = 0, t_junctions = 0;
  for (std::size_t x = 0; x < straight.size(); ++x) {
    const BezierCurve& a = net.curves[straight[x]].curve;
    for (std::size_t y = x + 1; y < straight.size(); ++y) {
      const BezierCurve& b = net.curves[straight[y]].curve;
      const SegmentRelation rel = segment_relation(a.front(), a.back(), b.front(), b.back());
      if (rel == SegmentRelation::Crossing) ++crossings;
      if (rel == SegmentRelation::TouchAtEndpoint) {
        const Point2 p = *segment_intersection_point(a.front(), a.back(), b.front(), b.back());
        if (p != a.front() && p != a.back()) ++t_junctions;
        if (p != b.front() && p != b.back()) ++t_junctions;
      }
    }
  }
  CHECK(crossings == 0);
  CHECK(t_junctions == 0);
}

// Distinct points interior to some straight input segment where another one crosses or
// ends: all pairs, no sweep (the reference count).
std::size_t brute_force_split_points(const CurveInput& in) {
  std::set<Point2> pts;
  for (std::size_t i = 0; i < in.curves.size(); ++i) {
    for (std::size_t j = i + 1; j < in.curves.size(); ++j) {
      const BezierCurve& a = in.curves[i].curve;
      const BezierCurve& b = in.curves[j].curve;
      if (segment_relation(a.front(), a.back(), b.front(), b.back()) == SegmentRelation::Overlapping) {
        // collinear: the end points of each strictly inside the other
        auto inside = [](const BezierCurve& c, const Point2& q) {
          const Rational t = dot(q - c.front(), c.back() - c.front()) / squared_length(c.back() - c.front());
          return t > 0 && t < 1;
        };
        for (const Point2& q : {b.front(), b.back()})
          if (inside(a, q)) pts.insert(q);
        for (const Point2& q : {a.front(), a.back()})
          if (inside(b, q)) pts.insert(q);
        continue;
      }
      const auto p = segment_intersection_point(a.front(), a.back(), b.front(), b.back());
      if (!p) continue;
      const bool end_of_a = *p == a.front() || *p == a.back();
      const bool end_of_b = *p == b.front() || *p == b.back();
      if (!end_of_a || !end_of_b) pts.insert(*p);
    }
  }
  return pts.size();
}


}  // namespace

TEST_CASE("is_straight: exactly an elevated segment") {
  const BezierCurve seg({Point2(0, 0), Point2(3, 1)});
  CHECK(is_straight(seg));
  CHECK(is_straight(elevate(seg, 4)));
  CHECK_FALSE(is_straight(BezierCurve({Point2(0, 0), Point2(1, 0), Point2(3, 0)})));  // uneven
  CHECK_FALSE(is_straight(BezierCurve({Point2(0, 0), Point2(1, 1), Point2(2, 0)})));  // bent
  CHECK_FALSE(is_straight(BezierCurve({Point2(1, 1), Point2(1, 1)})));                // a point
}

TEST_CASE("a # grid: four crossings, every segment in three pieces") {
  CurveInput in;
  add_line(in, 0, 1, 3, 1);
  add_line(in, 0, 2, 3, 2);
  add_line(in, 1, 0, 1, 3);
  add_line(in, 2, 0, 2, 3);
  CurveNetwork net = build_network(in, 0);
  CHECK(split_straight_crossings(net) == 4);
  CHECK(net.curves.size() == 12);
  CHECK(net.joints.size() == 12);
  for (int x = 1; x <= 2; ++x)
    for (int y = 1; y <= 2; ++y) {
      const Joint* j = joint_at(net, Point2(x, y));
      REQUIRE(j != nullptr);
      CHECK(j->ends.size() == 4);
    }
  // pieces replace their curve in place, in parameter order
  for (std::size_t k = 0; k < 12; ++k) {
    CHECK(net.curves[k].input_index == k / 3);
    CHECK(net.curves[k].input_t0 == Rational(static_cast<long>(k % 3), 3));
  }
  check_split_network(in, net);
  validate_network(net, "grid");
  CHECK(split_straight_crossings(net) == 0);  // idempotent
}

TEST_CASE("three segments through one rational point: one joint with six ends") {
  CurveInput in;
  const Point2 c(Rational(1, 3), Rational(2, 7));
  const Point2 dirs[3] = {Point2(1, 0), Point2(Rational(1, 5), 1), Point2(-2, 3)};
  for (const Point2& d : dirs) add(in, {c - d * Rational(2, 3), c + d * Rational(3, 4)});
  CurveNetwork net = build_network(in, 0);
  CHECK(split_straight_crossings(net) == 1);
  CHECK(net.curves.size() == 6);
  const Joint* j = joint_at(net, c);
  REQUIRE(j != nullptr);
  CHECK(j->ends.size() == 6);
  for (const NetworkCurve& nc : net.curves)
    CHECK((nc.input_t0 == Rational(8, 17) || nc.input_t1 == Rational(8, 17)));  // (2/3) / (2/3 + 3/4)
  check_split_network(in, net);
  validate_network(net, "star");
}

TEST_CASE("T-junctions split only the curve touched in its interior") {
  CurveInput in;
  add_line(in, 0, 0, 3, 0);  // touched at (1, 0) and (2, 0)
  add_line(in, 1, 0, 1, 2);  // ends on curve 0
  add_line(in, 2, -1, 2, 0);  // ends on curve 0 from below
  add_line(in, 3, 0, 5, 1);  // shares curve 0's end: no split
  CurveNetwork net = build_network(in, 0);
  CHECK(split_straight_crossings(net) == 2);
  REQUIRE(net.curves.size() == 6);
  CHECK(net.curves[0].input_t1 == Rational(1, 3));
  CHECK(net.curves[1].input_t1 == Rational(2, 3));
  const Joint* j = joint_at(net, Point2(1, 0));
  REQUIRE(j != nullptr);
  CHECK(j->ends.size() == 3);
  check_split_network(in, net);
}

TEST_CASE("a crossing at a non-dyadic parameter, also with curves elevated to order 3") {
  CurveInput in;
  add_line(in, 0, 0, 7, 0);
  add_line(in, 2, -1, 2, 4);  // crosses curve 0 at s = 2/7, itself at s = 1/5
  add_line(in, Rational(-1, 3), Rational(10, 3), Rational(20, 3), Rational(-1, 3));
  for (int order : {0, 3}) {
    CAPTURE(order);
    CurveNetwork net = build_network(in, order);
    const std::size_t added = split_straight_crossings(net);
    CHECK(added == 3);
    CHECK(added == brute_force_split_points(in));
    CHECK(net.curves[0].input_t1 == Rational(2, 7));
    CHECK(net.curves[0].curve.degree() == (order == 0 ? 1 : 3));
    for (const NetworkCurve& nc : net.curves) CHECK(is_straight(nc.curve));
    check_split_network(in, net);
    validate_network(net, "elevated");
  }
}

TEST_CASE("not split: uneven collinear poles, straight against curved; overlaps are split") {
  SUBCASE("uneven collinear poles") {
    CurveInput in;
    add(in, {Point2(0, 0), Point2(1, 0), Point2(4, 0)});
    add_line(in, 2, -1, 2, 1);
    CurveNetwork net = build_network(in, 0);
    CHECK(split_straight_crossings(net) == 0);
    CHECK(net.curves.size() == 2);
    const std::string msg = input_error_of([&] { validate_network(net, "uneven"); });
    CHECK(contains(msg, "curve_id 100"));
    CHECK(contains(msg, "curve_id 101"));
  }
  SUBCASE("collinear overlap: cut at each other's ends, the common part merged") {
    CurveInput in;
    add_line(in, 0, 0, 2, 0);
    add_line(in, 1, 0, 3, 0);
    CurveNetwork net = build_network(in, 0);
    CHECK(split_straight_crossings(net) == 2);  // at (1, 0) and (2, 0)
    CHECK(net.curves.size() == 4);
    CHECK(merge_duplicate_curves(net) == 1);
    REQUIRE(net.curves.size() == 3);
    // the common piece [1, 2] is input 0 over [1/2, 1] and input 1 over [0, 1/2]
    const NetworkCurve& common = net.curves[1];
    CHECK(common.input_index == 0);
    REQUIRE(common.aliases.size() == 1);
    CHECK(common.aliases[0].input_index == 1);
    CHECK(common.aliases[0].input_t_start == 0);
    CHECK(common.aliases[0].input_t_end == Rational(1, 2));
    validate_network(net, "overlap");
  }
  SUBCASE("straight crossing curved") {
    CurveInput in;
    add(in, {Point2(0, 0), Point2(1, 2), Point2(2, 0)});
    add_line(in, 0, Rational(1, 2), 2, Rational(1, 2));
    CurveNetwork net = build_network(in, 0);
    CHECK(split_straight_crossings(net) == 0);
    const std::string msg = input_error_of([&] { validate_network(net, "curved"); });
    CHECK(contains(msg, "curve_id 100"));
    CHECK(contains(msg, "curve_id 101"));
  }
}

TEST_CASE("seeded random segment sets: no crossings left, exact restrictions, tiled ranges") {
  std::mt19937 rng(4242);
  for (int round = 0; round < 12; ++round) {
    CAPTURE(round);
    // small rounds: long segments on a coarse grid (many shared points, T-junctions and
    // overlaps); large rounds: many short segments (the sweep prunes most pairs)
    const bool large = round >= 10;
    const int grid = large ? 3000 : (round % 2 == 0 ? 12 : 1000);
    std::uniform_int_distribution<int> coord(0, grid), offset(-60, 60);
    CurveInput in;
    const int count = large ? 1000 : 40;
    while (static_cast<int>(in.curves.size()) < count) {
      const Point2 a(Rational(coord(rng), 3), coord(rng));
      const Point2 b = large ? a + Point2(Rational(offset(rng), 3), offset(rng))
                             : Point2(Rational(coord(rng), 3), coord(rng));
      if (a == b) continue;
      in.curves.push_back(InputCurve{static_cast<long long>(in.curves.size()), BezierCurve({a, b}), 0});
    }
    const int order = round % 3 == 0 ? 2 : 0;
    CurveNetwork net = build_network(in, order);
    const std::size_t added = split_straight_crossings(net);
    CHECK(added == brute_force_split_points(in));
    CHECK(added > 0);
    check_split_network(in, net);
    CHECK(split_straight_crossings(net) == 0);
  }
}

namespace {

// The mesh of the input: element areas sum to `area`, `regions` distinct regions, and no
// curve edge on input curve `first_inner` or later spans one of `cuts` (its split points).
void check_meshed(const CurveInput& in, const Rational& area, std::size_t regions, std::size_t split_points,
                  std::size_t first_inner, const std::vector<std::vector<Rational>>& cuts) {
  const MeshResult r = mesh_curves(in, MeshOptions{});
  CHECK(r.stats.split_points == split_points);
  const auto rep = check_mesh(in, r.mesh, MeshOptions{});
  CHECK(rep.area == area);
  CHECK(rep.regions == regions);
  for (const CurveEdge& e : r.mesh.curve_edges) {
    if (e.curve < first_inner) continue;
    const Rational lo = std::min(e.t0, e.t1), hi = std::max(e.t0, e.t1);
    for (const Rational& c : cuts[e.curve - first_inner]) CHECK((hi <= c || lo >= c));
  }
}

}  // namespace

TEST_CASE("end to end: a square with both diagonals, or with a \"+\", meshes into four regions") {
  CurveInput in;
  in.source_name = "square";
  add_line(in, 0, 0, 4, 0);
  add_line(in, 4, 0, 4, 4);
  add_line(in, 4, 4, 0, 4);
  add_line(in, 0, 4, 0, 0);
  add_line(in, 0, 0, 4, 4);
  add_line(in, 4, 0, 0, 4);
  const Rational half(1, 2);
  check_meshed(in, 16, 4, 1, 4, {{half}, {half}});
  // a "+" whose four ends are T-junctions on the sides, crossing at a non-dyadic point:
  // 5 split points, 4 regions (every face touches the outer side: see the report about
  // faces enclosed by interface curves, which domain_sides treats as holes)
  in.curves.resize(4);
  add_line(in, 1, 0, 1, 4);
  add_line(in, 0, Rational(1, 3), 4, Rational(1, 3));
  check_meshed(in, 16, 4, 5, 4, {{Rational(1, 12)}, {Rational(1, 4)}});
}

TEST_CASE("joint order: ends leaving in one direction are sorted by their bending") {
  // three curves leave (0, 0) along +x (the start of direction_less): bending down, straight,
  // bending up; and one along -y. CCW order from -y: down, straight, up (a run at +x).
  CurveInput in;
  in.source_name = "fan";
  auto cubic = [](long long id, std::vector<Point2> p) { return InputCurve{id, BezierCurve(std::move(p)), 0}; };
  in.curves.push_back(cubic(0, {Point2(0, 0), Point2(1, 0), Point2(2, 1), Point2(3, 3)}));
  in.curves.push_back(cubic(1, {Point2(0, 0), Point2(1, 0), Point2(2, 0), Point2(3, 0)}));
  in.curves.push_back(cubic(2, {Point2(0, 0), Point2(1, 0), Point2(2, -1), Point2(3, -3)}));
  in.curves.push_back(cubic(3, {Point2(0, 0), Point2(0, -1), Point2(1, -2), Point2(1, -3)}));
  const domain::CurveNetwork net = domain::build_network(in, 0);
  const domain::Joint& j = net.joints[net.start_joint[0]];
  REQUIRE(j.ends.size() == 4);
  std::vector<long long> ids;
  for (const domain::CurveEnd& e : j.ends) ids.push_back(net.curves[e.curve].id);
  // cyclic order down(2), straight(1), up(0), then -y(3): a rotation of {2, 1, 0, 3}
  const std::vector<long long> want{2, 1, 0, 3};
  bool rotation = false;
  for (std::size_t k = 0; k < 4; ++k) {
    bool same = true;
    for (std::size_t i = 0; i < 4; ++i) same = same && ids[(k + i) % 4] == want[i];
    rotation = rotation || same;
  }
  CHECK(rotation);
  std::size_t zero = 0, full = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    zero += net.sector_is_zero(j, k);
    full += net.sector_is_full_turn(j, k);
  }
  CHECK(zero == 2);  // down -> straight, straight -> up
  CHECK(full == 0);
}

TEST_CASE("domain sides of random nested rectangles match their nesting depth") {
  // Laminar families of axis-parallel rectangles on a small integer grid: many joints share
  // x or y coordinates, so rays through joints (degenerate, replaced) are common. A
  // rectangle at nesting depth d (outermost 1) has the domain inside iff d is odd.
  std::mt19937 rng(4242);
  for (int trial = 0; trial < 25; ++trial) {
    CAPTURE(trial);
    CurveInput in;
    in.source_name = "rectangles";
    std::vector<std::pair<std::size_t, bool>> loop_of_curve;  // (depth, counter-clockwise)
    // split the box [x0, x1] x [y0, y1] into a grid of cells and maybe put a rectangle in each
    auto fill = [&](auto&& self, int x0, int y0, int x1, int y1, std::size_t depth) -> void {
      if (x1 - x0 < 4 || y1 - y0 < 4 || depth > 4) return;
      const int nx = 1 + static_cast<int>(rng() % 2), ny = 1 + static_cast<int>(rng() % 2);
      for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
          const int cx0 = x0 + (x1 - x0) * i / nx, cx1 = x0 + (x1 - x0) * (i + 1) / nx;
          const int cy0 = y0 + (y1 - y0) * j / ny, cy1 = y0 + (y1 - y0) * (j + 1) / ny;
          if (cx1 - cx0 < 4 || cy1 - cy0 < 4 || rng() % 4 == 0) continue;
          const int ax = cx0 + 1, ay = cy0 + 1, bx = cx1 - 1, by = cy1 - 1;
          const bool ccw = rng() % 2 == 0;
          std::vector<std::pair<int, int>> c{{ax, ay}, {bx, ay}, {bx, by}, {ax, by}};
          if (!ccw) std::reverse(c.begin(), c.end());
          add_polygon(in, c);
          for (int k = 0; k < 4; ++k) loop_of_curve.push_back({depth, ccw});
          self(self, ax, ay, bx, by, depth + 1);
        }
    };
    fill(fill, 0, 0, 64, 64, 1);
    if (in.curves.empty()) continue;
    const domain::CurveNetwork net = domain::build_network(in, 0);
    const domain::DomainSides ds = domain::classify_domain_sides(net, in, domain::loop_curves(in));
    for (std::size_t c = 0; c < net.curves.size(); ++c) {
      const auto [depth, ccw] = loop_of_curve[net.curves[c].input_index];
      const bool inside_domain = depth % 2 == 1;
      // Left is inside for a counter-clockwise loop
      CHECK(ds.side[c][0] == (ccw ? inside_domain : !inside_domain));
      CHECK(ds.side[c][1] == (ccw ? !inside_domain : inside_domain));
    }
  }
}

TEST_CASE("loop curves: cycles of the input; dangling chains and bridges are feature curves") {
  CurveInput in;
  in.source_name = "dumbbell";
  add_polygon(in, {{0, 0}, {2, 0}, {2, 2}, {0, 2}});  // 0-3
  add_polygon(in, {{4, 0}, {6, 0}, {6, 2}, {4, 2}});  // 4-7
  in.curves.push_back(segment(8, 2, 2, 3, 3));         // a bridge of two pieces
  in.curves.push_back(segment(9, 3, 3, 4, 2));
  in.curves.push_back(segment(10, 6, 2, 7, 3));        // a dangling tail
  in.curves.push_back({11, BezierCurve(std::vector<Point2>{Point2(0, 0), Point2(-1, 1), Point2(0, 2)}), 0});  // parallel to 3
  const std::vector<bool> loops = domain::loop_curves(in);
  for (std::size_t c = 0; c < 8; ++c) CHECK(loops[c]);
  CHECK_FALSE(loops[8]);
  CHECK_FALSE(loops[9]);
  CHECK_FALSE(loops[10]);
  CHECK(loops[11]);  // with curve 3 it bounds a lens
  // the bridge and the tail are enclosed by no loop: the padded box is meshed
  pipeline::MeshOptions opt;
  const auto r = pipeline::mesh_curves(in, opt);
  CHECK(r.stats.box_mode);
  CHECK(check_mesh(in, r.mesh, opt).covered_sides == 2 * in.curves.size());
  opt.box = pipeline::BoxMode::Refuse;  // the loops alone: the bridge is named
  CHECK(contains(input_error_of([&] { pipeline::mesh_curves(in, opt); }), "curve 8 (curve_id 8)"));
}

TEST_CASE("prepare_domain: every test domain gives a valid network with known domain sides") {
  for (const char* f : {"disc4.json", "notched_disc.json", "network6.json", "corner1.json", "lens_hole.json",
                        "lens_cusp.json", "cusp_outside.json", "open_curves.json", "degrees1to5.json"}) {
    CAPTURE(f);
    const CurveInput in = io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/domains/" + f);
    const PreparedDomain d = prepare_domain(in, {});
    CHECK(d.is_valid() == "");
    CHECK(d.net.is_valid() == "");
    CHECK(d.sides.is_valid(d.net) == "");
    CHECK(d.sides.side.size() == d.net.curves.size());
    // every input curve has a network piece, and the pieces keep their input's orientation
    std::set<std::size_t> inputs;
    for (const NetworkCurve& nc : d.net.curves) inputs.insert(nc.input_index);
    CHECK(inputs.size() == in.curves.size());
    if (d.box_mode) {
      for (const auto& s : d.sides.side) CHECK((s[0] && s[1]));
    } else {
      CHECK(d.sides.bounded_faces >= 1);
    }
    // the fallback sides keep all sides but those facing a zero angle
    const DomainSides both = both_sides_except_zero_sectors(d);
    CHECK(both.is_valid(d.net) == "");
    CHECK(both.exterior_sides == 2 * d.zero_angles.size());
  }
}

TEST_CASE("is_valid finds a broken network, broken sides and a zero angle inside the domain") {
  const CurveInput in = io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/domains/cusp_outside.json");
  const PreparedDomain good = prepare_domain(in, {});
  REQUIRE(good.is_valid() == "");
  REQUIRE(!good.zero_angles.empty());
  PreparedDomain d = good;
  d.net.joints[0].ends.pop_back();  // an end no longer listed
  CHECK(d.net.is_valid() != "");
  d = good;
  d.net.start_joint[0] = (d.net.start_joint[0] + 1) % d.net.joints.size();
  CHECK(d.net.is_valid() != "");  // a curve listed at a joint that is not its start's
  d = good;
  d.sides.exterior_sides += 1;
  CHECK(d.sides.is_valid(d.net) != "");
  d = good;
  for (auto& s : d.sides.side) s = {true, true};  // every side domain, also at the cusp
  d.sides.exterior_sides = 0;
  CHECK(contains(d.is_valid(), "zero angle inside the domain"));
}

TEST_CASE("input errors carry their data: file, line, input curves, point, option") {
  auto error_of = [](auto&& f) -> std::optional<InputError> {
    try {
      f();
    } catch (const InputError& e) {
      return e;
    }
    return std::nullopt;
  };
  // a curved crossing: both input curves and a point near the crossing
  const auto crossing = error_of([] {
    prepare_domain(io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/hostile/curved_crossing.json"), {});
  });
  REQUIRE(crossing.has_value());
  CHECK(crossing->site().curves.size() == 2);
  CHECK(crossing->site().point.has_value());
  CHECK(test::contains(crossing->site().file, "curved_crossing.json"));
  // a zero angle inside the domain: the two curves and the joint exactly
  const auto cusp = error_of([] {
    prepare_domain(io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/domains/cusp_inside.json"), {});
  });
  REQUIRE(cusp.has_value());
  CHECK(cusp->site().curves.size() == 2);
  REQUIRE(cusp->site().point.has_value());
  CHECK((*cusp->site().point)[0] == 0);
  // a zero-length curve: its line in the file
  CurveInput in;
  in.source_name = "dots";
  in.curves.push_back({7, BezierCurve(std::vector<Point2>{Point2(1, 1), Point2(1, 1)}), 12});
  const auto dot = error_of([&] { prepare_domain(in, {}); });
  REQUIRE(dot.has_value());
  CHECK(dot->site().line == 12);
  CHECK(dot->site().curves == std::vector<std::size_t>{0});
  // an option: a hole point outside every loop
  DomainOptions o;
  o.hole_points = {Point2(100, 100)};
  const auto hole = error_of([&] {
    prepare_domain(io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/domains/disc4.json"), o);
  });
  REQUIRE(hole.has_value());
  CHECK(hole->site().item == "--hole");
}

TEST_CASE("degenerate handles: refused by name, repaired on request by a small dyadic offset") {
  CurveInput in;
  in.source_name = "handles";
  // a quartic arch whose first handle sits on its start point and whose last on its end
  in.curves.push_back(
      {0, BezierCurve(std::vector<Point2>{Point2(0, 0), Point2(0, 0), Point2(2, 3), Point2(4, 0), Point2(4, 0)}), 1});
  in.curves.push_back(segment(1, 4, 0, 0, 0));
  const std::string refused = input_error_of([&] { prepare_domain(in, {}); });
  CHECK(contains(refused, "degenerate handle"));
  CHECK(contains(refused, "--repair-handles"));
  CHECK(contains(refused, "curve 0"));
  CurveInput fixed = in;
  const std::vector<HandleRepair> repairs = repair_degenerate_handles(fixed);
  REQUIRE(repairs.size() == 2);
  CHECK(repairs[0].pole == 1);
  CHECK(repairs[1].pole == 3);
  for (const HandleRepair& r : repairs) {
    CHECK(r.from != r.to);
    // along the next control point's direction, by a dyadic fraction 2^-k, k in 1..20
    const Point2 end = r.pole == 1 ? Point2(0, 0) : Point2(4, 0);
    const Point2 toward = Point2(2, 3);
    const Rational e = (r.to.y - end.y) / (toward.y - end.y);
    CHECK((r.to.x - end.x) == e * (toward.x - end.x));
    bool dyadic = false;
    for (int k = 1; k <= 20; ++k) dyadic = dyadic || e == power_of_two(-k);
    CHECK(dyadic);
  }
  CHECK(regularity(fixed.curves[0].curve, 20).status == Certainty::Holds);
  const PreparedDomain d = prepare_domain(fixed, {});
  CHECK(d.is_valid() == "");
  const auto r = mesh_curves(fixed, MeshOptions{});
  check_mesh(fixed, r.mesh, MeshOptions{});
  CHECK(repair_degenerate_handles(fixed).empty());  // nothing left to repair
}

TEST_CASE("joint weights at order 2: one weight per joint near 1, the same points at the mapped parameters") {
  const Rational tol = power_of_two(-8);
  struct Case {
    const char* file;
    int order;
  };
  // unit_disc_cubic_arcs: conics written as cubics, at order 3 (elevations: any end weights)
  for (const Case& k : {Case{"unit_disc.json", 2}, Case{"quarter_disc.json", 2}, Case{"plate_3_holes.json", 2},
                        Case{"rounded_rectangle.json", 2}, Case{"unit_disc_cubic_arcs.json", 3}}) {
    const std::string file = k.file;
    CAPTURE(file);
    CurveInput in = io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/rational/" + file);
    DomainOptions opt;
    opt.order = k.order;
    const PreparedDomain d = prepare_domain(in, opt);
    REQUIRE(d.net.pieces == PieceWeights::NearUnitEnds);
    REQUIRE(d.net.is_valid() == "");
    std::size_t weighted_joints = 0;
    for (const Joint& j : d.net.joints) {
      const Rational w = d.net.end_weight(j.ends.front());
      for (const CurveEnd& e : j.ends) CHECK(d.net.end_weight(e) == w);
      CHECK(w >= 1 - tol);
      CHECK(w <= 1 + tol);
      weighted_joints += w != 1;
    }
    // the quarter circles' class-2 ends: a weight near 1 but not 1 (50/49 and the like);
    // elevated conics take any end weights, so their joints all keep 1
    if (k.order == 2) CHECK(weighted_joints > 0);
    else CHECK(weighted_joints == 0);
    for (const NetworkCurve& nc : d.net.curves) {
      CAPTURE(nc.id);
      CHECK(nc.curve.degree() == k.order);
      const InputCurve& ic = in.curves[nc.input_index];
      for (int k = 0; k <= 8; ++k) {
        const Rational u(k, 8);
        const Rational t = nc.input_t0 + nc.input_fraction(u) * (nc.input_t1 - nc.input_t0);
        const Point2 expected = ic.is_rational() ? evaluate(ic.curve, ic.weights, t) : evaluate(ic.curve, t);
        CHECK(evaluate(nc.curve, nc.weights, u) == expected);
      }
    }
  }
  // the polynomial pipeline is untouched at order 3
  CurveInput disc = io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/rational/unit_disc.json");
  DomainOptions three;
  three.order = 3;
  CHECK(prepare_domain(disc, three).net.pieces == PieceWeights::UnitEnds);
}

TEST_CASE("rational curves are balanced: about equal end speeds, the same points at the mapped parameters") {
  // The unit disc's quarter circles (1, 1, 2) move twice as fast at one end as at the other.
  CurveInput in = io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/rational/unit_disc.json");
  DomainOptions opt;
  opt.order = 3;
  const PreparedDomain d = prepare_domain(in, opt);
  REQUIRE(d.net.curves.size() == 4);
  for (const NetworkCurve& nc : d.net.curves) {
    CAPTURE(nc.id);
    REQUIRE(nc.is_rational());
    CHECK(nc.moebius_rho != 1);
    const Rational v0 = squared_length(derivative_at(nc.curve, nc.weights, Rational(0)));
    const Rational v1 = squared_length(derivative_at(nc.curve, nc.weights, Rational(1)));
    // rho^4 within a factor 1 +- 1/16 of the squared-speed ratio (a little more: the bracket
    // comes from square-root bounds), so the squared speeds now agree within about 7%
    CHECK(v1 / v0 >= Rational(8, 9));
    CHECK(v1 / v0 <= Rational(9, 8));
    const InputCurve& ic = in.curves[nc.input_index];
    for (int k = 0; k <= 8; ++k) {
      const Rational u(k, 8);
      const Rational t = nc.input_t0 + nc.input_fraction(u) * (nc.input_t1 - nc.input_t0);
      CHECK(evaluate(nc.curve, nc.weights, u) == evaluate(ic.curve, ic.weights, t));
    }
  }
  CHECK(d.net.curves[0].input_fraction(Rational(0)) == 0);
  CHECK(d.net.curves[0].input_fraction(Rational(1)) == 1);
  // a polynomial curve is left as it is
  CurveInput mixed;
  add(mixed, {{0, 0}, {1, 0}});
  mixed.curves.push_back(in.curves[0]);
  mixed.curves.back().curve = BezierCurve({{1, 0}, {1, 1}, {0, 1}});
  mixed.curves.back().weights = {Rational(3), Rational(1), Rational(1)};
  add(mixed, {{0, 1}, {0, 0}});
  const PreparedDomain m = prepare_domain(mixed, opt);
  for (const NetworkCurve& nc : m.net.curves) CHECK((nc.moebius_rho == 1) == !nc.is_rational());
}
