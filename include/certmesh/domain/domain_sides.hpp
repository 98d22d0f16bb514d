// certmesh/domain/domain_sides.hpp — which sides of each curve border the domain, decided
// before step 1 so that envelopes are built on the domain side only (Sec. 5.2: "already the
// envelope construction [can] be restricted to the interior", as in Figs. 1, 20, 25).
//
// Faces of the arrangement of the loop curves are found combinatorially (joint rotations,
// src/domain/face_arrangement.hpp). Loop curves: input curves on a cycle of the input
// (curves joined at equal end points; not dangling chains, not bridges between loops) and,
// with contour groups, of a filled group. The others are feature curves: they lie inside
// one face (located by a point in their middle) and separate regions of the mesh, but never
// make a hole, also when crossings split them into cycles (a grid of feature lines).
// Which faces are domain:
//  - by winding numbers, when the input has contour groups (SVG, fonts) or a fill rule is
//    asked (--fill-rule): each filled group's winding number per face (crossing a curve
//    from its Right to its Left side adds 1, so a CCW contour winds +1 around its inside);
//    a face is domain when some filled group fills it by its rule (nonzero: winding != 0,
//    evenodd: odd). The curves must form closed oriented contours, else InputError.
//  - else by nesting (curve JSON): depth = fewest loop curves crossed from the unbounded
//    face, odd depths are domain (nesting gives holes, islands in holes; curves cutting a
//    face into pieces make regions of equal depth); an even face stays a hole only when
//    every loop curve around it has the domain on its other side and no feature curve lies
//    in it, so that every input curve borders the domain (the faces of a network nested in
//    another network's face, a face holding a feature curve, are domain: kept_faces).
// Overrides (FEM inclusions, explicit holes like Triangle's): every bounded face domain
// (all_faces), and the faces holding given hole points not domain. In box mode every side
// is domain.
#pragma once

#include "certmesh/model/curve_input.hpp"
#include "certmesh/domain/network.hpp"

#include <array>
#include <optional>
#include <cstddef>
#include <string>
#include <vector>

namespace certmesh::domain {

struct DomainSides {
  std::vector<std::array<bool, 2>> side;  // per network curve; curves added later: both
  std::size_t bounded_faces = 0;
  std::size_t exterior_sides = 0;         // sides that get no envelope
  std::size_t unenclosed = 0;             // feature curves in the unbounded face
  std::size_t kept_faces = 0;             // even faces kept as domain by the nesting rule

  bool borders_domain(std::size_t curve, int s) const {
    return curve >= side.size() || side[curve][static_cast<std::size_t>(s)];
  }
  // Sides of at most the network's curves, the missing ones virtual (added by step 1), and
  // exterior_sides counting the sides that are not domain. Empty when valid.
  std::string is_valid(const CurveNetwork& net) const;
};

// Every side of every curve (box mode, and the fallback of mesher.cpp).
DomainSides all_sides_domain(const CurveNetwork& net);

// Per input curve: it lies on a cycle of the input curves (before any splitting).
std::vector<bool> loop_curves(const CurveInput& input);

struct FaceRules {
  bool all_faces = false;
  std::vector<Point2> hole_points;  // InputError when one lies on a curve or outside every loop
  std::string source;               // names the input in messages
  std::optional<FillRule> fill_rule;  // overrides the groups' rules; without groups: all loop curves one group
};

// Loop mode. The curves must be valid (validate.hpp): no intersections; zero angles at
// joints are fine (the order of tangent ends is decided in network.hpp).
DomainSides classify_domain_sides(const CurveNetwork& net, const CurveInput& input, const std::vector<bool>& loop_input,
                                  const FaceRules& rules = {});

// Whether each point (on no loop curve) lies in a domain face, by the same rules.
std::vector<bool> points_in_domain(const CurveNetwork& net, const CurveInput& input, const std::vector<bool>& loop_input,
                                   const FaceRules& rules, const std::vector<Point2>& points);

}  // namespace certmesh::domain
