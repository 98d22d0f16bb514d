// The steps of Sec. 5.2 one at a time (src/pipeline/ private headers): each step's
// postconditions, checked directly on the state it leaves, not only on the final mesh.
#include <doctest/doctest.h>

#include "certmesh/domain/prepare.hpp"
#include "certmesh/envelope/corner.hpp"
#include "certmesh/envelope/overlap.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/pipeline/mesher.hpp"
#include "envelope_triangles.hpp"
#include "mesh_checks.hpp"
#include "mesh_params.hpp"
#include "step2_criteria.hpp"
#include "step2_loop.hpp"
#include "step3_linear_mesh.hpp"
#include "step4_warp.hpp"
#include "test_util.hpp"

#include <string>

using namespace certmesh;
using namespace certmesh::pipeline;

namespace {

CurveInput load(const std::string& name) {
  return io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/domains/" + name);
}

// Steps 1-2 postconditions: a complete, valid envelope set whose triangles are pairwise
// interior-disjoint and whose warps pass their certified checks.
void check_envelopes(const CurveNetwork& net, const EnvelopeSet& env, const MeshParams& p) {
  CHECK(env.is_valid(net, true) == "");
  CHECK(env.sides.is_valid(net) == "");
  const std::vector<EnvelopeTriangleView> tris = envelope_triangles(env);
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (std::size_t j = i + 1; j < tris.size(); ++j) CHECK_FALSE(envelope::interiors_overlap(tris[i].v, tris[j].v));
  CHECK(outer_angle_violations(tris, p).empty());  // 2b holds at the end
  for (const Piece& piece : env.pieces)
    for (const auto& e : piece.env)
      if (e) CHECK(envelope::check_warp(*e, p.quality, p.mu_g).ok);
  for (const CornerTriangle& c : env.corners) {
    CHECK(envelope::check_corner_warp(c.tri, p.quality, c.mips_limit).ok);
    // only corners sharper than phi may go without a limit; a limit is the corner's own
    // compensated one (Sec. 5.4.1), never the general mu_g when the domain angles are smaller
    if (!c.mips_limit) CHECK(c.sharp);
    if (c.mips_limit) CHECK(*c.mips_limit == envelope::corner_mips_limit(c.tri, p.options.mu, p.tan_inside));
  }
}

// Step 3 postconditions: a valid CDT whose region tags agree across every unconstrained
// edge, with some domain triangle.
void check_linear_mesh(const LinearMesh& m) {
  std::string why;
  CHECK(m.cdt.is_valid(&why));
  CAPTURE(why);
  std::size_t in_domain = 0;
  m.cdt.for_each_triangle([&](cdt::TriangleId t) {
    in_domain += m.cdt.region_tag(t) > 0;
    const auto nb = m.cdt.neighbours(t);
    for (int i = 0; i < 3; ++i)
      if (nb[i].valid() && !m.cdt.is_constrained(t, i)) CHECK(m.cdt.region_tag(nb[i]) == m.cdt.region_tag(t));
  });
  CHECK(in_domain > 0);
}

std::size_t domain_triangles(const LinearMesh& m) {
  std::size_t n = 0;
  m.cdt.for_each_triangle([&](cdt::TriangleId t) { n += m.cdt.region_tag(t) > 0; });
  return n;
}

}  // namespace

TEST_CASE("steps 1-4 one at a time: each leaves a valid state") {
  for (const char* f : {"disc4.json", "notched_disc.json", "network6.json", "corner10.json", "cusp_outside.json",
                        "open_curves.json"}) {
    CAPTURE(f);
    const CurveInput in = load(f);
    MeshOptions opt;
    const MeshParams params = derive_params(opt);
    const domain::PreparedDomain d = domain::prepare_domain(in, {});
    REQUIRE(d.is_valid() == "");
    CurveNetwork net = d.net;
    RunObserver obs;
    const EnvelopeSet env = construct_envelopes(net, d.sides, params, obs);
    CHECK(net.is_valid() == "");  // with its virtual bisectors
    CHECK(net.curves.size() == d.net.curves.size() + env.stats.virtual_curves);
    check_envelopes(net, env, params);
    ElementStats stats;
    LinearMeshOutcome outcome = constrained_linear_mesh(net, env, d.sides, d.box_mode, stats);
    REQUIRE(outcome.mesh.has_value());
    CHECK(outcome.face_mismatch.empty());
    check_linear_mesh(*outcome.mesh);
    refine_linear_mesh(*outcome.mesh, params, stats, obs);
    check_linear_mesh(*outcome.mesh);
    const Mesh mesh = warp_linear_mesh(*outcome.mesh, net, params, stats, obs);
    CHECK(mesh.is_valid() == "");
    CHECK(mesh.triangles.size() == domain_triangles(*outcome.mesh));
    CHECK(stats.corner_elements + stats.curve_elements + stats.free_elements == mesh.triangles.size());
    test::check_mesh(in, mesh, opt);
  }
}

TEST_CASE("step 3's face check: one-sided envelopes around a hidden hole are refused, not meshed wrong") {
  const CurveInput in = load("lens_hole.json");
  MeshOptions opt;
  opt.mu = 50;
  opt.rho = 0;
  const MeshParams params = derive_params(opt);
  const domain::PreparedDomain d = domain::prepare_domain(in, {});
  CurveNetwork net = d.net;
  RunObserver obs;
  const EnvelopeSet env = construct_envelopes(net, d.sides, params, obs);
  ElementStats stats;
  const LinearMeshOutcome outcome = constrained_linear_mesh(net, env, d.sides, d.box_mode, stats);
  CHECK_FALSE(outcome.mesh.has_value());
  CHECK(test::contains(outcome.face_mismatch, "do not separate the faces as the curves do"));
  // with both sides enveloped the same domain meshes
  CurveNetwork net2 = d.net;
  const EnvelopeSet both = construct_envelopes(net2, domain::both_sides_except_zero_sectors(d), params, obs);
  check_envelopes(net2, both, params);
  CHECK(constrained_linear_mesh(net2, both, d.sides, d.box_mode, stats).mesh.has_value());
}

TEST_CASE("a limit in step 2 leaves the envelope triangles of that moment in the observer") {
  MeshOptions opt;
  opt.max_bisections = 2;
  RunObserver obs;
  try {
    mesh_curves(load("notched_disc.json"), opt, obs);
    FAIL("no limit reached");
  } catch (const LimitError& e) {
    CHECK(e.limit() == "--max-bisections");
  }
  REQUIRE(obs.failure().has_value());
  CHECK(obs.failure()->step == "steps 1-2 (envelopes)");
  CHECK(!obs.failure()->triangles.empty());
  CHECK(obs.failure()->triangles.size() == obs.failure()->corner.size());
}

TEST_CASE("derive_params: every option the algorithm cannot honour is refused by name") {
  auto option_of = [](MeshOptions o) {
    try {
      derive_params(o);
    } catch (const InputError& e) {
      return e.site().item;
    }
    return std::string();
  };
  MeshOptions o;
  CHECK(option_of(o).empty());
  o.rho = 1;
  CHECK(option_of(o) == "--rho");
  o = {};
  o.mu = Rational(34, 10);
  CHECK(option_of(o) == "--mu");
  o = {};
  o.lambda = 2;
  CHECK(option_of(o) == "--lambda");
  o = {};
  o.tan_phi_linear = Rational(11, 20);
  CHECK(option_of(o) == "--tan-phi-linear");
  o = {};
  o.tan_phi_outer = Rational(3, 5);
  CHECK(option_of(o) == "--tan-phi-outer");
  // mu_g comes from the envelope angle alone: the linear-mesh angle binds only free
  // elements, whose MIPS is at most mu_phi(phi_l) < mu
  o = {};
  o.mu = 20;
  const Rational mu_g = derive_params(o).mu_g;
  o.tan_phi_linear = Rational(1, 4);
  const MeshParams p = derive_params(o);
  CHECK(p.tan_linear == Rational(1, 4));
  CHECK(p.mu_g == mu_g);
  // a linear-mesh angle whose worst triangle exceeds mu is refused, by name
  o.mu = 5;
  CHECK(option_of(o) == "--tan-phi-linear");
  // by default the smallest grid tan whose mu_phi stays below mu: one grid step less is refused
  o = {};
  o.mu = 5;
  const Rational t = derive_params(o).tan_linear;
  CHECK(envelope::mu_phi_upper(t) < 5);
  CHECK(t < kDefaultTanPhi);
  o.tan_phi_linear = t - power_of_two(-24);
  CHECK(option_of(o) == "--tan-phi-linear");
  o.tan_phi_linear = t;
  CHECK(derive_params(o).tan_linear == t);
}

TEST_CASE("2b with its cache: violations are found every pass, passing vertices are remembered and skipped") {
  const MeshParams params = derive_params(MeshOptions{});
  const Point2 v(0, 0);
  // two curve envelopes at v with a gap of about 5.7 degrees between them (below phi_outer)
  EnvelopeTriangleView a{{v, Point2(1, 0), Point2(1, Rational(1, 10))}, {true, true, false}, {false, false, false},
                         false, 0, 0, 0};
  EnvelopeTriangleView b{{v, Point2(1, Rational(2, 10)), Point2(0, 1)}, {true, true, false}, {false, false, false},
                         false, 1, 0, 0};
  std::vector<EnvelopeTriangleView> tris{a, b};
  OuterAngleCache cache;
  for (int pass = 0; pass < 2; ++pass) {
    CAPTURE(pass);
    const auto found = outer_angle_violations(tris, params, &cache);
    REQUIRE(found.size() == 1);
    CHECK(found[0] == std::pair<std::size_t, std::size_t>(0, 1));
    CHECK(cache.passed.count(v) == 0);  // a failing vertex is never remembered
  }
  // piece 1 bisected: a new triangle (piece 2) leaves a wide gap; v passes and is remembered
  tris[1] = {{v, Point2(1, 1), Point2(0, 1)}, {true, true, false}, {false, false, false}, false, 2, 0, 0};
  CHECK(outer_angle_violations(tris, params, &cache).empty());
  REQUIRE(cache.passed.count(v) == 1);
  CHECK(cache.passed.at(v).size() == 2);
  CHECK(outer_angle_violations(tris, params, &cache).empty());
  CHECK(outer_angle_violations(tris, params).empty());  // the same answer without the cache
}
