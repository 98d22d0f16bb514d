// certmesh/pipeline/failure.hpp — what the mesher was looking at when it gave up, left in
// the RunObserver (observer.hpp) when a limit stops a run, so that `certmesh mesh` can dump
// a re-runnable input and a picture of the state (DESIGN.md habits: fixed failures become
// regression tests).
//
// The triangles are the straight envelope triangles alive at that moment (domain
// triangles of Def. 4.1 and Construction 4.3, CCW): overlaps, slivers or a runaway
// bisection show at a glance in the picture.
#pragma once

#include "certmesh/geom/point.hpp"

#include <array>
#include <string>
#include <vector>

namespace certmesh::pipeline {

struct FailureState {
  std::string step;                               // e.g. "steps 1-2 (envelopes)"
  std::vector<std::array<Point2, 3>> triangles;   // envelope triangles alive at the time
  std::vector<bool> corner;                       // per triangle: a corner envelope
};

}  // namespace certmesh::pipeline
