// The oracle as a library (verify/): certification and conformity of meshes from files
// and of hand-made meshes with one defect each; every check must be able to fail.
#include <doctest/doctest.h>

#include "certmesh/io/mesh_json.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/io/mesh_reader.hpp"
#include "certmesh/verify/verify_mesh.hpp"
#include "test_util.hpp"

#include <sstream>
#include <string>

using namespace certmesh;
using certmesh::test::input_error_of;

namespace {

std::string verify_file(const std::string& name) { return std::string(CERTMESH_TEST_DATA) + "/verify/" + name; }

Mesh read(const std::string& name) { return io::read_mesh_any(verify_file(name)).mesh; }

// Two linear triangles splitting the unit square along its diagonal, as one Mesh; the
// four sides are input curves 0..3 (CCW from (0,0)), the diagonal is curve 4.
Mesh unit_square(int order) {
  Mesh m;
  m.order = order;
  const std::vector<Point2> c{Point2(0, 0), Point2(1, 0), Point2(1, 1), Point2(0, 1)};
  for (const auto& corners : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
    const BezierTriangle t = linear_triangle(c[corners[0]], c[corners[1]], c[corners[2]], order);
    MeshElement e;
    for (const Point2& p : t.net) {
      std::size_t k = 0;
      while (k < m.points.size() && m.points[k] != p) ++k;
      if (k == m.points.size()) m.points.push_back(p);
      e.nodes.push_back(k);
    }
    e.sj_lower = Rational(1);
    m.triangles.push_back(std::move(e));
  }
  // triangle 0 = (0,0) (1,0) (1,1): edges 0 and 1 on curves 0 and 1, edge 2 on the diagonal
  m.curve_edges = {{0, 0, 1, 0, 0}, {1, 0, 1, 0, 1}, {4, 1, 0, 0, 2},
                   // triangle 1 = (0,0) (1,1) (0,1): edge 0 the diagonal, edges 1, 2 on curves 2, 3
                   {4, 0, 1, 1, 0}, {2, 0, 1, 1, 1}, {3, 0, 1, 1, 2}};
  return m;
}

CurveInput square_curves() {
  CurveInput in;
  in.source_name = "square";
  in.curves.push_back(test::segment(0, 0, 0, 1, 0));
  in.curves.push_back(test::segment(1, 1, 0, 1, 1));
  in.curves.push_back(test::segment(2, 1, 1, 0, 1));
  in.curves.push_back(test::segment(3, 0, 1, 0, 0));
  in.curves.push_back(test::segment(4, 0, 0, 1, 1));
  return in;
}

}  // namespace

TEST_CASE("verify_mesh: a correct mesh passes everything, with the exact area") {
  for (int n : {1, 2, 3}) {
    CAPTURE(n);
    const Mesh m = unit_square(n);
    REQUIRE(m.is_valid() == "");
    const CurveInput in = square_curves();
    verify::VerifyOptions o;
    o.rho = Rational(1);
    o.mu = Rational(5);
    o.curves = &in;
    const verify::VerifyReport r = verify::verify_mesh(m, o);
    CHECK(r.pass());
    CHECK(r.area == 1);
    CHECK(r.edges.interior == 1);
    CHECK(r.edges.boundary == 4);
    REQUIRE(r.curves.has_value());
    CHECK(r.curves->exact == 6);
    CHECK(r.curves->covered_sides == 6);  // four sides from inside, the diagonal from both
    CHECK(r.curves->partial_sides == 0);
    CHECK(r.claims_verified == 2);  // sj_lower 1 of both triangles
    CHECK(r.all.elements == 2);
    CHECK(*r.all.min_sj == 1);
  }
}

TEST_CASE("verify_mesh: each defect is found and named") {
  const CurveInput in = square_curves();
  verify::VerifyOptions o;
  o.curves = &in;
  {  // a curve edge listed twice for its curve
    Mesh m = unit_square(2);
    m.curve_edges.push_back(m.curve_edges.front());
    const auto r = verify::verify_mesh(m, o);
    CHECK(r.curves->duplicates == 1);
    CHECK_FALSE(r.pass());
  }
  {  // a side left uncovered: curve 3 loses its only edge
    Mesh m = unit_square(2);
    m.curve_edges.pop_back();
    const auto r = verify::verify_mesh(m, o);
    CHECK(r.curves->uncovered_curves == 1);
    CHECK_FALSE(r.pass());
  }
  {  // a second element on top of the first: two curve edges on one side of curve 0
    Mesh m = unit_square(2);
    m.triangles.push_back(m.triangles[0]);
    m.curve_edges.push_back({0, 0, 1, 2, 0});
    const auto r = verify::verify_mesh(m, o);
    CHECK(r.curves->overlapping_sides == 1);
    CHECK(r.edges.non_manifold >= 1);
    CHECK_FALSE(r.pass());
  }
  {  // an edge control point moved: neither the curve nor the neighbour agree
    Mesh m = unit_square(2);
    m.points.push_back(Point2(Rational(1, 2), Rational(1, 10)));
    m.triangles[0].nodes[1] = m.points.size() - 1;  // (1/2, 0) of edge 0 moved off the curve
    const auto r = verify::verify_mesh(m, o);
    CHECK(r.curves->mismatched == 1);
    CHECK_FALSE(r.pass());
  }
  {  // a false claim
    Mesh m = unit_square(2);
    m.triangles[1].mips_upper = Rational(2);  // a right isosceles triangle has MIPS 4/sqrt3 > 2
    const auto r = verify::verify_mesh(m, o);
    CHECK(r.claims_refuted == 1);
    CHECK_FALSE(r.pass());
  }
  CHECK(input_error_of([] { verify::verify_mesh(Mesh{}, {}); }) != "");  // no triangles
}

TEST_CASE("verify_mesh on the files of test/data/verify: folded, gapped, falsely certified") {
  const auto folded = verify::verify_mesh(read("folded_p2.json"), {});
  CHECK(folded.invalid == 1);
  REQUIRE(!folded.findings.empty());
  CHECK(test::contains(folded.findings.front().what, "not valid: det J = -2 <= 0"));
  REQUIRE(folded.elements.front().witness_det.has_value());
  CHECK(*folded.elements.front().witness_det <= 0);
  const auto gap = verify::verify_mesh(read("gap_p2.json"), {});
  CHECK(gap.edges.mismatched == 1);
  CHECK_FALSE(gap.pass());
  const auto claim = verify::verify_mesh(read("false_claim.json"), {});
  CHECK(claim.claims_refuted >= 1);
  verify::VerifyOptions o;
  o.rho = Rational(1, 2);
  o.mu = Rational(5);
  const CurveInput good = io::read_curve_json(verify_file("good_curves.json"));
  o.curves = &good;
  CHECK(verify::verify_mesh(read("good_p2.json"), o).pass());
  const CurveInput moved = io::read_curve_json(verify_file("moved_curves.json"));
  o.curves = &moved;
  CHECK(verify::verify_mesh(read("good_p2.json"), o).curves->mismatched >= 1);
}

TEST_CASE("the MSH reading of a mesh certifies like its JSON") {
  verify::VerifyOptions o;
  o.tags_known = false;
  const auto from_json = verify::verify_mesh(read("good_p2.json"), o);
  const auto from_msh = verify::verify_mesh(read("good_p2.msh"), o);
  CHECK(from_json.pass() == from_msh.pass());
  CHECK(from_json.area == from_msh.area);
  CHECK(from_json.all.min_sj == from_msh.all.min_sj);
}

TEST_CASE("verify_mesh: angle_lower claims are re-proven from the control nets") {
  // Both triangles of the unit square are right isosceles: smallest angle 45, cot 1.
  for (int n : {1, 3}) {
    CAPTURE(n);
    Mesh m = unit_square(n);
    const auto run = [&]() { return verify::verify_mesh(m, verify::VerifyOptions{}); };
    m.triangles[0].angle_lower = Rational(1);       // exact: holds
    m.triangles[1].angle_lower = Rational(3, 2);    // a smaller angle (56 degrees): holds
    verify::VerifyReport r = run();
    CHECK(r.pass());
    CHECK(r.claims_verified == 4);  // two sj_lower, two angle_lower
    REQUIRE(r.elements[0].angle_cot.has_value());
    CHECK(*r.elements[0].angle_cot == 1);
    // A forged claim: cot 999/1000 is an angle of 45.03 degrees, above the true 45.
    m.triangles[1].angle_lower = Rational(999, 1000);
    r = run();
    CHECK_FALSE(r.pass());
    CHECK(r.claims_refuted == 1);
    REQUIRE(r.findings.size() == 1);
    CHECK(r.findings[0].element == 1);
    CHECK(test::contains(r.findings[0].what, "claimed angle_lower 999/1000 is false"));
    CHECK(test::contains(r.findings[0].what, "is 1)"));
    // Older files have no angle_lower: nothing is claimed, the angles are still computed.
    std::ostringstream json;
    m.triangles[1].angle_lower = std::nullopt;
    io::write_mesh_json(json, m);
    std::string text = json.str();
    for (std::size_t at; (at = text.find(", \"angle_lower\": ")) != std::string::npos;)
      text.erase(at, text.find('}', at) - at);
    CHECK_FALSE(test::contains(text, "angle_lower"));
    const Mesh old = io::parse_mesh_json(text, "old.json");
    CHECK_FALSE(old.triangles[0].angle_lower.has_value());
    r = verify::verify_mesh(old, verify::VerifyOptions{});
    CHECK(r.pass());
    CHECK(*r.elements[1].angle_cot == 1);
  }
}
