// certmesh/domain/validate.hpp — the input assumptions of Sec. 3.1, checked exactly.
//
// Every curve regular (derivative never vanishes), not self-intersecting; two curves meet
// only at shared end points. Zero angles at joints (two curves leaving a joint in the same
// direction) are returned, not refused: they are allowed outside the domain (Sec. 3.1),
// which the caller decides (domain_sides.hpp). Near such a joint the two curves are proven
// to meet only there by their bending (bezier/tangent_joint.hpp); equal bending is refused.
// Each violation is an InputError naming the curves (index and curve_id) and the
// location; "undecided at the depth limit" is reported as such, never guessed.
#pragma once

#include "certmesh/domain/domain_sides.hpp"
#include "certmesh/domain/network.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace certmesh::domain {

struct ZeroAngle {
  std::size_t joint = 0, sector = 0;  // the sector of angle zero (network.hpp)
};

std::vector<ZeroAngle> validate_network(const CurveNetwork& net, const std::string& source_name);

// InputError naming the curves unless every zero angle lies outside the domain.
void refuse_zero_angles_in_domain(const CurveNetwork& net, const std::vector<ZeroAngle>& zero_angles,
                                  const DomainSides& sides, const std::string& source_name);

}  // namespace certmesh::domain
