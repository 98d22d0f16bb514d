// End-to-end tests of `certmesh mesh` (pipeline/): every element certified, exact
// conformity to the input curves, exact area, determinism, input errors.
#include <doctest/doctest.h>

#include "certmesh/geom/angle_degrees.hpp"
#include "certmesh/pipeline/guarantees.hpp"
#include "certmesh/pipeline/min_angle.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/bezier/jacobian.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/bezier/weighted_curve.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/io/mesh_json.hpp"
#include "certmesh/io/svg_input.hpp"
#include "certmesh/domain/domain_sides.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/pipeline/mesher.hpp"
#include "certmesh/pipeline/uniform_refinement.hpp"
#include "certmesh/verify/verify_mesh.hpp"
#include "certmesh/quality/jacobian_subnet.hpp"
#include "certmesh/quality/rational_certificate.hpp"
#include "mesh_checks.hpp"
#include "test_util.hpp"

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>

using namespace certmesh;
using certmesh::test::check_mesh;
using certmesh::test::CheckReport;
using certmesh::test::contains;
using certmesh::test::loop_area;
using certmesh::test::range;
using certmesh::test::segment;
using certmesh::test::add_polygon;
using certmesh::test::input_error_of;
using certmesh::test::sample_barycentrics;

namespace {

std::string domain_file(const std::string& name) { return std::string(CERTMESH_TEST_DATA) + "/domains/" + name; }

CurveInput load(const std::string& name) { return io::read_curve_json(domain_file(name)); }

pipeline::MeshResult run(const std::string& file, pipeline::MeshOptions opt = {}) {
  return pipeline::mesh_curves(load(file), opt);
}

// Meshes at mu (rho 1/2) and checks the mesh: verify_mesh asks mu of every element not
// flagged sharp_corner and each of them claims mips_upper <= mu (check_mesh); the flags
// are the elements the summary counts as sharp.
pipeline::MeshResult mesh_outside_sharp_corners(const CurveInput& in, const Rational& mu) {
  pipeline::MeshOptions opt;
  opt.mu = mu;
  opt.rho = Rational(1, 2);
  pipeline::MeshResult r = pipeline::mesh_curves(in, opt);
  check_mesh(in, r.mesh, opt);
  std::size_t flagged = 0;
  for (const MeshElement& e : r.mesh.triangles) flagged += e.sharp_corner;
  CHECK(flagged == r.stats.elements.sharp_corner_elements);
  return r;
}

}  // namespace

TEST_CASE("disc of 4 cubic arcs: certified, conforming, exact area") {
  const CurveInput in = load("disc4.json");
  pipeline::MeshOptions opt;
  const auto r = pipeline::mesh_curves(in, opt);
  const CheckReport rep = check_mesh(in, r.mesh, opt);
  CHECK(rep.area == loop_area(in, range(0, 4)));
  CHECK(r.stats.box_mode == false);
  CHECK(r.mesh.order == 3);
  // envelopes on the inner side only; --box meshes the box around it, so both sides
  CHECK(rep.covered_sides == 4);
  CHECK(r.stats.exterior_sides == 4);
  CHECK_FALSE(r.stats.both_sides_fallback);
  opt.box = pipeline::BoxMode::Force;
  const auto boxed = pipeline::mesh_curves(in, opt);
  CHECK(check_mesh(in, boxed.mesh, opt).covered_sides == 8);
  CHECK(boxed.stats.exterior_sides == 0);
  CHECK(boxed.stats.curve_envelopes > r.stats.curve_envelopes);
}

TEST_CASE("output is byte-identical across runs") {
  std::ostringstream a, b;
  io::write_mesh_json(a, run("disc4.json").mesh);
  io::write_mesh_json(b, run("disc4.json").mesh);
  CHECK(a.str() == b.str());
}

TEST_CASE("notched disc with a hole: the README example") {
  const CurveInput in = load("notched_disc.json");
  pipeline::MeshOptions opt;
  const auto r = pipeline::mesh_curves(in, opt);
  const CheckReport rep = check_mesh(in, r.mesh, opt);
  const std::size_t outer = in.curves.size() - 4;
  CHECK(rep.area == loop_area(in, range(0, outer)) - loop_area(in, range(outer, in.curves.size())));
  CHECK(rep.covered_sides == in.curves.size());
  CHECK(r.stats.bounded_faces == 2);
}

TEST_CASE("C0 domains with corners of 1, 10, 30 and 90 degrees") {
  for (const char* f : {"corner90.json", "corner30.json", "corner10.json", "corner1.json"}) {
    CAPTURE(f);
    const CurveInput in = load(f);
    pipeline::MeshOptions opt;
    const auto r = pipeline::mesh_curves(in, opt);
    const CheckReport rep = check_mesh(in, r.mesh, opt);
    CHECK(rep.area == loop_area(in, range(0, 3)));
    CHECK(rep.covered_sides == 3);
  }
}

TEST_CASE("termination guard: mu below mu_phi is rejected") {
  pipeline::MeshOptions opt;
  opt.mu = Rational(34, 10);
  CHECK_THROWS_AS(run("disc4.json", opt), InputError);
}

TEST_CASE("Bézier Guarding examples: example1 (closed C0 domain) and example2 (open curves)") {
  const std::string dir = std::string(CERTMESH_TEST_DATA) + "/bezier-guarding/";
  {
    const CurveInput in = io::read_curve_json(dir + "example1.json");
    pipeline::MeshOptions opt;
    const auto r = pipeline::mesh_curves(in, opt);
    const CheckReport rep = check_mesh(in, r.mesh, opt);
    CHECK(rep.area == loop_area(in, range(0, in.curves.size())));
    CHECK(rep.covered_sides == in.curves.size());
  }
  {
    const CurveInput in = io::read_curve_json(dir + "example2.json");
    pipeline::MeshOptions opt;
    const auto r = pipeline::mesh_curves(in, opt);
    CHECK(r.stats.box_mode);
    CHECK(check_mesh(in, r.mesh, opt).covered_sides == 2 * in.curves.size());
  }
}

TEST_CASE("smooth C1 domain, mixed degrees 1 to 5, isolated open curves") {
  for (const char* f : {"smooth5.json", "degrees1to5.json"}) {
    CAPTURE(f);
    const CurveInput in = load(f);
    pipeline::MeshOptions opt;
    const auto r = pipeline::mesh_curves(in, opt);
    CHECK(r.mesh.order == (std::string(f) == "smooth5.json" ? 3 : 5));
    const CheckReport rep = check_mesh(in, r.mesh, opt);
    CHECK(rep.area == loop_area(in, range(0, in.curves.size())));
  }
  const CurveInput open = load("open_curves.json");
  pipeline::MeshOptions opt;
  const auto r = pipeline::mesh_curves(open, opt);
  CHECK(r.stats.box_mode);
  CHECK(check_mesh(open, r.mesh, opt).covered_sides == 2 * open.curves.size());
  opt.box = pipeline::BoxMode::Refuse;
  CHECK_THROWS_AS(pipeline::mesh_curves(open, opt), InputError);
}

TEST_CASE("curve network with joints of 3 to 6 curves: interface curves make regions") {
  const CurveInput in = load("network6.json");
  pipeline::MeshOptions opt;
  const auto r = pipeline::mesh_curves(in, opt);
  const CheckReport rep = check_mesh(in, r.mesh, opt);
  CHECK(rep.area == 4);  // the 2 x 2 square
  CHECK(rep.covered_sides == 6 + 2 * 6);  // the boundary from inside, the spokes from both sides
  std::set<int> regions;
  for (const MeshElement& e : r.mesh.triangles) regions.insert(e.region);
  CHECK(regions.size() == 6);  // six spokes cut the square into six faces
}

// A joint of 6 curves with sectors of 66.6, 13.6, 104.4, 30.4, 53.6 and 91.4 degrees under
// one corner radius: the straight corner triangles' chord angles were below phi where the
// curves' tangents are not, and the corners' elements were composed with the general mu_g
// (MIPS up to 6.35 at mu 5). Every element outside the 13.6° corner must meet mu.
TEST_CASE("regression: complex joint mixing sharp and non-sharp sectors keeps MIPS <= mu outside sharp corners") {
  const CurveInput in = io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/regressions/complex_joint_mips.json");
  const pipeline::MeshResult r = mesh_outside_sharp_corners(in, 5);
  CHECK(*r.stats.elements.max_mips_away_from_corners <= 5);
  CHECK(r.stats.elements.sharp_corner_elements > 0);  // the 13.6° corner: mu_phi(13.6°) = 7.2 > 5
  // at mu 10 the 13.6° corner is compensated too: mu_phi(13.6°) < 10 (Sec. 5.4.1)
  CHECK(mesh_outside_sharp_corners(in, 10).stats.elements.sharp_corner_elements == 0);
}

// Four circles through one point: a corner whose tangents meet at >= phi but whose chords
// met at 24.9 degrees at the first radius. Step 3's shells kept a 12.4 degree triangle
// there, below the corner's own angle that its warp limit compensates (MIPS 5.03 > mu 5,
// refused). The mesher now runs again with such corners shrunk until their chords meet at
// >= phi too; a mesh that needs no second run (the complex joint) is left as it was.
TEST_CASE("regression: a corner that is not sharp by its tangents is not left sharp by its chords") {
  const CurveInput in =
      io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/regressions/four_circles_chord_corner.json");
  const pipeline::MeshResult r = mesh_outside_sharp_corners(in, 5);
  CHECK(*r.stats.elements.max_mips_away_from_corners <= 5);
  CHECK(r.stats.chord_corner_retry);
  const CurveInput joint = io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/regressions/complex_joint_mips.json");
  CHECK_FALSE(mesh_outside_sharp_corners(joint, 5).stats.chord_corner_retry);
}

// --merge-envelopes (src/pipeline/step2_merge.hpp): on a network where later bisections
// make earlier ones unnecessary, pieces are merged back, the mesh has fewer curve envelopes
// and passes the oracle (every certificate, conformity, area); threads do not change it.
TEST_CASE("merging envelope pieces back: fewer curve pieces, every certificate kept") {
  const CurveInput in = io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/regressions/network_merge_back.json");
  pipeline::MeshOptions plain, merged, merged4;
  merged.merge_envelopes = merged4.merge_envelopes = true;
  merged4.threads = 4;
  const pipeline::MeshResult a = pipeline::mesh_curves(in, plain), b = pipeline::mesh_curves(in, merged);
  CHECK(a.stats.envelopes.merged_pieces == 0);
  REQUIRE(b.stats.envelopes.merged_pieces > 0);
  CHECK(b.stats.envelopes.bisections == a.stats.envelopes.bisections);  // the same step 2 before merging
  // each merge replaces two pieces by one: one curve envelope fewer per covered side
  CHECK(b.stats.curve_envelopes < a.stats.curve_envelopes);
  CHECK(b.stats.curve_envelopes >= a.stats.curve_envelopes - 2 * b.stats.envelopes.merged_pieces);
  CHECK(b.mesh.params.at("merge_envelopes") == "1");
  check_mesh(in, b.mesh, merged);
  const pipeline::MeshResult c = pipeline::mesh_curves(in, merged4);
  std::ostringstream jb, jc;
  io::write_mesh_json(jb, b.mesh);
  io::write_mesh_json(jc, c.mesh);
  CHECK(jb.str() == jc.str());
}

// The finished mesh's mu promise (pipeline/guarantees.hpp): a mesh of the regression input
// passes; an element outside sharp corners whose bound is above mu or missing is refused by
// name, one flagged sharp_corner is not.
TEST_CASE("require_mu_away_from_sharp_corners refuses exactly the non-exempt elements above mu") {
  const CurveInput in = io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/regressions/complex_joint_mips.json");
  Mesh mesh = mesh_outside_sharp_corners(in, 5).mesh;
  CHECK_NOTHROW(pipeline::require_mu_away_from_sharp_corners(mesh, Rational(5)));
  std::size_t k = 0;
  while (mesh.triangles[k].sharp_corner) ++k;
  mesh.triangles[k].mips_upper = Rational(51, 10);
  const std::string message = test::input_error_of([&] { pipeline::require_mu_away_from_sharp_corners(mesh, Rational(5)); });
  CHECK(message.find("element " + std::to_string(k) + " (") != std::string::npos);
  CHECK_NOTHROW(pipeline::require_mu_away_from_sharp_corners(mesh, Rational(6)));
  mesh.triangles[k].mips_upper.reset();
  CHECK_THROWS_AS(pipeline::require_mu_away_from_sharp_corners(mesh, Rational(6)), InputError);
  mesh.triangles[k].sharp_corner = true;
  CHECK_NOTHROW(pipeline::require_mu_away_from_sharp_corners(mesh, Rational(5)));
}

// Random complex joints: m = 3..6 cubic spokes from the origin, slightly bent, with random
// sector angles (some below phi = 28.59°, some above), closed by a polygon through their
// ends (whose corners at the spoke ends are (180° - sector) / 2, sharp for wide sectors). Every element not flagged sharp_corner must be certified MIPS <= mu (by its own
// mips_upper and by verify_mesh); with no sector sharper than phi nothing is flagged; at
// mu 10 sectors of 20° and more are within the compensation's reach (mu_phi(16°) = 6.3).
TEST_CASE("property: random complex joints keep MIPS <= mu outside sharp corners") {
  std::mt19937 gen(20261217);
  int exempt_runs = 0, compensated_runs = 0;  // the seeds reach both cases
  for (int trial = 0; trial < 6; ++trial) {
    CAPTURE(trial);
    const int m = 3 + trial % 4;
    std::vector<double> sector(static_cast<std::size_t>(m));
    bool any_sharp = false;  // by the spoke directions; bending turns each tangent by < 2.1°
    double smallest = 360;
    for (int tries = 0;; ++tries) {
      double sum = 0;
      for (double& a : sector) {
        a = std::uniform_real_distribution<double>(0, 1)(gen) < 0.4 ? std::uniform_real_distribution<double>(14, 25)(gen)
                                                                     : std::uniform_real_distribution<double>(35, 140)(gen);
        sum += a;
      }
      const double scale = 360 / sum;
      bool ok = true;
      any_sharp = false;
      smallest = 360;
      for (double& a : sector) {
        a *= scale;
        ok = ok && a >= 14 && a <= 150;
        // the joint's sector and the two corners (180 - a) / 2 of the closing polygon's
        // isosceles triangle at the spoke ends
        smallest = std::min({smallest, a, (180 - a) / 2});
        any_sharp = smallest < 33;
      }
      if (ok) break;
      REQUIRE(tries < 1000);
    }
    CurveInput in;
    std::vector<Point2> ends;
    double theta = std::uniform_real_distribution<double>(0, 360)(gen);
    auto grid = [](double x) { return Rational(static_cast<long long>(std::llround(x * 4096)), 4096); };
    for (int k = 0; k < m; ++k) {
      const double rad = theta * 3.14159265358979 / 180;
      const double ux = std::cos(rad), uy = std::sin(rad);
      const double bend = std::uniform_real_distribution<double>(-0.012, 0.012)(gen);
      const Point2 e(grid(ux), grid(uy));
      const Point2 c1(grid(ux / 3 - bend * uy), grid(uy / 3 + bend * ux));
      const Point2 c2(grid(2 * ux / 3 - bend * uy), grid(2 * uy / 3 + bend * ux));
      in.curves.push_back({static_cast<long long>(in.curves.size()), BezierCurve(std::vector<Point2>{Point2(0, 0), c1, c2, e}), 0});
      ends.push_back(e);
      theta += sector[static_cast<std::size_t>(k)];
    }
    for (int k = 0; k < m; ++k) {
      const Point2& a = ends[static_cast<std::size_t>(k)];
      const Point2& b = ends[static_cast<std::size_t>((k + 1) % m)];
      in.curves.push_back(segment(static_cast<long long>(in.curves.size()), a.x, a.y, b.x, b.y));
    }
    for (const Rational& mu : {Rational(5), Rational(10)}) {
      CAPTURE(to_decimal(mu, 3));
      const std::size_t exempt = mesh_outside_sharp_corners(in, mu).stats.elements.sharp_corner_elements;
      if (!any_sharp || (mu == 10 && smallest >= 20)) CHECK(exempt == 0);
      exempt_runs += exempt > 0;
      compensated_runs += any_sharp && exempt == 0;
    }
  }
  CHECK(exempt_runs > 0);
  CHECK(compensated_runs > 0);
}

TEST_CASE("quality parameters: mu in {4, 10, 50}, rho in {0, 0.7}, order up to 5") {
  const CurveInput in = load("disc4.json");
  for (const Rational& mu : {Rational(4), Rational(10), Rational(50)}) {
    CAPTURE(mu);
    pipeline::MeshOptions opt;
    opt.mu = mu;
    const auto r = pipeline::mesh_curves(in, opt);
    const CheckReport rep = check_mesh(in, r.mesh, opt);
    CHECK(rep.area == loop_area(in, range(0, 4)));
  }
  for (const Rational& rho : {Rational(0), Rational(7, 10)}) {
    CAPTURE(rho);
    pipeline::MeshOptions opt;
    opt.rho = rho;
    check_mesh(in, pipeline::mesh_curves(in, opt).mesh, opt);
  }
  for (int n : {4, 5}) {
    CAPTURE(n);
    pipeline::MeshOptions opt;
    opt.order = n;
    const auto r = pipeline::mesh_curves(in, opt);
    CHECK(r.mesh.order == n);
    const CheckReport rep = check_mesh(in, r.mesh, opt);
    CHECK(rep.area == loop_area(in, range(0, 4)));
  }
  pipeline::MeshOptions opt;
  opt.order = 2;  // below the input degree 3
  CHECK_THROWS_AS(pipeline::mesh_curves(in, opt), InputError);
}

namespace {

std::size_t regions_of(const Mesh& m) {
  std::set<int> r;
  for (const MeshElement& e : m.triangles) r.insert(e.region);
  return r.size();
}

}  // namespace

TEST_CASE("domain sides: holes, islands in holes, feature curves, stray curves, curved loops") {
  CurveInput in;
  in.source_name = "synthetic";
  add_polygon(in, {{0, 0}, {10, 0}, {10, 10}, {0, 10}});            // 0-3 outer, CCW
  add_polygon(in, {{5, 3}, {7, 5}, {5, 7}, {3, 5}});                // 4-7 hole, CCW
  add_polygon(in, {{9, 10}, {11, 10}, {10, 11}}, 2);                // 8-10 island in the hole, CCW
  in.curves.push_back(segment(11, 1, 1, 2, 1));                       // feature curve in the domain
  in.curves.push_back(segment(12, 20, 0, 21, 0));                     // stray curve outside
  // a curved hole (CW, two cubic halves) in the domain
  in.curves.push_back({13, BezierCurve(std::vector<Point2>{Point2(1, 7), Point2(1, 9), Point2(3, 9), Point2(3, 7)}), 0});
  in.curves.push_back({14, BezierCurve(std::vector<Point2>{Point2(3, 7), Point2(3, 5), Point2(1, 5), Point2(1, 7)}), 0});
  // the island starts at (9/2, 5), level with the hole's corner (7, 5): the first ray
  // from it runs through that joint and must be replaced
  const domain::CurveNetwork net = domain::build_network(in, 0);
  const domain::DomainSides ds = domain::classify_domain_sides(net, in, domain::loop_curves(in));
  REQUIRE(ds.side.size() == net.curves.size());
  using Sides = std::array<bool, 2>;
  auto sides_of_input = [&](std::size_t input) {
    std::set<Sides> out;
    for (std::size_t c = 0; c < net.curves.size(); ++c)
      if (net.curves[c].input_index == input) out.insert(ds.side[c]);
    REQUIRE(out.size() == 1);
    return *out.begin();
  };
  for (std::size_t c = 0; c < 4; ++c) CHECK(sides_of_input(c) == Sides{true, false});    // inside on the Left
  for (std::size_t c = 4; c < 8; ++c) CHECK(sides_of_input(c) == Sides{false, true});    // domain outside the hole
  for (std::size_t c = 8; c < 11; ++c) CHECK(sides_of_input(c) == Sides{true, false});   // the island inside
  CHECK(sides_of_input(11) == Sides{true, true});
  CHECK(sides_of_input(12) == Sides{false, false});
  for (std::size_t c = 13; c < 15; ++c) CHECK(sides_of_input(c) == Sides{true, false});  // CW hole: outside is Left
  CHECK(ds.bounded_faces == 4);
  CHECK(ds.exterior_sides == 4 + 4 + 3 + 2 + 2);
  CHECK(ds.unenclosed == 1);  // the stray segment

  // and the whole mesh. With --no-box the stray segment is refused, named (it would vanish);
  // without it, every kept side covered, exact area of the domain.
  pipeline::MeshOptions opt;
  opt.mu = 10;
  opt.box = pipeline::BoxMode::Refuse;
  const std::string stray = input_error_of([&] { pipeline::mesh_curves(in, opt); });
  CHECK(contains(stray, "curve 12 (curve_id 12) lies outside the domain"));
  CurveInput kept = in;
  kept.curves.erase(kept.curves.begin() + 12);
  const auto r = pipeline::mesh_curves(kept, opt);
  const CheckReport rep = check_mesh(kept, r.mesh, opt);
  CHECK_FALSE(r.stats.both_sides_fallback);
  CHECK(rep.covered_sides == 4 + 4 + 3 + 2 + 2);
  CHECK(rep.area == 100 - 8 + Rational(1, 4) - abs(loop_area(kept, {12, 13})));
}

TEST_CASE("a hole hidden between a bulging arc and its chord: the face check envelopes both sides") {
  const CurveInput in = load("lens_hole.json");
  pipeline::MeshOptions opt;
  opt.mu = 50;
  opt.rho = 0;
  const auto r = pipeline::mesh_curves(in, opt);
  CHECK(r.stats.both_sides_fallback);
  const CheckReport rep = check_mesh(in, r.mesh, opt);
  CHECK(rep.covered_sides == 8);
  CHECK(rep.area == loop_area(in, range(0, 4)) - loop_area(in, range(4, 8)));
  // the same with a disc kissing the top side from outside (a second domain, two zero angles
  // outside): the fallback leaves the two sides facing each zero sector without envelopes
  const CurveInput kissed = load("lens_cusp.json");
  const auto rk = pipeline::mesh_curves(kissed, opt);
  CHECK(rk.stats.both_sides_fallback);
  CHECK(rk.stats.zero_angles == 2);
  const CheckReport rep_k = check_mesh(kissed, rk.mesh, opt);
  CHECK(rep_k.area == rep.area + loop_area(kissed, range(kissed.curves.size() - 4, kissed.curves.size())));
  opt.mu = 5;  // here the arc is bisected for MIPS and one-sided envelopes suffice
  const auto r5 = pipeline::mesh_curves(in, opt);
  CHECK_FALSE(r5.stats.both_sides_fallback);
  CHECK(check_mesh(in, r5.mesh, opt).area == rep.area);
}

TEST_CASE("zero angles at joints: allowed outside the domain, refused inside it and in box mode") {
  const CurveInput out = load("cusp_outside.json");
  pipeline::MeshOptions opt;
  const auto r = pipeline::mesh_curves(out, opt);
  CHECK(r.stats.zero_angles == 1);
  const CheckReport rep = check_mesh(out, r.mesh, opt);
  CHECK(rep.covered_sides == out.curves.size());
  CHECK(rep.area == loop_area(out, range(0, out.curves.size())));

  const std::string in_msg = input_error_of([] { pipeline::mesh_curves(load("cusp_inside.json"), {}); });
  CHECK(contains(in_msg, "zero angle"));
  CHECK(contains(in_msg, "inside the domain"));
  CHECK(contains(in_msg, "curve_id 0"));
  CHECK(contains(in_msg, "curve_id 4"));
  opt.box = pipeline::BoxMode::Force;  // everything around the curves is domain
  CHECK(contains(input_error_of([&] { pipeline::mesh_curves(out, opt); }), "zero angle"));

  // a third curve at the cusp joint, leaving along -x to the left side: two regions, the
  // zero sector still outside
  CurveInput three = out;
  three.curves[2] = segment(2, -4, 4, -4, 0);
  three.curves.push_back(segment(5, -4, 0, -4, -4));
  three.curves.push_back(segment(6, 0, 0, -4, 0));
  pipeline::MeshOptions o3;
  const auto r3 = pipeline::mesh_curves(three, o3);
  CHECK(r3.stats.zero_angles == 1);
  const CheckReport rep3 = check_mesh(three, r3.mesh, o3);
  CHECK(rep3.area == rep.area);
  CHECK(rep3.covered_sides == 6 + 2);
  std::set<int> regions;
  for (const MeshElement& e : r3.mesh.triangles) regions.insert(e.region);
  CHECK(regions.size() == 2);
}

TEST_CASE("faces enclosed only by interface curves are regions, not holes") {
  // the square [0,4]^2 with both diagonals, x = 1 and y = 1/3: 11 faces, several touching
  // no side of the square; x = 1 and y = 1/3 end on the sides (T-contacts, split there):
  // feature curves, they make regions but no holes
  CurveInput in;
  in.source_name = "grid";
  add_polygon(in, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  in.curves.push_back(segment(4, 0, 0, 4, 4));
  in.curves.push_back(segment(5, 4, 0, 0, 4));
  in.curves.push_back(segment(6, 1, 0, 1, 4));
  in.curves.push_back(segment(7, 0, Rational(1, 3), 4, Rational(1, 3)));
  pipeline::MeshOptions opt;
  const auto r = pipeline::mesh_curves(in, opt);
  CHECK(r.stats.bounded_faces == 4);  // of the loop curves: the square and its diagonals
  const CheckReport rep = check_mesh(in, r.mesh, opt);
  CHECK(rep.area == 16);
  std::set<int> regions;
  for (const MeshElement& e : r.mesh.triangles) regions.insert(e.region);
  CHECK(regions.size() == 11);
  CHECK(rep.covered_sides == 4 + 2 * 4);  // the sides from inside, the interface curves from both
}

TEST_CASE("a single closed cubic with a 90 degree corner between strongly curved arcs") {
  // Algorithm 1 accepts the first q passing its angle tests at any radius; the corner warp
  // failed there at every radius until the search was confined to the failed corner piece
  for (const std::vector<Point2>& poles : {std::vector<Point2>{Point2(0, 0), Point2(3, 3), Point2(-3, 3), Point2(0, 0)},
                                           std::vector<Point2>{Point2(0, 0), Point2(3, 0), Point2(0, 3), Point2(0, 0)}}) {
    CurveInput in;
    in.source_name = "teardrop";
    in.curves.push_back({0, BezierCurve(poles), 0});
    pipeline::MeshOptions opt;
    const auto r = pipeline::mesh_curves(in, opt);
    CHECK(r.stats.corner_envelopes == 1);
    const CheckReport rep = check_mesh(in, r.mesh, opt);
    CHECK(rep.area == abs(x_dy_integral(in.curves[0].curve)));
    CHECK(rep.covered_sides == 1);
  }
}

TEST_CASE("separate angles (Fig. 26): outer and linear-mesh angles; the MIPS bound stays honest") {
  const CurveInput in = load("notched_disc.json");
  pipeline::MeshOptions opt;
  opt.tan_phi_linear = Rational(1, 4);  // about 14 degrees: mu_phi = 7.07 > 5
  CHECK(contains(input_error_of([&] { pipeline::mesh_curves(in, opt); }), "mu_phi"));
  opt.mu = 10;
  const auto coarse = pipeline::mesh_curves(in, opt);
  check_mesh(in, coarse.mesh, opt);  // every claimed bound re-checked, MIPS <= 10
  CHECK(*coarse.stats.elements.max_mips_away_from_corners <= 10);
  pipeline::MeshOptions outer;
  outer.tan_phi_outer = Rational(1, 4);
  check_mesh(in, pipeline::mesh_curves(in, outer).mesh, outer);
  outer.tan_phi_outer = Rational(10);  // above tan(phi): bisection cannot promise it
  CHECK(contains(input_error_of([&] { pipeline::mesh_curves(in, outer); }), "--tan-phi-outer"));
  pipeline::MeshOptions wide;
  wide.tan_phi = Rational(3, 5);  // envelopes at 31 degrees: Chew keeps 28.6 inside them
  check_mesh(in, pipeline::mesh_curves(in, wide).mesh, wide);
  wide.tan_phi_linear = Rational(3, 5);  // but is not known to terminate beyond it
  CHECK(contains(input_error_of([&] { pipeline::mesh_curves(in, wide); }), "109/200"));
  wide.tan_phi_linear = Rational(1, 2);
  check_mesh(in, pipeline::mesh_curves(in, wide).mesh, wide);
  // the default phi_l (the smallest that mu allows) against the paper's phi_l = phi: fewer
  // elements under the same certified bounds, the same envelopes
  for (const int mu : {5, 10, 50}) {
    CAPTURE(mu);
    pipeline::MeshOptions ours, paper;
    ours.mu = paper.mu = mu;
    paper.tan_phi_linear = kDefaultTanPhi;
    const auto a = pipeline::mesh_curves(in, ours), b = pipeline::mesh_curves(in, paper);
    check_mesh(in, a.mesh, ours);
    check_mesh(in, b.mesh, paper);
    CHECK(a.mesh.triangles.size() < b.mesh.triangles.size());
    CHECK(a.stats.curve_envelopes == b.stats.curve_envelopes);
    CHECK(*a.stats.elements.max_mips_away_from_corners <= mu);
  }
}

TEST_CASE("what is a hole: nesting of loops, not touching; feature curves never make one") {
  pipeline::MeshOptions opt;
  {  // a grid of crossing feature lines inside a square: 16 cells and the ring, no hole
    CurveInput in;
    in.source_name = "feature grid";
    add_polygon(in, {{0, 0}, {12, 0}, {12, 12}, {0, 12}});
    for (int i = 1; i <= 5; ++i) {
      in.curves.push_back(segment(static_cast<long long>(in.curves.size()), 2 * i, 1, 2 * i, 11));
      in.curves.push_back(segment(static_cast<long long>(in.curves.size()), 1, 2 * i, 11, 2 * i));
    }
    const auto r = pipeline::mesh_curves(in, opt);
    const CheckReport rep = check_mesh(in, r.mesh, opt);
    CHECK(rep.area == 144);
    CHECK(r.stats.curves_outside == 0);
    CHECK(regions_of(r.mesh) == 16 + 1);
  }
  {  // a diamond hole whose corner lies on the outer side (a T-contact, split): still a hole
    CurveInput in;
    in.source_name = "touching hole";
    add_polygon(in, {{0, 0}, {8, 0}, {8, 8}, {0, 8}});
    add_polygon(in, {{0, 4}, {2, 2}, {4, 4}, {2, 6}});
    const auto r = pipeline::mesh_curves(in, opt);
    CHECK(check_mesh(in, r.mesh, opt).area == 64 - 8);
    CHECK(regions_of(r.mesh) == 1);
  }
  {  // an island in a hole, touching the hole's boundary at a corner: domain again
    CurveInput in;
    in.source_name = "touching island";
    add_polygon(in, {{0, 0}, {12, 0}, {12, 12}, {0, 12}});
    add_polygon(in, {{2, 2}, {10, 2}, {10, 10}, {2, 10}});
    add_polygon(in, {{2, 2}, {6, 4}, {4, 6}});  // shares the hole's corner (2, 2)
    const auto r = pipeline::mesh_curves(in, opt);
    CHECK(check_mesh(in, r.mesh, opt).area == 144 - 64 + 6);
    CHECK(regions_of(r.mesh) == 2);
  }
  {  // a curve enclosed by no loop: the padded box is meshed (everything becomes domain)
    CurveInput in;
    in.source_name = "stray";
    add_polygon(in, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
    in.curves.push_back({4, BezierCurve(std::vector<Point2>{Point2(7, 0), Point2(8, 1), Point2(9, 0)}), 0});
    const auto r = pipeline::mesh_curves(in, opt);
    CHECK(r.stats.box_mode);
    CHECK(check_mesh(in, r.mesh, opt).covered_sides == 2 * in.curves.size());
  }
}

TEST_CASE("a curved curve ending inside a straight side: the side is split at that end point") {
  CurveInput in;
  in.source_name = "tail";
  add_polygon(in, {{0, 0}, {6, 0}, {6, 6}, {0, 6}});
  // from (3, 0), a point inside the bottom side, into the domain
  in.curves.push_back({4, BezierCurve(std::vector<Point2>{Point2(3, 0), Point2(Rational(7, 2), 2), Point2(3, 3)}), 0});
  pipeline::MeshOptions opt;
  const auto r = pipeline::mesh_curves(in, opt);
  CHECK(r.stats.split_points == 1);
  const CheckReport rep = check_mesh(in, r.mesh, opt);
  CHECK(rep.area == 36);
  CHECK(rep.covered_sides == 4 + 2);  // the sides from inside, the tail from both sides
}

TEST_CASE("inclusions and explicit holes: --all-faces and --hole") {
  CurveInput in;
  in.source_name = "inclusions";
  add_polygon(in, {{0, 0}, {8, 0}, {8, 8}, {0, 8}});
  add_polygon(in, {{2, 2}, {4, 2}, {4, 4}, {2, 4}});
  add_polygon(in, {{5, 5}, {7, 5}, {7, 7}, {5, 7}});
  pipeline::MeshOptions opt;
  const auto parity = pipeline::mesh_curves(in, opt);
  CHECK(check_mesh(in, parity.mesh, opt).area == 64 - 4 - 4);  // nesting: two holes
  opt.all_faces = true;  // FEM inclusions: every face a region
  const auto all = pipeline::mesh_curves(in, opt);
  const CheckReport rep = check_mesh(in, all.mesh, opt);
  CHECK(rep.area == 64);
  CHECK(regions_of(all.mesh) == 3);
  CHECK(rep.covered_sides == 4 + 8 + 8);
  opt.hole_points = {Point2(6, 6)};  // and one of them a hole after all
  const auto one = pipeline::mesh_curves(in, opt);
  CHECK(check_mesh(in, one.mesh, opt).area == 64 - 4);
  CHECK(regions_of(one.mesh) == 2);
  opt.hole_points = {Point2(2, 3)};
  CHECK(contains(input_error_of([&] { pipeline::mesh_curves(in, opt); }), "lies on curve 7"));
  opt.hole_points = {Point2(9, 9)};
  CHECK(contains(input_error_of([&] { pipeline::mesh_curves(in, opt); }), "outside every loop"));
  opt.hole_points.clear();
  opt.box = pipeline::BoxMode::Force;
  CHECK(contains(input_error_of([&] { pipeline::mesh_curves(in, opt); }), "--all-faces"));
}

TEST_CASE("adjacent polygons listing their common side twice: split, merged, both covered") {
  pipeline::MeshOptions opt;
  {  // the common side listed once per square, in opposite directions
    CurveInput in;
    in.source_name = "two squares";
    add_polygon(in, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
    add_polygon(in, {{4, 0}, {8, 0}, {8, 4}, {4, 4}});
    const auto r = pipeline::mesh_curves(in, opt);
    CHECK(r.stats.merged_duplicates == 1);
    const CheckReport rep = check_mesh(in, r.mesh, opt);  // every input curve covered
    CHECK(rep.area == 32);
    CHECK(regions_of(r.mesh) == 2);
    CHECK(rep.covered_sides == 6 + 2 * 2);  // outer sides from inside; both copies of the common one from both
  }
  {  // a small square against the middle of a side: that side is cut at (4, 1) and (4, 3)
    CurveInput in;
    in.source_name = "partial";
    add_polygon(in, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
    add_polygon(in, {{4, 1}, {6, 1}, {6, 3}, {4, 3}});
    const auto r = pipeline::mesh_curves(in, opt);
    CHECK(r.stats.split_points == 2);
    CHECK(r.stats.merged_duplicates == 1);
    const CheckReport rep = check_mesh(in, r.mesh, opt, true);  // x = 4 borders the small square in part
    CHECK(rep.area == 16 + 4);
    CHECK(regions_of(r.mesh) == 2);
  }
}

TEST_CASE("two layers 2^-22 apart along a stretch: the closed domain meshes, the padded box is refused by name") {
  CurveInput in;
  in.source_name = "layers";
  const Rational gap = power_of_two(-22);  // the drawing is 8 wide: below 8 * 2^-20
  add_polygon(in, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const std::vector<Point2> p = {{4 + gap, 1}, {8, 1}, {8, 3}, {4 + gap, 3}};
  for (std::size_t k = 0; k < 4; ++k)
    in.curves.push_back(segment(static_cast<long long>(4 + k), p[k].x, p[k].y, p[(k + 1) % 4].x, p[(k + 1) % 4].y));
  pipeline::MeshOptions opt;
  const auto closed = pipeline::mesh_curves(in, opt);  // the gap is exterior: no margin across it
  CHECK(check_mesh(in, closed.mesh, opt).area == 16 + 2 * (4 - gap));
  opt.box = pipeline::BoxMode::Force;
  const std::string msg = input_error_of([&] { pipeline::mesh_curves(in, opt); });
  CHECK(contains(msg, "curve 1 (curve_id 1) and curve "));  // the side x = 4 and a side of the other square
  CHECK(contains(msg, "come within about 2.3"));  // 2^-22 = 2.38e-7, bracketed from above
  CHECK(contains(msg, "e-7 of each other near (4, "));
}

TEST_CASE("coinciding input curves: one curve_edge each per (triangle, edge), and verify asks for exactly that") {
  CurveInput in;
  in.source_name = "two squares";
  add_polygon(in, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});  // curve 1 runs (4, 0) -> (4, 4)
  add_polygon(in, {{4, 0}, {8, 0}, {8, 4}, {4, 4}});  // curve 7 runs (4, 4) -> (4, 0)
  const Mesh mesh = pipeline::mesh_curves(in, pipeline::MeshOptions{}).mesh;
  std::map<std::pair<std::size_t, int>, std::vector<std::size_t>> per_edge;  // (triangle, edge) -> curves
  for (const CurveEdge& ce : mesh.curve_edges) per_edge[{ce.triangle, ce.edge}].push_back(ce.curve);
  std::size_t shared = 0;
  for (const auto& [edge, curves] : per_edge)
    if (curves.size() > 1) {
      CHECK(curves == std::vector<std::size_t>{1, 7});
      ++shared;
    }
  CHECK(shared >= 2);  // the common side has elements on both of its sides
  verify::VerifyOptions o;
  o.curves = &in;
  CHECK(verify::verify_mesh(mesh, o).pass());
  auto entry_of_curve_7 = std::find_if(mesh.curve_edges.begin(), mesh.curve_edges.end(),
                                       [](const CurveEdge& ce) { return ce.curve == 7; });
  REQUIRE(entry_of_curve_7 != mesh.curve_edges.end());
  {  // the same (triangle, edge) twice for curve 7: a duplicate
    Mesh m = mesh;
    m.curve_edges.push_back(*entry_of_curve_7);
    const auto r = verify::verify_mesh(m, o);
    CHECK(r.curves->duplicates == 1);
    CHECK_FALSE(r.pass());
  }
  {  // curve 7's entry left out where curve 1's is kept: the other side still covers curve 7,
     // so only the per-curve rule finds it
    Mesh m = mesh;
    m.curve_edges.erase(m.curve_edges.begin() + (entry_of_curve_7 - mesh.curve_edges.begin()));
    const auto r = verify::verify_mesh(m, o);
    CHECK(r.curves->missing_coincident == 1);
    CHECK(r.curves->duplicates == 0);
    CHECK_FALSE(r.pass());
  }
}

namespace {

// The largest squared corner-to-corner distance over the elements, exactly.
Rational widest_element_squared(const Mesh& m) {
  Rational widest = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const BezierTriangle b = m.element(t);
    for (int l = 0; l < 3; ++l)
      widest = std::max(widest, squared_distance(b.net[triangle_corner_index(m.order, l)],
                                                 b.net[triangle_corner_index(m.order, (l + 1) % 3)]));
  }
  return widest;
}

}  // namespace

TEST_CASE("size control: --max-edge bounds every element's corner distances exactly") {
  for (const char* f : {"disc4.json", "notched_disc.json", "network6.json"}) {
    CAPTURE(f);
    const CurveInput in = load(f);
    const Rational graded = widest_element_squared(pipeline::mesh_curves(in, {}).mesh);
    for (const Rational& h : {Rational(1), Rational(1, 2), Rational(1, 4)}) {
      CAPTURE(h);
      pipeline::MeshOptions opt;
      opt.max_edge = h;
      const auto r = pipeline::mesh_curves(in, opt);
      check_mesh(in, r.mesh, opt);
      verify::VerifyOptions vo;
      vo.max_edge = h;
      vo.check_claims = false;
      const auto rep = verify::verify_mesh(r.mesh, vo);
      CHECK(rep.size_failed == 0);
      CHECK(rep.pass());
      CHECK(widest_element_squared(r.mesh) <= h * h);
      CHECK(r.mesh.params.at("max_edge") == to_fraction_string(h));
    }
    // the graded default has elements wider than the finest bound: the option did the work
    CHECK(graded > Rational(1, 16));
  }
  pipeline::MeshOptions bad;
  bad.max_edge = Rational(0);
  CHECK(contains(input_error_of([&] { pipeline::mesh_curves(load("disc4.json"), bad); }), "--max-edge"));
}

TEST_CASE("size control: verify refutes a bound the mesh does not meet") {
  const auto r = pipeline::mesh_curves(load("disc4.json"), {});
  verify::VerifyOptions vo;
  vo.max_edge = Rational(1, 10);
  const auto rep = verify::verify_mesh(r.mesh, vo);
  CHECK(rep.size_failed > 0);
  CHECK_FALSE(rep.pass());
}

TEST_CASE("--refine: exact 1-to-4 splits keep the curves, the area and never weaken a certificate") {
  const CurveInput in = load("notched_disc.json");
  pipeline::MeshOptions opt;
  const auto r = pipeline::mesh_curves(in, opt);
  const Rational area = check_mesh(in, r.mesh, opt).area;
  Mesh previous = r.mesh;
  for (int k = 1; k <= 2; ++k) {
    CAPTURE(k);
    const Mesh refined = pipeline::refine_uniformly(previous, 1, opt.max_elements);
    REQUIRE(refined.triangles.size() == 4 * previous.triangles.size());
    CHECK(refined.curve_edges.size() == 2 * previous.curve_edges.size());
    const CheckReport rep = check_mesh(in, refined, opt);
    CHECK(rep.area == area);
    for (std::size_t t = 0; t < refined.triangles.size(); ++t) {
      const MeshElement& child = refined.triangles[t];
      const MeshElement& parent = previous.triangles[t / 4];
      CHECK(child.tag == parent.tag);
      CHECK(child.region == parent.region);
      REQUIRE(child.sj_lower.has_value());
      CHECK(*child.sj_lower >= *parent.sj_lower);
      if (parent.mips_upper) {
        REQUIRE(child.mips_upper.has_value());
        CHECK(*child.mips_upper <= *parent.mips_upper);
      }
    }
    previous = refined;
  }
  CHECK(pipeline::refine_uniformly(r.mesh, 2, opt.max_elements).triangles.size() == previous.triangles.size());
  CHECK_THROWS_AS(pipeline::refine_uniformly(r.mesh, 3, 4 * r.mesh.triangles.size()), LimitError);
}

TEST_CASE("fill rules: overlapping squares, a figure eight and a glyph with an overlapping stem, exact areas") {
  auto area_with = [](const CurveInput& in, std::optional<FillRule> rule) {
    pipeline::MeshOptions opt;
    opt.fill_rule = rule;
    const auto r = pipeline::mesh_curves(in, opt);
    return check_mesh(in, r.mesh, opt, true).area;
  };
  {  // two CCW squares [0,4]^2 and [2,6]^2: union 28, symmetric difference 24
    CurveInput in;
    in.source_name = "two squares";
    add_polygon(in, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
    add_polygon(in, {{2, 2}, {6, 2}, {6, 6}, {2, 6}});
    CHECK(area_with(in, FillRule::NonZero) == 28);
    CHECK(area_with(in, FillRule::EvenOdd) == 24);
    CHECK(area_with(in, std::nullopt) == 24);  // the nesting rule leaves the common part out
  }
  {  // a figure eight (a bow tie polygon crossing itself at (2, 2)): lobes of winding +1 and -1
    CurveInput in;
    in.source_name = "figure eight";
    add_polygon(in, {{0, 0}, {4, 4}, {4, 0}, {0, 4}});
    CHECK(area_with(in, FillRule::NonZero) == 8);
    CHECK(area_with(in, FillRule::EvenOdd) == 8);
  }
  {  // a glyph: a bowl and a stem, both CCW, overlapping in [2,3] x [0,6]: winding 2 there
    CurveInput in;
    in.source_name = "glyph";
    add_polygon(in, {{0, 0}, {3, 0}, {3, 6}, {0, 6}});  // stem: 18
    add_polygon(in, {{2, 1}, {8, 1}, {8, 5}, {2, 5}});  // bowl: 24, overlap 4
    CHECK(area_with(in, FillRule::NonZero) == 38);
    CHECK(area_with(in, FillRule::EvenOdd) == 34);
    // the same with the groups of a drawing: each contour its own path, nonzero
    in.groups = {{"stem", FillRule::NonZero, true}, {"bowl", FillRule::NonZero, true}};
    for (std::size_t c = 4; c < 8; ++c) in.curves[c].group = 1;
    CHECK(area_with(in, std::nullopt) == 38);
    in.groups[1].fill_rule = FillRule::EvenOdd;  // each group by its own rule: still a union
    CHECK(area_with(in, std::nullopt) == 38);
  }
  {  // a counter-clockwise square inside a clockwise one: nonzero winding 0 inside (a hole)
    CurveInput in;
    in.source_name = "counter";
    add_polygon(in, {{0, 0}, {8, 0}, {8, 8}, {0, 8}});
    add_polygon(in, {{2, 2}, {2, 6}, {6, 6}, {6, 2}});  // clockwise
    CHECK(area_with(in, FillRule::NonZero) == 64 - 16);
    in.curves.resize(4);
    add_polygon(in, {{2, 2}, {6, 2}, {6, 6}, {2, 6}});  // counter-clockwise: winding 2 inside
    CHECK(area_with(in, FillRule::NonZero) == 64);
    CHECK(area_with(in, FillRule::EvenOdd) == 64 - 16);
  }
}

TEST_CASE("fill rules need closed oriented contours; a stroke-only group is a feature curve") {
  CurveInput in;
  in.source_name = "network";
  add_polygon(in, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  in.curves.push_back(segment(4, 0, 0, 4, 4));  // a diagonal: a network, no oriented contour
  pipeline::MeshOptions opt;
  opt.fill_rule = FillRule::NonZero;
  CHECK(contains(input_error_of([&] { pipeline::mesh_curves(in, opt); }), "do not form closed oriented contours"));
  // as a stroke-only group the diagonal is a feature curve: two regions, the square's area
  in.groups = {{"square", FillRule::NonZero, true}, {"diagonal", FillRule::NonZero, false}};
  in.curves[4].group = 1;
  const auto r = pipeline::mesh_curves(in, pipeline::MeshOptions{});
  const CheckReport rep = check_mesh(in, r.mesh, pipeline::MeshOptions{});
  CHECK(rep.area == 16);
  CHECK(rep.regions == 2);
}

TEST_CASE("the nesting rule keeps every input curve in the domain: nested networks and curves in holes") {
  pipeline::MeshOptions opt;
  {  // a square with a network nested inside it: the inner square cut by a diagonal. Its two
     // triangles were holes at depth 2 with the diagonal outside on both sides (refused).
    CurveInput in;
    in.source_name = "nested network";
    add_polygon(in, {{0, 0}, {12, 0}, {12, 12}, {0, 12}});
    add_polygon(in, {{3, 3}, {9, 3}, {9, 9}, {3, 9}});
    in.curves.push_back(segment(8, 3, 3, 9, 9));
    const auto r = pipeline::mesh_curves(in, opt);
    CHECK(check_mesh(in, r.mesh, opt).area == 144);
    CHECK(r.stats.curves_outside == 0);
    CHECK(regions_of(r.mesh) == 3);
  }
  {  // a plain hole stays a hole; with a feature curve inside it, the hole face is domain
    CurveInput in;
    in.source_name = "hole";
    add_polygon(in, {{0, 0}, {12, 0}, {12, 12}, {0, 12}});
    add_polygon(in, {{3, 3}, {9, 3}, {9, 9}, {3, 9}});
    CHECK(check_mesh(in, pipeline::mesh_curves(in, opt).mesh, opt).area == 144 - 36);
    in.curves.push_back(segment(8, 4, 4, 5, 5));
    const auto r = pipeline::mesh_curves(in, opt);
    CHECK(check_mesh(in, r.mesh, opt).area == 144);
    opt.hole_points = {Point2(8, 4)};  // unless the user says it is a hole: then the curve is refused
    CHECK(contains(input_error_of([&] { pipeline::mesh_curves(in, opt); }), "lies outside the domain"));
  }
}

TEST_CASE("drawings mean what they draw: SVG fill rules, overlapping shapes, invisible frames") {
  auto meshed_area = [](const std::string& name, std::size_t skipped) {
    CAPTURE(name);
    const CurveInput in = io::read_svg(std::string(CERTMESH_TEST_DATA) + "/svg/" + name).curves;
    pipeline::MeshOptions opt;
    opt.mu = 10;
    const auto r = pipeline::mesh_curves(in, opt);
    CHECK(r.stats.skipped_curves == skipped);
    return check_mesh(in, r.mesh, opt, true).area;
  };
  CHECK(meshed_area("glyph.svg", 0) == 36 + 32);            // nonzero fills the overlap, evenodd not
  CHECK(meshed_area("overlapping_squares.svg", 0) == 175);  // two shapes: their union
  CHECK(meshed_area("frame_and_shape.svg", 1) == 1200);     // the spine outside the patch is left out
}

TEST_CASE("threads: 1 and 4 threads give byte-identical meshes, statistics and verify reports") {
  for (const char* name : {"disc4.json", "notched_disc.json", "network6.json", "corner1.json", "cusp_outside.json",
                           "degrees1to5.json", "../bezier-guarding/example1.json"}) {
    CAPTURE(name);
    const CurveInput in = load(name);
    pipeline::MeshOptions one, four;
    four.threads = 4;
    const pipeline::MeshResult a = pipeline::mesh_curves(in, one), b = pipeline::mesh_curves(in, four);
    std::ostringstream ja, jb;
    io::write_mesh_json(ja, a.mesh);
    io::write_mesh_json(jb, b.mesh);
    CHECK(ja.str() == jb.str());
    const auto &ea = a.stats.elements, &eb = b.stats.elements;
    CHECK(a.stats.envelopes.bisections == b.stats.envelopes.bisections);
    CHECK(a.stats.envelopes.fail_overlap == b.stats.envelopes.fail_overlap);
    CHECK(a.stats.envelopes.fail_mips + a.stats.envelopes.fail_sj == b.stats.envelopes.fail_mips + b.stats.envelopes.fail_sj);
    CHECK(ea.curve_elements == eb.curve_elements);
    CHECK(ea.sharp_corner_elements == eb.sharp_corner_elements);
    CHECK(ea.max_mips_sharp_corners == eb.max_mips_sharp_corners);
    verify::VerifyOptions v1, v4;
    v1.rho = v4.rho = Rational(1, 2);
    v1.curves = v4.curves = &in;
    v4.threads = 4;
    const verify::VerifyReport r1 = verify::verify_mesh(a.mesh, v1), r4 = verify::verify_mesh(a.mesh, v4);
    CHECK(r1.pass());
    CHECK(r4.pass());
    CHECK(r1.area == r4.area);
    CHECK(r1.claims_verified == r4.claims_verified);
    CHECK(r1.all.min_sj == r4.all.min_sj);
    CHECK(r1.all.max_mips == r4.all.max_mips);
    REQUIRE(r1.elements.size() == r4.elements.size());
    bool same = true;
    for (std::size_t t = 0; t < r1.elements.size(); ++t)
      same = same && r1.elements[t].cert.sj_lower == r4.elements[t].cert.sj_lower &&
             r1.elements[t].cert.mips_upper == r4.elements[t].cert.mips_upper;
    CHECK(same);
  }
}

TEST_CASE("threads: a limit hit inside step 4's workers stops the run with the sequential run's error") {
  // --max-bits between the linear mesh's coordinates and the warped control points: the
  // first element (by index) with too wide a control point names itself, on any thread count
  const CurveInput in = load("notched_disc.json");
  const pipeline::MeshResult ok = pipeline::mesh_curves(in, {});
  std::size_t control_bits = 0;
  for (const Point2& q : ok.mesh.points) control_bits = std::max({control_bits, bit_length(q.x), bit_length(q.y)});
  REQUIRE(ok.stats.elements.max_bits < control_bits);
  pipeline::MeshOptions one;
  one.max_bits = ok.stats.elements.max_bits;
  std::string messages[2];
  for (const unsigned threads : {1u, 4u}) {
    pipeline::MeshOptions opt = one;
    opt.threads = threads;
    try {
      pipeline::mesh_curves(in, opt);
      FAIL("no limit reached");
    } catch (const LimitError& e) {
      CHECK(e.limit() == "--max-bits");
      messages[threads == 4] = e.what();
    }
  }
  CHECK(contains(messages[0], "control points of step 4 (element "));
  CHECK(messages[0] == messages[1]);
}

TEST_CASE("--min-angle: met on the examples, refused before work where the bounds cannot") {
  // Without it every element still carries its exact smallest angle, re-proven by verify.
  const auto plain = run("notched_disc.json");
  const pipeline::SmallestAngle before = pipeline::smallest_angle_away_from_sharp(plain.mesh);
  REQUIRE(before.cot.has_value());
  CHECK_FALSE(before.unknown);
  for (const char* file : {"notched_disc.json", "corner30.json", "network6.json", "corner10.json"}) {
    CAPTURE(file);
    pipeline::MeshOptions opt;
    opt.min_angle_degrees = Rational(25);
    const auto r = run(file, opt);
    check_mesh(load(file), r.mesh, opt);
    CHECK(r.mesh.params.at("min_angle") == "25");
    std::size_t checked = 0;
    for (const MeshElement& e : r.mesh.triangles) {
      if (e.sharp_corner) continue;
      REQUIRE(e.angle_lower.has_value());
      CHECK(cot_angle_at_least(*e.angle_lower, Rational(25)));
      ++checked;
    }
    CHECK(checked > 0);
    verify::VerifyOptions vo;
    const verify::VerifyReport v = verify::verify_mesh(r.mesh, vo);
    CHECK(v.pass());
    for (std::size_t t = 0; t < r.mesh.triangles.size(); ++t) CHECK(v.elements[t].angle_cot == r.mesh.triangles[t].angle_lower);
  }
  // Refused by the options alone (the domain is never read).
  const auto refused = [](const Rational& deg, std::optional<Rational> tan_linear = std::nullopt) {
    pipeline::MeshOptions opt;
    opt.min_angle_degrees = deg;
    opt.tan_phi_linear = tan_linear;
    opt.mu = Rational(50);  // so that mu allows tan_linear 1/10 (mu_phi 17.4)
    return input_error_of([&] { pipeline::mesh_curves(CurveInput{}, opt); });
  };
  CHECK(contains(refused(Rational(286, 10)), "is not below phi"));
  CHECK(contains(refused(Rational(0)), "must be in (0, 90)"));
  CHECK(contains(refused(Rational(20), Rational(1, 10)), "--tan-phi-linear 1/10 allows smaller ones"));
  // A 10-degree input corner compensated for mu 50 (not sharp) cannot give 15 degrees.
  pipeline::MeshOptions loose;
  loose.mu = Rational(50);
  loose.min_angle_degrees = Rational(15);
  // ... and step 1 says so, naming the corner, before the envelopes of step 2 are built
  const std::string why = input_error_of([&] { run("corner10.json", loose); });
  CHECK(contains(why, "--min-angle 15 cannot be met: the corner at the joint"));
  CHECK(contains(why, "not exempt"));
  // The complex joint's 13.6-degree sector: exempt at mu 5 (sharp, mu_phi(13.6) > 5), so 15
  // degrees hold elsewhere, with each non-exempt corner warp held to the angle's mu_g;
  // compensated at mu 10, so 15 degrees are refused at that corner.
  const CurveInput joint = io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/regressions/complex_joint_mips.json");
  pipeline::MeshOptions at15;
  at15.min_angle_degrees = Rational(15);
  const pipeline::MeshResult j15 = pipeline::mesh_curves(joint, at15);
  check_mesh(joint, j15.mesh, at15);
  for (const MeshElement& e : j15.mesh.triangles)
    if (!e.sharp_corner) CHECK(cot_angle_at_least(*e.angle_lower, Rational(15)));
  at15.mu = Rational(10);
  CHECK(contains(input_error_of([&] { pipeline::mesh_curves(joint, at15); }), "(13.63 degrees)"));
}

// --- domains bounded by exact circles (rational quadratic arcs, README "Rational curves")

namespace {

// Centre and squared radius of a circular arc (p, corner, q) with weights (1, 1, 2) (or
// reversed), as the test domains of test/data/rational/ have them: the centre is p + q - corner.
struct Circle {
  Point2 centre;
  Rational r2;
};
Circle circle_of(const InputCurve& c) {
  const Point2 centre = c.curve.poles[0] + c.curve.poles[2] - c.curve.poles[1];
  return {centre, squared_length(c.curve.poles[0] - centre)};
}

// Certified bounds of an element's area, the integral of det J = D / w^3 over the reference
// triangle (area 1/2), for a valid element (D > 0): on each sub-net of (D, w^3) at `depth`
// levels the integral of D is exact (the mean of its Bernstein coefficients times the
// sub-triangle's area) and w^3 lies between its smallest and largest coefficient. A
// polynomial element's area is exact (signed_area).
struct Bounds {
  Rational lo, hi;
};
Bounds element_area(const RationalBezierTriangle& e, int depth) {
  bool polynomial = true;
  for (const Rational& w : e.weights.net) polynomial = polynomial && w == 1;
  if (polynomial) {
    const Rational a = signed_area(e.poles);
    return {a, a};
  }
  const IntegerJacobianNets nets = rational_det_over_cube_nets(rational_jacobian_factors(e));
  Bounds b{0, 0};
  std::vector<JacobianSubnet> level{root_subnet(nets, true)};
  for (int d = 0; d < depth; ++d) {
    std::vector<JacobianSubnet> next;
    for (const JacobianSubnet& s : level)
      for (JacobianSubnet& c : split_subnet(s)) next.push_back(std::move(c));
    level = std::move(next);
  }
  const Rational leaf_area = Rational(1, 2) / Rational(Integer(1) << (2 * depth));
  for (const JacobianSubnet& s : level) {
    Integer sum = 0;  // D's coefficients (q slot), w^3's (det slot), on one scale
    for (const Integer& v : s.q.net) sum += v;
    const auto [lo, hi] = min_max_index(s.det.net);
    REQUIRE(s.det.net[lo] > 0);
    const Rational integral_d_scaled = leaf_area * Rational(sum, static_cast<long>(s.q.net.size()));
    b.lo += integral_d_scaled / Rational(s.det.net[hi]);
    b.hi += integral_d_scaled / Rational(s.det.net[lo]);
  }
  return b;
}

CurveInput rational_input(const std::string& file) {
  return io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/rational/" + file);
}

// The options of the rational tests: mu 5, rho 1/2, the given order.
pipeline::MeshOptions rational_options(int order) {
  pipeline::MeshOptions opt;
  opt.mu = 5;
  opt.rho = Rational(1, 2);
  opt.order = order;
  return opt;
}

}  // namespace

TEST_CASE("rational circles: the elements' det J integrals and the boundary's x dy integral enclose 3 pi / 4") {
  // The annulus 1/2 <= r <= 1: no rational area to compare with, so both sides of Green's
  // identity (sum over elements of the integral of det J = the boundary integral of x dy)
  // are certified enclosures, each tight enough that one missing or doubled element would
  // leave the interval 333/106 < pi < 355/113: widths below 1/300 of the area and below the
  // smallest element (measured: elements [2.35461, 2.35788] at 3 subdivision levels, boundary
  // [2.35416, 2.35823] at 2^11 pieces per arc; 3 pi / 4 = 2.35619).
  // Order 2 has projective free elements beside the moved vertices (step 4): they count too.
  const CurveInput in = rational_input("annulus.json");
  for (const int order : {2, 3}) {
    CAPTURE(order);
    const Mesh m = pipeline::mesh_curves(in, rational_options(order)).mesh;
    Bounds elements{0, 0};
    Rational smallest_element;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const Bounds a = element_area(m.rational_element(t), 3);
      REQUIRE(a.lo > 0);
      REQUIRE(a.lo <= a.hi);
      elements.lo += a.lo;
      elements.hi += a.hi;
      if (t == 0 || a.lo < smallest_element) smallest_element = a.lo;
    }
    // the outer circle (curves 0-3) and the inner one (4-7) both run counter-clockwise
    Bounds boundary{0, 0};
    for (std::size_t c = 0; c < in.curves.size(); ++c) {
      const XdyBounds x = x_dy_bounds(in.curves[c].curve, in.curves[c].weights, 11);
      if (c < 4) {
        boundary.lo += x.lo;
        boundary.hi += x.hi;
      } else {
        boundary.lo -= x.hi;
        boundary.hi -= x.lo;
      }
    }
    const Rational pi_lo(333, 106), pi_hi(355, 113), three_quarters(3, 4);
    for (const Bounds& b : {elements, boundary}) {
      CAPTURE(to_decimal(b.lo, 8));
      CAPTURE(to_decimal(b.hi, 8));
      CHECK(b.lo <= three_quarters * pi_hi);
      CHECK(b.hi >= three_quarters * pi_lo);
      CHECK(b.hi - b.lo <= three_quarters * pi_hi / 300);
    }
    CHECK(elements.hi - elements.lo < smallest_element);
    CHECK(std::max(elements.lo, boundary.lo) <= std::min(elements.hi, boundary.hi));
  }
}

TEST_CASE("rational circles: exact curve edges, certified rational elements, conforming") {
  struct Case {
    const char* file;
    int order;
  };
  // Order 2 is the conics' own degree: pieces with end weights near 1, projective free
  // elements where a warp moves a vertex (step 4).
  for (const Case& k : {Case{"quarter_disc.json", 3}, Case{"unit_disc.json", 3}, Case{"unit_disc.json", 4},
                        Case{"annulus.json", 3}, Case{"plate_3_holes.json", 3}, Case{"rounded_rectangle.json", 4},
                        Case{"quarter_disc.json", 2}, Case{"unit_disc.json", 2}, Case{"annulus.json", 2},
                        Case{"plate_3_holes.json", 2}, Case{"rounded_rectangle.json", 2}}) {
    CAPTURE(k.file);
    CAPTURE(k.order);
    const CurveInput in = rational_input(k.file);
    const pipeline::MeshOptions opt = rational_options(k.order);
    const pipeline::MeshResult r = pipeline::mesh_curves(in, opt);
    const Mesh& m = r.mesh;
    REQUIRE(m.is_valid() == "");
    CHECK(m.order == k.order);
    REQUIRE(m.is_rational());
    // every point of every element edge on a circle lies on it exactly (samples at rational t)
    std::size_t on_circles = 0;
    for (const CurveEdge& ce : m.curve_edges) {
      const InputCurve& ic = in.curves[ce.curve];
      if (!ic.is_rational()) continue;
      const Circle circle = circle_of(ic);
      const RationalBezierCurve edge = edge_curve(m.rational_element(ce.triangle), ce.edge);
      for (int s = 0; s <= 6; ++s) {
        const Point2 p = evaluate(edge, Rational(s, 6));
        CHECK(squared_length(p - circle.centre) == circle.r2);
      }
      ++on_circles;
    }
    CHECK(on_circles > 0);
    // elements off the envelopes stay polynomial (order 2: or projective, straight with the
    // weights of their corners); rational ones are certified as such
    std::size_t rational_elements = 0, projective_free = 0;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const RationalBezierTriangle e = m.rational_element(t);
      bool rational = false;
      for (const Rational& w : e.weights.net) rational = rational || w != 1;
      if (!rational) continue;
      ++rational_elements;
      CHECK(validity(e).answer == Certainty::Holds);
      if (m.triangles[t].tag != ElementTag::Free) continue;
      REQUIRE(k.order == 2);
      std::array<Point2, 3> corners;
      std::array<Rational, 3> weights;
      for (int l = 0; l < 3; ++l) {
        const std::size_t g = triangle_corner_index(e.degree(), l);
        corners[l] = e.poles.net[g];
        weights[l] = e.weights.net[g];
        // points on curves: within 1/16 of 1 (bezier/weighted_curve.hpp point weights)
        CHECK(weights[l] >= Rational(15, 16));
        CHECK(weights[l] <= Rational(17, 16));
      }
      const RationalBezierTriangle straight = projective_triangle(corners, weights, e.degree());
      CHECK(straight.poles.net == e.poles.net);
      CHECK(straight.weights.net == e.weights.net);
      ++projective_free;
    }
    CHECK(rational_elements > 0);
    if (k.order == 2) CHECK(projective_free > 0);
    // the oracle: claims re-proven, rho and mu, shared edges, curve conformity and cover
    check_mesh(in, m, opt);
  }
}

TEST_CASE("rational circles: order = degree refused where joint weights cannot agree, polynomial output unchanged") {
  // A quarter of the unit circle (end ratio 2) closed by an arc of the circle about (2, 2)
  // through the same ends (ratio 10/9): 20 is no square, so one joint cannot take one weight.
  const CurveInput crescent = rational_input("crescent.json");
  CHECK(contains(input_error_of([&] { pipeline::mesh_curves(crescent, rational_options(2)); }),
                 "cannot share one weight at the joint (0, 1) at order 2"));
  CHECK(contains(input_error_of([&] { pipeline::mesh_curves(crescent, rational_options(2)); }), "--order 3 meshes it"));
  check_mesh(crescent, pipeline::mesh_curves(crescent, rational_options(3)).mesh, rational_options(3));
  // a polynomial mesh keeps point_weights empty (version 1 output, golden bytes)
  CHECK(run("disc4.json").mesh.point_weights.empty());
}

TEST_CASE("rational circles: the balanced unit disc needs no more envelopes than its cubic approximation") {
  // Quarter circles (1, 1, 2) bisected at the parameter midpoint split the arc 53 : 37
  // degrees; balanced (domain/network.hpp) they split at about 45 : 45, as the cubic arcs do.
  const pipeline::MeshOptions opt = rational_options(3);
  const pipeline::MeshResult exact = pipeline::mesh_curves(rational_input("unit_disc.json"), opt);
  const pipeline::MeshResult cubic = run("disc4.json", opt);
  CHECK(exact.stats.curve_envelopes <= cubic.stats.curve_envelopes);
  CHECK(exact.mesh.triangles.size() <= cubic.mesh.triangles.size());
}

TEST_CASE("--refine of a rational mesh: children of the homogeneous nets, still exact circles, verified") {
  const CurveInput in = rational_input("plate_3_holes.json");
  const pipeline::MeshOptions opt = rational_options(3);
  const Mesh parent = pipeline::mesh_curves(in, opt).mesh;
  REQUIRE(parent.is_rational());
  CHECK_THROWS_AS(pipeline::refine_uniformly(parent, 1, opt.max_elements), InputError);  // needs the curves
  const Mesh refined = pipeline::refine_uniformly(parent, 1, opt.max_elements, 10, &in);
  REQUIRE(refined.is_valid() == "");
  REQUIRE(refined.triangles.size() == 4 * parent.triangles.size());
  CHECK(refined.curve_edges.size() == 2 * parent.curve_edges.size());
  // each child is its parent's map restricted: equal at the child's corners' images, and
  // the sub-triangle numbering is midpoint_split's
  const std::array<Bary, 3> whole{bary_corner(0), bary_corner(1), bary_corner(2)};
  for (std::size_t t = 0; t < refined.triangles.size(); ++t) {
    const RationalBezierTriangle p = parent.rational_element(t / 4), c = refined.rational_element(t);
    const std::array<Bary, 3> corners = midpoint_child_corners(whole, static_cast<int>(t % 4));
    for (const Bary& u : sample_barycentrics(2)) {
      const Bary in_parent{u[0] * corners[0][0] + u[1] * corners[1][0] + u[2] * corners[2][0],
                           u[0] * corners[0][1] + u[1] * corners[1][1] + u[2] * corners[2][1],
                           u[0] * corners[0][2] + u[1] * corners[1][2] + u[2] * corners[2][2]};
      CHECK(evaluate(c, u) == evaluate(p, in_parent));
    }
    CHECK(refined.triangles[t].sj_lower >= parent.triangles[t / 4].sj_lower);
  }
  const BezierTriangle poly = parent.element(0);
  const std::array<BezierTriangle, 4> split = midpoint_split(poly);
  for (int k = 0; k < 4; ++k)
    CHECK(subtriangle(with_unit_weights(poly), midpoint_child_corners(whole, k)).poles.net ==
          split[static_cast<std::size_t>(k)].net);
  CHECK(check_mesh(in, refined, opt).curve_edges == refined.curve_edges.size());
}
