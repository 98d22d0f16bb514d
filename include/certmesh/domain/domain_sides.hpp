// certmesh/domain/domain_sides.hpp — which sides of each curve border the domain, decided
// before step 1 so that envelopes are built on the domain side only (Sec. 5.2: "already the
// envelope construction [can] be restricted to the interior", as in Figs. 1, 20, 25).
//
// Faces of the curve arrangement are found combinatorially: a dart is a curve with a
// direction, and the face on its Left continues, at the joint it arrives at, along the end
// just clockwise of the one it came in by (joint ends are sorted CCW, network.hpp):
//
//        end k-1 (leave here)                 cycles of darts with positive enclosed area
//          \   face                           (x dy integral) bound a face; the one cycle of
//           \____ end k (arrived by)          area <= 0 per connected component is its
//           J                                 outside, which lies in the smallest bounded
//                                             cycle of another component containing one of its
// joints (exact ray parity, bezier/curve_ray.hpp), or in the unbounded face.
// Only loop curves bound faces: input curves that lie on a cycle of the input (curves
// joined at equal end points; dangling chains and bridges between loops are not). The others are feature curves:
// they lie inside one face (located by a point in their middle) and separate regions of the
// mesh, but never make a hole, also when crossings split them into cycles (a grid of
// feature lines). Depth = fewest loop curves crossed from the unbounded face; odd depths
// are the domain: nesting gives holes (and islands in holes), and curves that cut a face
// of a loop into pieces (network6, a square's diagonals) make regions of equal depth.
// Rules that override the parity (FEM inclusions, explicit holes like Triangle's): every
// bounded face domain (all_faces), and the faces holding given hole points not domain.
// In box mode every side is domain.
#pragma once

#include "certmesh/model/curve_input.hpp"
#include "certmesh/domain/network.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace certmesh::domain {

struct DomainSides {
  std::vector<std::array<bool, 2>> side;  // per network curve; curves added later: both
  std::size_t bounded_faces = 0;
  std::size_t exterior_sides = 0;         // sides that get no envelope
  std::size_t unenclosed = 0;             // feature curves in the unbounded face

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
};

// Loop mode. The curves must be valid (validate.hpp): no intersections; zero angles at
// joints are fine (the order of tangent ends is decided in network.hpp).
DomainSides classify_domain_sides(const CurveNetwork& net, const std::vector<bool>& loop_input,
                                  const FaceRules& rules = {});

}  // namespace certmesh::domain
