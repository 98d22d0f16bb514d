// certmesh/pipeline/min_angle.hpp — the smallest certified curved angle of a mesh and the
// check behind `mesh --min-angle DEG` (paper Appendix E).
//
// Each element's angle_lower is the exact cot of its smallest interior corner angle
// (bezier/corner_angles.hpp; model/mesh.hpp). Elements flagged sharp_corner sit in input
// corners sharper than phi and are exempt, as they are from mu.
#pragma once

#include "certmesh/model/mesh.hpp"

#include <optional>

namespace certmesh::pipeline {

// The largest angle_lower (cot of the smallest angle) over the elements not flagged
// sharp_corner; nullopt when there are none. `unknown` is set when one of them has no
// angle_lower (no interior angle at some corner), which then bounds nothing.
struct SmallestAngle {
  std::optional<Rational> cot;
  bool unknown = false;
  std::size_t element = 0;  // the element with that cot
};
SmallestAngle smallest_angle_away_from_sharp(const Mesh& mesh);

// InputError (option "--min-angle") naming the first element not flagged sharp_corner whose
// smallest corner angle is not proven >= degrees, with its certified degrees. Curve and free
// elements meet it by construction (mesh_params.hpp); corner elements have per-corner warp
// limits (envelope::corner_mips_limit) and straight triangles that can be narrower than phi,
// so for them this check is the guarantee.
void check_min_angle(const Mesh& mesh, const Rational& degrees);

}  // namespace certmesh::pipeline
