// certmesh/bezier/curve.hpp — planar Bézier curves of any degree, exact.
//
// A curve of degree n has n+1 control points (poles) p_0..p_n and is parameterised
// over [0, 1] with c(0) = p_0 and c(1) = p_n (paper Sec. 3.1).
//
//     p_1 ------ p_2          control vectors: p_{i+1} - p_i
//     /            \          base line:       p_0 -> p_n
//   p_0            p_3
#pragma once

#include "certmesh/geom/point.hpp"

#include <cstddef>
#include <vector>

namespace certmesh {

struct BezierCurve {
  std::vector<Point2> poles;  // p_0 .. p_n, at least 2

  BezierCurve() = default;
  explicit BezierCurve(std::vector<Point2> p) : poles(std::move(p)) {}

  int degree() const { return static_cast<int>(poles.size()) - 1; }
  const Point2& front() const { return poles.front(); }
  const Point2& back() const { return poles.back(); }
  friend bool operator==(const BezierCurve& a, const BezierCurve& b) { return a.poles == b.poles; }
};

}  // namespace certmesh
