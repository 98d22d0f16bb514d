// certmesh/pipeline/domain_sides.hpp — which sides of each curve border the domain, decided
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
// Holes come from nesting, regions from interface curves: the bounded faces of a connected
// component are all domain (each its own region) unless the face holding the component
// is domain, then they are holes (and islands in a hole are domain again). In box mode
// every side is domain.
// Sides are 0 = Left, 1 = Right of the curve's direction p0 -> pn.
#pragma once

#include "certmesh/pipeline/network.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace certmesh::pipeline {

struct DomainSides {
  std::vector<std::array<bool, 2>> side;  // per network curve; curves added later: both
  std::size_t bounded_faces = 0;
  std::size_t exterior_sides = 0;         // sides that get no envelope

  bool borders_domain(std::size_t curve, int s) const {
    return curve >= side.size() || side[curve][static_cast<std::size_t>(s)];
  }
};

// Every side of every curve (box mode, and the fallback of mesher.cpp).
DomainSides all_sides_domain(const CurveNetwork& net);

// Loop mode. The curves must be valid (validate.hpp): no intersections, no zero angles.
DomainSides classify_domain_sides(const CurveNetwork& net);

}  // namespace certmesh::pipeline
