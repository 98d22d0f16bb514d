// The smallest certified curved angle, and --min-angle's check (pipeline/min_angle.hpp).
#include "certmesh/pipeline/min_angle.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/angle_degrees.hpp"

#include <string>

namespace certmesh::pipeline {

SmallestAngle smallest_angle_away_from_sharp(const Mesh& mesh) {
  SmallestAngle r;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const MeshElement& e = mesh.triangles[t];
    if (e.sharp_corner) continue;
    if (!e.angle_lower) {
      r.unknown = true;
      continue;
    }
    if (!r.cot || *e.angle_lower > *r.cot) r.cot = e.angle_lower, r.element = t;
  }
  return r;
}

void check_min_angle(const Mesh& mesh, const Rational& degrees) {
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const MeshElement& e = mesh.triangles[t];
    if (e.sharp_corner || (e.angle_lower && cot_angle_at_least(*e.angle_lower, degrees))) continue;
    const std::string got = e.angle_lower ? "only >= " + to_decimal(cot_angle_degrees_below(*e.angle_lower, 100), 5) +
                                                " degrees"
                                          : "without an interior angle at some corner";
    throw InputError("--min-angle " + to_decimal(degrees, 6) + " cannot be met: element " + std::to_string(t) + " (" +
                         to_string(e.tag) + ", region " + std::to_string(e.region) + ") has its smallest corner angle " +
                         got +
                         (e.tag == ElementTag::Corner
                              ? " (inside a corner envelope: corners narrower than the request are refused in step"
                                " 1 and corner warps are held to the angle's mu_g, but next to a sharp input corner"
                                " the refinement keeps triangles narrower than phi there, cdt/refine.hpp)"
                              : std::string(" (a bug: curve and free elements meet it by construction)")) +
                         "; nothing written",
                     item_site("--min-angle"));
  }
}

}  // namespace certmesh::pipeline
