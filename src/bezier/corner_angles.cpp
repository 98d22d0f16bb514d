// Exact corner angles of a Bézier triangle (bezier/corner_angles.hpp).
#include "certmesh/bezier/corner_angles.hpp"

#include "certmesh/bezier/triangle_ops.hpp"

namespace certmesh {

std::array<std::optional<Rational>, 3> corner_angle_cots(const BezierTriangle& t) {
  require_triangle_net(t, "corner_angle_cots");
  if (t.degree < 1) throw InputError("corner_angle_cots: a Bézier triangle of degree 0 has no edges");
  const int n = t.degree;
  // (corner, towards the next corner, towards the previous one) as multi-indices (i, j).
  const std::array<std::array<std::array<int, 2>, 3>, 3> legs{{
      {{{n, 0}, {n - 1, 1}, {n - 1, 0}}},  // v0: towards v1, towards v2
      {{{0, n}, {0, n - 1}, {1, n - 1}}},  // v1: towards v2, towards v0
      {{{0, 0}, {1, 0}, {0, 1}}},          // v2: towards v0, towards v1
  }};
  std::array<std::optional<Rational>, 3> cots;
  for (int c = 0; c < 3; ++c) {
    const auto& l = legs[static_cast<std::size_t>(c)];
    const Point2& v = t.at(l[0][0], l[0][1], n - l[0][0] - l[0][1]);
    const Point2 a = t.at(l[1][0], l[1][1], n - l[1][0] - l[1][1]) - v;
    const Point2 b = t.at(l[2][0], l[2][1], n - l[2][0] - l[2][1]) - v;
    const Rational area = cross(a, b);
    if (area > 0) cots[static_cast<std::size_t>(c)] = dot(a, b) / area;
  }
  return cots;
}

std::optional<Rational> smallest_corner_angle_cot(const BezierTriangle& t) {
  std::optional<Rational> worst;
  for (const auto& c : corner_angle_cots(t)) {
    if (!c) return std::nullopt;
    if (!worst || *c > *worst) worst = c;
  }
  return worst;
}

}  // namespace certmesh
