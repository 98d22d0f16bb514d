// End-to-end tests of `certmesh mesh` (pipeline/): every element certified, exact
// conformity to the input curves, exact area, determinism, input errors.
#include <doctest/doctest.h>

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/jacobian.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/io/mesh_json.hpp"
#include "certmesh/pipeline/mesher.hpp"
#include "certmesh/quality/certified_tests.hpp"

#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>

using namespace certmesh;

namespace {

std::string domain_file(const std::string& name) { return std::string(CERTMESH_TEST_DATA) + "/domains/" + name; }

CurveInput load(const std::string& name) { return io::read_curve_json(domain_file(name)); }

// Exact area of a Bézier triangle: the mean of the det J Bernstein coefficients times the
// area 1/2 of the unit right reference triangle.
Rational element_area(const BezierTriangle& t) {
  const auto jp = jacobian_polynomials(t);
  Rational sum = 0;
  for (const Rational& c : jp.det.net) sum += c;
  return sum / Rational(static_cast<long>(jp.det.net.size())) / 2;
}

// Exact signed area enclosed by a closed chain of curves: Green, sum of the integrals of
// x dy over each curve (product of Bernstein polynomials integrates exactly).
Rational green_x_dy(const BezierCurve& c) {
  const int n = c.degree();
  Rational total = 0;
  // integral_0^1 B_i^n(t) B_j^(n-1)(t) dt = C(n,i) C(n-1,j) / (C(2n-1, i+j) * 2n)
  auto binom = [](int a, int b) {
    Integer r = 1;
    for (int k = 1; k <= b; ++k) r = r * (a - b + k) / k;
    return r;
  };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j < n; ++j) {
      const Rational dy = Rational(n) * (c.poles[j + 1].y - c.poles[j].y);
      total += c.poles[i].x * dy * Rational(binom(n, i) * binom(n - 1, j)) /
               Rational(binom(2 * n - 1, i + j) * (2 * n));
    }
  return total;
}

Rational loop_area(const CurveInput& in, const std::vector<std::size_t>& curves) {
  Rational a = 0;
  for (std::size_t c : curves) a += green_x_dy(in.curves[c].curve);
  return abs(a);
}

std::vector<std::size_t> range(std::size_t a, std::size_t b) {
  std::vector<std::size_t> r;
  for (std::size_t i = a; i < b; ++i) r.push_back(i);
  return r;
}

struct CheckReport {
  std::size_t elements = 0, curve_edges = 0, interior_edges = 0;
  Rational area;
};

// All the properties of issue 4's "What must hold", checked independently of the mesher.
CheckReport check_mesh(const CurveInput& in, const Mesh& m, const pipeline::MeshOptions& opt) {
  CheckReport rep;
  rep.elements = m.triangles.size();
  REQUIRE(rep.elements > 0);
  const int n = m.order;
  std::mt19937 rng(12345);
  // 1. certificates, re-checked: validity and sj >= rho by the certified test, and the
  // claimed MIPS bound never exceeded at sample points (exact values).
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const MeshElement& e = m.triangles[t];
    const BezierTriangle net = m.element(t);
    REQUIRE(e.sj_lower.has_value());
    CHECK(*e.sj_lower >= opt.rho);
    const bool sharp_corner = e.tag == ElementTag::Corner && (!e.mips_upper || *e.mips_upper > opt.mu);
    if (!sharp_corner) {
      REQUIRE(e.mips_upper.has_value());
      CHECK(*e.mips_upper <= opt.mu);
    }
    if (e.tag != ElementTag::Free || t % 7 == 0) {
      CHECK(scaled_jacobian_at_least(net, opt.rho).answer == Certainty::Holds);
      if (e.mips_upper) {
        const auto jp = jacobian_polynomials(net);
        for (int s = 0; s < 4; ++s) {
          const int a = static_cast<int>(rng() % 7), b = static_cast<int>(rng() % (8 - a));
          const Bary u{Rational(a, 7), Rational(b, 7), Rational(7 - a - b, 7)};
          const Rational det = evaluate(jp.det, u), q = evaluate(jp.q, u);
          REQUIRE(det > 0);
          // MIPS = (2/sqrt3) q / det <= mips_upper  <=>  4 q^2 <= 3 upper^2 det^2
          CHECK(4 * q * q <= 3 * *e.mips_upper * *e.mips_upper * det * det);
        }
      }
    }
    rep.area += element_area(net);
  }
  // 2. curve edges: control points are exactly the input curve's restriction, elevated.
  std::map<std::size_t, std::vector<std::pair<Rational, Rational>>> covered;
  for (const CurveEdge& ce : m.curve_edges) {
    const BezierTriangle net = m.element(ce.triangle);
    const std::vector<Point2> edge = edge_net(net, ce.edge);
    const BezierCurve expect = elevate(restrict_to(in.curves.at(ce.curve).curve, ce.t0, ce.t1), n);
    CHECK(edge == expect.poles);
    covered[ce.curve].push_back({std::min(ce.t0, ce.t1), std::max(ce.t0, ce.t1)});
    ++rep.curve_edges;
  }
  // every input curve covered over [0, 1] (from at least one side)
  for (std::size_t c = 0; c < in.curves.size(); ++c) {
    auto iv = covered[c];
    std::sort(iv.begin(), iv.end());
    Rational reach = 0;
    for (const auto& [a, b] : iv) {
      CHECK(a <= reach);
      reach = std::max(reach, b);
    }
    CHECK(reach == 1);
  }
  // 3. conformity: an edge shared by two elements has identical control points.
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> edges;
  std::size_t shared = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const std::vector<std::size_t>& nodes = m.triangles[t].nodes;
    for (int l = 0; l < 3; ++l) {
      // node indices along local edge l (v_l -> v_l+1); shared points are stored once
      std::vector<std::size_t> ids;
      for (int k = 0; k <= n; ++k) {
        const int i = l == 0 ? n - k : l == 1 ? 0 : k;
        const int j = l == 0 ? k : l == 1 ? n - k : 0;
        ids.push_back(nodes[triangle_net_index(n, i, j)]);
      }
      const auto key = std::minmax(ids.front(), ids.back());
      auto it = edges.find({key.first, key.second});
      if (it == edges.end()) {
        edges[{key.first, key.second}] = ids;
      } else {
        std::vector<std::size_t> rev(ids.rbegin(), ids.rend());
        CHECK(it->second == rev);  // the neighbour runs the other way
        ++shared;
      }
    }
  }
  rep.interior_edges = shared;
  return rep;
}

pipeline::MeshResult run(const std::string& file, pipeline::MeshOptions opt = {}) {
  return pipeline::mesh_curves(load(file), opt);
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
}

TEST_CASE("C0 domains with corners of 1, 10, 30 and 90 degrees") {
  for (const char* f : {"corner90.json", "corner30.json", "corner10.json", "corner1.json"}) {
    CAPTURE(f);
    const CurveInput in = load(f);
    pipeline::MeshOptions opt;
    const auto r = pipeline::mesh_curves(in, opt);
    const CheckReport rep = check_mesh(in, r.mesh, opt);
    CHECK(rep.area == loop_area(in, range(0, 3)));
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
  }
  {
    const CurveInput in = io::read_curve_json(dir + "example2.json");
    pipeline::MeshOptions opt;
    const auto r = pipeline::mesh_curves(in, opt);
    CHECK(r.stats.box_mode);
    check_mesh(in, r.mesh, opt);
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
  check_mesh(open, r.mesh, opt);
  opt.box = pipeline::BoxMode::Refuse;
  CHECK_THROWS_AS(pipeline::mesh_curves(open, opt), InputError);
}

TEST_CASE("curve network with joints of 3 to 6 curves: interface curves make regions") {
  const CurveInput in = load("network6.json");
  pipeline::MeshOptions opt;
  const auto r = pipeline::mesh_curves(in, opt);
  const CheckReport rep = check_mesh(in, r.mesh, opt);
  CHECK(rep.area == 4);  // the 2 x 2 square
  std::set<int> regions;
  for (const MeshElement& e : r.mesh.triangles) regions.insert(e.region);
  CHECK(regions.size() == 6);  // six spokes cut the square into six faces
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
