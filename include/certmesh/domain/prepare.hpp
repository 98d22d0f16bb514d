// certmesh/domain/prepare.hpp — Sec. 3.1 of the paper: from the input curves to a valid
// curve network whose domain sides are known, before step 1 of Sec. 5.2.
//
//   build_network     elevate to the order n, split closed curves at t = 1/2, joints
//   split crossings   straight segments cut exactly where they cross (split_crossings.hpp)
//   merge duplicates  a side listed twice (adjacent polygons) becomes an alias
//   validate          regular curves meeting only at end points; zero angles (validate.hpp)
//   domain sides      loops, box mode, faces and their parity (domain_sides.hpp)
//   refusals          zero angles inside the domain; curves with the exterior on both
//                     sides (they would vanish from the mesh), named by input curve
//
// Box mode: a padded bounding box is meshed (every side is domain) when forced, or when
// there is no loop, or when some curve is enclosed by no loop.
#pragma once

#include "certmesh/domain/domain_sides.hpp"
#include "certmesh/domain/network.hpp"
#include "certmesh/domain/validate.hpp"
#include "certmesh/model/curve_input.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace certmesh::domain {

enum class BoxMode {
  Auto,    // a padded bounding box only when no closed loop bounds a domain
  Force,   // always mesh the padded bounding box (loops become interfaces)
  Refuse,  // an input without a closed loop is an error
};

struct DomainOptions {
  int order = 0;  // 0: the largest input degree
  BoxMode box = BoxMode::Auto;
  // Which faces of the loop curves are domain (domain_sides.hpp): by default those behind an
  // odd number of loop curves; all_faces makes every bounded face domain (inclusions become
  // regions); a hole point makes the face holding it a hole.
  bool all_faces = false;
  std::vector<Point2> hole_points;
  std::optional<FillRule> fill_rule;  // domain by winding numbers (domain_sides.hpp)
};

struct PreparedDomain {
  CurveNetwork net;                  // validated; no virtual curves yet
  DomainSides sides;                 // per curve of net
  std::vector<ZeroAngle> zero_angles;  // all outside the domain
  bool box_mode = false;
  std::size_t split_points = 0;      // where straight input segments crossed
  std::size_t merged_duplicates = 0;  // network curves identical to another one
  std::size_t curves_outside = 0;    // network curves with the exterior on both sides
  std::vector<std::size_t> skipped_curves;  // stroke-only input curves outside every filled shape
  // input curves with some piece between two non-domain faces: a piece that bounds nothing
  // of a drawing (left out, filled by winding numbers), else refused before this is read
  std::vector<std::size_t> partly_outside;

  // Topology first (sides per curve, zero angles at real sectors), then the geometry that
  // the steps rely on: the network's own is_valid() and no zero angle inside the domain.
  // Empty when valid, else what is wrong.
  std::string is_valid() const;
};

// InputError (naming the input curves) for every violation of Sec. 3.1 and for the
// refusals above. `progress` (may be empty) receives one line per decision worth telling.
PreparedDomain prepare_domain(const CurveInput& input, const DomainOptions& options,
                              const std::function<void(const std::string&)>& progress = {});

// Input curves of stroke-only contour groups (CurveInput::groups) whose middle lies outside
// the domain of the filled groups: a drawing's frames and axis lines around the filled
// shapes, which are not part of the region (prepare_domain leaves them out, and says so).
// All false without groups or without a filled group.
std::vector<bool> strokes_outside_fill(const CurveInput& input, const DomainOptions& options);

// Per input curve: whether a mesh of it need not cover it all (skipped or partly outside,
// as prepare_domain decides with these options): what `certmesh verify --curves` does not
// ask. All false for an input prepare_domain refuses.
std::vector<bool> curves_not_required(const CurveInput& input, const DomainOptions& options);

// Every side of every curve is domain, except the two sides facing a zero-angle sector
// outside the domain: the envelopes of the fallback of Sec. 5.2 (pipeline/mesher.cpp) when
// the domain-side ones do not bound the faces as the curves do.
DomainSides both_sides_except_zero_sectors(const PreparedDomain& d);

}  // namespace certmesh::domain
