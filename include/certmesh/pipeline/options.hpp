// certmesh/pipeline/options.hpp — the parameters of `certmesh mesh` (paper Sec. 5.1).
//
// rho: scaled Jacobian lower bound; mu: MIPS upper bound (vs the equilateral triangle,
// away from input corners sharper than phi); tan_phi: the angle parameter of the envelope
// construction and of the linear mesh (default 109/200, phi = 28.59° just below 28.6°);
// lambda: envelope margin of Sec. 5.2.3. Separate angles for the envelopes' inner angles,
// their outer angles and the linear mesh (Fig. 26) default to tan_phi.
#pragma once

#include "certmesh/exact/number.hpp"
#include "certmesh/geom/point.hpp"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace certmesh::pipeline {

enum class BoxMode {
  Auto,    // a padded bounding box only when no closed loop bounds a domain
  Force,   // always mesh the padded bounding box (loops become interfaces)
  Refuse,  // an input without a closed loop is an error
};

struct MeshOptions {
  Rational rho{1, 2};
  Rational mu{5};
  Rational tan_phi{109, 200};
  std::optional<Rational> tan_phi_outer;   // step 2b; default tan_phi
  std::optional<Rational> tan_phi_linear;  // step 3 (Chew); default tan_phi
  Rational lambda{1, 5};
  int order = 0;                  // 0: the largest input degree
  int quality_depth = 10;         // adaptive subdivision levels of the certified tests
  int rounding_k = 20;            // constructed points rounded within 2^-k of local size
  std::size_t max_elements = 5'000'000;
  std::size_t max_bisections = 1'000'000;
  BoxMode box = BoxMode::Auto;
  // Which faces of the loop curves are domain (domain_sides.hpp): by default those behind an
  // odd number of loop curves; all_faces makes every bounded face domain (inclusions become
  // regions); a hole point makes the face holding it a hole.
  bool all_faces = false;
  std::vector<Point2> hole_points;
  // Receives progress lines ("step 2: 120 envelopes, 3 violations"); may be empty.
  std::function<void(const std::string&)> progress;
};

// Chew's bound of step 3, and the smallest angle of any linear triangle that is warped or
// kept (inner envelope angles are >= phi): mu_g and the mu_phi guard are computed from the
// latter, so that mu_g * MIPS(linear) <= mu holds for every element (Sec. 5.4.1).
inline Rational tan_linear(const MeshOptions& o) { return o.tan_phi_linear.value_or(o.tan_phi); }
inline Rational tan_smallest_angle(const MeshOptions& o) { return std::min(o.tan_phi, tan_linear(o)); }

// Chew's second refinement terminates for minimum angles up to 28.6 degrees; 109/200 is the
// rational just below (the default tan_phi).
inline const Rational kMaxTanLinear{109, 200};

}  // namespace certmesh::pipeline
