// src/domain/face_arrangement.hpp — (internal) the faces of an arrangement of curves that
// meet only at their end points (domain/validate.hpp), found combinatorially.
//
// A dart is a curve with a direction (dart 2c: curve c forward, 2c + 1: backward); the face
// on the Left of a dart continues, at the joint it arrives at, along the end just clockwise
// of the one it came in by (joint ends are sorted CCW, network.hpp):
//
//        end k-1 (leave here)                 cycles of darts with positive enclosed area
//          \   face                           (x dy integral) bound a face; the one cycle of
//           \____ end k (arrived by)          area <= 0 per connected component is its
//           J                                 outside, which lies in the smallest bounded
//                                             cycle of another component containing one of
// its joints (exact ray parity, bezier/curve_ray.hpp), or in the unbounded face.
// Rational curves: their x dy integral is not rational (a circle's area is pi), so a
// cycle's sign is decided from certified bounds (weighted_curve.hpp x_dy_bounds), refined
// until they exclude 0, and rays see each curve through seen_from.
// Faces: 0 is the unbounded face, then one per bounded cycle.
#pragma once

#include "certmesh/bezier/control_hull.hpp"
#include "certmesh/domain/network.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace certmesh::domain {

class FaceArrangement {
 public:
  explicit FaceArrangement(const CurveNetwork& net);

  std::size_t face_count() const { return bounded_count_ + 1; }
  std::size_t bounded_faces() const { return bounded_count_; }
  // The face on side s (0 Left, 1 Right) of curve c.
  std::size_t face_beside(std::size_t c, int s) const { return face_[cycle_of_[2 * c + static_cast<std::size_t>(s)]]; }
  // The face holding a point on no curve: the innermost bounded cycle that contains it
  // (cycles are nested or apart), 0 when none.
  std::size_t face_at(const Point2& p) const;

 private:
  struct Cycle {
    std::vector<std::size_t> darts;  // dart d: curve d / 2, forward iff d is even
    Rational area;                   // signed, CCW positive; exact only without rational curves
    bool area_exact = true;          // else area is a bound of the right sign (bounded: a lower one)
    bool bounded = false;            // area > 0
    BoundingBox box;
    std::size_t component = 0;
  };

  // Cycle a lies inside cycle b (both bounded, of different components, so nested or
  // apart): by their exact areas, or, when a rational curve leaves an area inexact, by the
  // ray parity of a's first joint.
  bool inside_of(const Cycle& a, const Cycle& b) const;
  // The innermost bounded cycle holding p (a point on none of them), ignoring the cycles of
  // component `skip`. The bounded faces of one component have disjoint insides, so once one
  // holds p the others of its component are not asked (their rays from a shared joint would
  // all be degenerate).
  std::optional<std::size_t> innermost_cycle_around(const Point2& p, std::size_t skip) const;

  const CurveNetwork& net_;
  std::vector<Cycle> cycles_;
  std::vector<std::size_t> cycle_of_;  // per dart
  std::vector<std::size_t> outer_of_;  // per component: its outer cycle
  std::size_t bounded_count_ = 0;
  std::vector<std::size_t> face_;      // per cycle

  std::size_t end_position(std::size_t joint, std::size_t curve, bool at_start) const;
  std::size_t next_dart(std::size_t d) const;
  void trace_cycles();
  void find_components();
  bool inside(const Point2& p, const Cycle& cy) const;
  std::vector<std::size_t> faces_of_cycles() const;
};

}  // namespace certmesh::domain
