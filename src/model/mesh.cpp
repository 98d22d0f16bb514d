// Output mesh helpers (model/mesh.hpp).
#include "certmesh/model/mesh.hpp"
#include "certmesh/model/curve_input.hpp"

#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/geom/predicates.hpp"

#include <set>
#include <stdexcept>

namespace certmesh {

const char* to_string(ElementTag tag) {
  switch (tag) {
    case ElementTag::Corner: return "corner";
    case ElementTag::Curve: return "curve";
    case ElementTag::Free: return "free";
  }
  return "free";
}

const char* to_string(FillRule rule) { return rule == FillRule::EvenOdd ? "evenodd" : "nonzero"; }

std::optional<ElementTag> element_tag_from_string(const std::string& s) {
  if (s == "corner") return ElementTag::Corner;
  if (s == "curve") return ElementTag::Curve;
  if (s == "free") return ElementTag::Free;
  return std::nullopt;
}

BezierTriangle Mesh::element(std::size_t t) const {
  const MeshElement& e = triangles.at(t);
  if (e.nodes.size() != triangle_net_size(order))
    throw std::invalid_argument("mesh element " + std::to_string(t) + " has " +
                                std::to_string(e.nodes.size()) + " nodes, order " +
                                std::to_string(order) + " needs " +
                                std::to_string(triangle_net_size(order)));
  BezierTriangle tri;
  tri.degree = order;
  tri.net.reserve(e.nodes.size());
  for (std::size_t n : e.nodes) tri.net.push_back(points.at(n));
  return tri;
}

bool Mesh::is_rational() const {
  for (const Rational& w : point_weights)
    if (w != 1) return true;
  return false;
}

RationalBezierTriangle Mesh::rational_element(std::size_t t) const {
  RationalBezierTriangle r;
  r.poles = element(t);
  r.weights.degree = order;
  r.weights.net.reserve(r.poles.net.size());
  for (std::size_t n : triangles[t].nodes) r.weights.net.push_back(point_weights.empty() ? Rational(1) : point_weights.at(n));
  return r;
}

std::string Mesh::is_valid() const {
  if (order < 1) return "order " + std::to_string(order) + " is below 1";
  const std::size_t nodes = triangle_net_size(order);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const MeshElement& e = triangles[t];
    if (e.nodes.size() != nodes) return "element " + std::to_string(t) + " has " + std::to_string(e.nodes.size()) + " nodes";
    for (std::size_t n : e.nodes)
      if (n >= points.size()) return "element " + std::to_string(t) + " refers to point " + std::to_string(n);
  }
  if (!point_weights.empty() && point_weights.size() != points.size())
    return std::to_string(point_weights.size()) + " weights for " + std::to_string(points.size()) + " points";
  for (std::size_t i = 0; i < point_weights.size(); ++i)
    if (point_weights[i] <= 0) return "point " + std::to_string(i) + " has a weight <= 0";
  if (std::set<Point2>(points.begin(), points.end()).size() != points.size()) return "a point is stored twice";
  for (const CurveEdge& c : curve_edges) {
    if (c.triangle >= triangles.size() || c.edge < 0 || c.edge > 2) return "a curve_edge names no element edge";
    if (c.t0 == c.t1 || c.t0 < 0 || c.t0 > 1 || c.t1 < 0 || c.t1 > 1) return "a curve_edge with parameters outside [0, 1] or empty";
  }
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const BezierTriangle b = element(t);
    const Point2& v0 = b.net[triangle_corner_index(order, 0)];
    const Point2& v1 = b.net[triangle_corner_index(order, 1)];
    const Point2& v2 = b.net[triangle_corner_index(order, 2)];
    if (orient2d(v0, v1, v2) <= 0) return "element " + std::to_string(t) + " has corners that are not counter-clockwise";
  }
  return {};
}

}  // namespace certmesh
