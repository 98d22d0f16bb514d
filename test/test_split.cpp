// Tests of `mesh --split curvature` (src/pipeline/split_parameter.hpp): the rule itself on
// curves whose turning is known, and whole meshes made with it passing the independent
// oracle (verify_mesh with the input curves) while splitting off the midpoint somewhere.
#include <doctest/doctest.h>

#include "certmesh/io/curve_json.hpp"
#include "certmesh/pipeline/mesher.hpp"
#include "mesh_checks.hpp"
#include "split_parameter.hpp"

#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace certmesh;
using certmesh::test::check_mesh;
using pipeline::SplitRule;

namespace {

CurveInput load(const std::string& name) {
  return io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/" + name);
}

BezierCurve curve(std::vector<Point2> poles) { return BezierCurve(std::move(poles)); }

std::set<std::pair<Rational, Rational>> edge_parameters(const Mesh& m) {
  std::set<std::pair<Rational, Rational>> out;
  for (const CurveEdge& c : m.curve_edges) out.insert({c.t0, c.t1});
  return out;
}

}  // namespace

TEST_CASE("split parameter: straight and symmetric pieces split at 1/2, one-sided turning off it") {
  // collinear poles (also a repeated one): no turning at all
  const BezierCurve straight = curve({{0, 0}, {1, 1}, {1, 1}, {3, 3}});
  CHECK(pipeline::control_polygon_turning(straight) == 0);
  CHECK(pipeline::split_parameter(straight, SplitRule::Curvature) == Rational(1, 2));
  // a right angle turns by the proxy's exact value 1 (sin 90 degrees is on every grid)
  CHECK(pipeline::control_polygon_turning(curve({{0, 0}, {1, 0}, {1, 1}})) == 1);
  // a polygon turning backwards weighs more than any forward turn: w = 2 - sin > 1
  CHECK(pipeline::control_polygon_turning(curve({{0, 0}, {2, 0}, {1, 1}})) > 1);
  // symmetric about t = 1/2: both halves turn alike there, the tie goes to 1/2
  const BezierCurve arch = curve({{0, 0}, {1, 2}, {3, 2}, {4, 0}});
  CHECK(pipeline::split_parameter(arch, SplitRule::Curvature) == Rational(1, 2));
  // all turning at the last interior pole: the halves balance only right of 1/2, and the
  // mirrored curve gets the mirrored parameter
  const BezierCurve hook = curve({{0, 0}, {1, 0}, {2, 0}, {2, 1}});
  const BezierCurve mirrored = curve({{2, 1}, {2, 0}, {1, 0}, {0, 0}});
  const Rational t = pipeline::split_parameter(hook, SplitRule::Curvature);
  CHECK(t > Rational(1, 2));
  CHECK(pipeline::split_parameter(mirrored, SplitRule::Curvature) == 1 - t);
  CHECK(pipeline::split_parameter(hook, SplitRule::Midpoint) == Rational(1, 2));
}

TEST_CASE("--split curvature: example1 and the domains pass the oracle with curves, off-midpoint splits happen") {
  const std::vector<std::string> inputs = {"bezier-guarding/example1.json", "domains/disc4.json",
                                           "domains/notched_disc.json",     "domains/network6.json",
                                           "domains/corner1.json",          "domains/corner30.json",
                                           "domains/degrees1to5.json",      "domains/smooth5.json",
                                           "domains/lens_hole.json"};
  std::size_t off_center = 0;
  for (const std::string& name : inputs) {
    CAPTURE(name);
    const CurveInput in = load(name);
    pipeline::MeshOptions opt;
    opt.split = SplitRule::Curvature;
    const pipeline::MeshResult r = pipeline::mesh_curves(in, opt);
    check_mesh(in, r.mesh, opt);
    CHECK(r.mesh.params.at("split") == "curvature");
    CHECK(r.stats.envelopes.off_center_splits <= r.stats.envelopes.bisections);
    off_center += r.stats.envelopes.off_center_splits;
    if (name == "bezier-guarding/example1.json") {
      CHECK(r.stats.envelopes.off_center_splits > 0);
      // observable in the output: the curve edges end at other parameters than the default's
      const pipeline::MeshResult plain = pipeline::mesh_curves(in, pipeline::MeshOptions{});
      CHECK(plain.stats.envelopes.off_center_splits == 0);
      CHECK(plain.mesh.params.count("split") == 0);
      CHECK(edge_parameters(r.mesh) != edge_parameters(plain.mesh));
    }
  }
  CHECK(off_center > 0);
}
