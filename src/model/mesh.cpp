// Output mesh helpers (model/mesh.hpp).
#include "certmesh/model/mesh.hpp"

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

}  // namespace certmesh
