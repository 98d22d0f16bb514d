// Tests of `mesh --coarsen` (src/pipeline/step3_coarsen.hpp): the coarsened mesh passes the
// independent oracle (verify_mesh) with every certificate, the curve edges and every warped
// element are exactly those of the plain mesh, the count drops, --max-edge still holds, and
// the output is deterministic (runs, thread counts).
#include <doctest/doctest.h>

#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/io/mesh_json.hpp"
#include "certmesh/pipeline/mesher.hpp"
#include "certmesh/verify/verify_mesh.hpp"
#include "mesh_checks.hpp"
#include "test_util.hpp"

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

using namespace certmesh;
using certmesh::test::check_mesh;
using certmesh::test::mesh_json_text;

namespace {

CurveInput load(const std::string& name) {
  return io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/" + name);
}

const std::vector<std::string> kInputs = {"domains/disc4.json",       "domains/notched_disc.json",
                                          "domains/network6.json",    "domains/corner1.json",
                                          "domains/degrees1to5.json", "bezier-guarding/example1.json",
                                          "bezier-guarding/example2.json"};

pipeline::MeshOptions options(const Rational& mu, const Rational& rho, bool coarsen) {
  pipeline::MeshOptions o;
  o.mu = mu;
  o.rho = rho;
  o.coarsen = coarsen;
  return o;
}

// Every curve edge as (input curve, t0, t1, its control points), exact.
std::set<std::tuple<std::size_t, Rational, Rational, std::vector<Point2>>> curve_edge_nodes(const Mesh& m) {
  std::set<std::tuple<std::size_t, Rational, Rational, std::vector<Point2>>> out;
  for (const CurveEdge& c : m.curve_edges) out.insert({c.curve, c.t0, c.t1, edge_net(m.element(c.triangle), c.edge)});
  return out;
}

// The control nets of the elements step 4 warps (curve and corner elements), exact.
std::multiset<std::vector<Point2>> warped_nets(const Mesh& m) {
  std::multiset<std::vector<Point2>> out;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    if (m.triangles[t].tag != ElementTag::Free) out.insert(m.element(t).net);
  return out;
}

}  // namespace

TEST_CASE("coarsening keeps every certificate, the curve edges and every warped element exactly") {
  std::size_t removed_total = 0;
  for (const std::string& name : kInputs)
    for (const auto& [mu, rho] : {std::pair{Rational(5), Rational(1, 2)}, std::pair{Rational(10), Rational(0)}}) {
      CAPTURE(name);
      CAPTURE(mu);
      const CurveInput in = load(name);
      const pipeline::MeshResult plain = pipeline::mesh_curves(in, options(mu, rho, false));
      const pipeline::MeshOptions opt = options(mu, rho, true);
      const pipeline::MeshResult coarse = pipeline::mesh_curves(in, opt);
      const test::CheckReport rep = check_mesh(in, coarse.mesh, opt);
      // the area is the domain's: nothing left uncovered or covered twice
      CHECK(rep.area == check_mesh(in, plain.mesh, options(mu, rho, false)).area);
      CHECK(curve_edge_nodes(coarse.mesh) == curve_edge_nodes(plain.mesh));
      CHECK(warped_nets(coarse.mesh) == warped_nets(plain.mesh));
      // each removed vertex takes exactly two triangles with it (a k-gon gets k - 2)
      CHECK(coarse.mesh.triangles.size() + 2 * coarse.stats.elements.coarsened_vertices == plain.mesh.triangles.size());
      CHECK(coarse.stats.elements.free_elements + 2 * coarse.stats.elements.coarsened_vertices ==
            plain.stats.elements.free_elements);
      CHECK(coarse.mesh.params.at("coarsen") == "1");
      removed_total += coarse.stats.elements.coarsened_vertices;
    }
  CHECK(removed_total > 0);
}

TEST_CASE("coarsening: strictly fewer elements on Bezier Guarding's example1 at mu 5, rho 1/2") {
  const CurveInput in = load("bezier-guarding/example1.json");
  const std::size_t plain = pipeline::mesh_curves(in, options(5, Rational(1, 2), false)).mesh.triangles.size();
  const pipeline::MeshResult coarse = pipeline::mesh_curves(in, options(5, Rational(1, 2), true));
  CHECK(coarse.mesh.triangles.size() < plain);
  CHECK(coarse.stats.elements.coarsened_vertices > 0);
}

TEST_CASE("coarsening: --max-edge still holds on every element") {
  for (const char* name : {"domains/disc4.json", "domains/notched_disc.json"}) {
    const CurveInput in = load(name);
    for (const Rational& h : {Rational(1, 2), Rational(1, 4)}) {
      CAPTURE(name);
      CAPTURE(h);
      pipeline::MeshOptions opt = options(5, Rational(1, 2), true);
      opt.max_edge = h;
      const pipeline::MeshResult r = pipeline::mesh_curves(in, opt);
      check_mesh(in, r.mesh, opt);
      verify::VerifyOptions vo;
      vo.max_edge = h;
      vo.check_claims = false;
      const verify::VerifyReport rep = verify::verify_mesh(r.mesh, vo);
      CHECK(rep.size_failed == 0);
      CHECK(rep.pass());
      // without the bound coarsening makes some edge longer than h: the bound did the work
      pipeline::MeshOptions free_size = opt;
      free_size.max_edge.reset();
      verify::VerifyOptions vf = vo;
      CHECK(verify::verify_mesh(pipeline::mesh_curves(in, free_size).mesh, vf).size_failed > 0);
    }
  }
}

TEST_CASE("coarsening is deterministic: byte-identical across runs and thread counts") {
  for (const char* name : {"domains/network6.json", "bezier-guarding/example1.json"}) {
    CAPTURE(name);
    const CurveInput in = load(name);
    pipeline::MeshOptions one = options(5, Rational(1, 2), true), four = one;
    four.threads = 4;
    const std::string a = mesh_json_text(pipeline::mesh_curves(in, one).mesh);
    CHECK(a == mesh_json_text(pipeline::mesh_curves(in, one).mesh));
    CHECK(a == mesh_json_text(pipeline::mesh_curves(in, four).mesh));
  }
}
