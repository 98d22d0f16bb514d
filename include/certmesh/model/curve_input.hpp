// certmesh/model/curve_input.hpp — the input: a list of Bézier curves (FORMATS.md).
//
// The curves as read, in file order (the index is what the output's curve_edges and
// messages refer to; `id` is the user's curve_id, or the index when none was given).
// Validation of the domain (regularity, intersections, joints) is the pipeline's job.
#pragma once

#include "certmesh/bezier/curve.hpp"

#include <string>
#include <vector>

namespace certmesh {

struct InputCurve {
  long long id = 0;        // curve_id from the file, else the index
  BezierCurve curve;
  int source_line = 0;     // 1-based line in the input file where the curve starts (0: unknown)
};

struct CurveInput {
  std::string source_name;  // file name, for messages
  std::vector<InputCurve> curves;
};

}  // namespace certmesh
