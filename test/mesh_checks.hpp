// test/mesh_checks.hpp — the properties every certified mesh of the curved mesher must
// have, checked independently of the mesher by the oracle (verify/verify_mesh.hpp):
// validity and every claimed bound re-proven per element, rho for all and mu away from
// sharp corners, shared edges identical, curve_edges exactly on their input curves and
// covering every curve, no side covered twice; and unless `partial_sides`, every side
// that borders the domain covered over all of [0, 1] (a side may border the domain only
// in part where another polygon shares it).
#pragma once

#include <doctest/doctest.h>

#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/domain/prepare.hpp"
#include "certmesh/model/curve_input.hpp"
#include "certmesh/model/mesh.hpp"
#include "certmesh/pipeline/options.hpp"
#include "certmesh/verify/verify_mesh.hpp"

#include <cstddef>
#include <set>
#include <vector>

namespace certmesh::test {

struct CheckReport {
  std::size_t elements = 0, curve_edges = 0, interior_edges = 0;
  std::size_t covered_sides = 0;  // (curve, side) pairs covered by element edges
  std::size_t regions = 0;
  Rational area;                  // exact, sum over the elements (0 for a rational mesh)
};

inline CheckReport check_mesh(const CurveInput& in, const Mesh& m, const pipeline::MeshOptions& opt,
                              bool partial_sides = false) {
  REQUIRE(m.is_valid() == "");
  REQUIRE(!m.triangles.empty());
  verify::VerifyOptions vo;
  vo.rho = opt.rho;
  vo.mu = opt.mu;
  vo.curves = &in;
  vo.curves_not_required = domain::curves_not_required(in, {opt.order, opt.box, opt.all_faces, opt.hole_points, opt.fill_rule});
  const verify::VerifyReport rep = verify::verify_mesh(m, vo);
  if (!rep.findings.empty()) CAPTURE(rep.findings.front().what);
  CHECK(rep.pass());
  CHECK(rep.claims_refuted + rep.claims_undecided == 0);
  REQUIRE(rep.curves.has_value());
  CHECK(rep.curves->conforming());
  if (!partial_sides) CHECK(rep.curves->partial_sides == 0);
  std::set<int> regions;
  for (const MeshElement& e : m.triangles) {
    regions.insert(e.region);
    // every element carries its certificate: rho always, mu unless flagged as lying in a
    // corner sharper than phi that Sec. 5.4.1's compensation cannot reach (only corners)
    REQUIRE(e.sj_lower.has_value());
    CHECK(*e.sj_lower >= opt.rho);
    if (e.sharp_corner) CHECK(e.tag == ElementTag::Corner);
    if (!e.sharp_corner) {
      REQUIRE(e.mips_upper.has_value());
      CHECK(*e.mips_upper <= opt.mu);
    }
  }
  // polynomial elements: the exact area is known; rational ones have none (area 0 here)
  if (!m.is_rational()) REQUIRE(rep.area.has_value());
  return {m.triangles.size(), rep.curves->exact, rep.edges.interior, rep.curves->covered_sides, regions.size(),
          rep.area.value_or(Rational(0))};
}

// Exact area enclosed by a loop of input curves (Green: the x dy integral).
inline Rational loop_area(const CurveInput& in, const std::vector<std::size_t>& curves) {
  Rational a = 0;
  for (std::size_t c : curves) a += x_dy_integral(in.curves[c].curve);
  return abs(a);
}

inline std::vector<std::size_t> range(std::size_t a, std::size_t b) {
  std::vector<std::size_t> r;
  for (std::size_t i = a; i < b; ++i) r.push_back(i);
  return r;
}

}  // namespace certmesh::test
