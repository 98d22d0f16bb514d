// Exact uniform refinement (pipeline/uniform_refinement.hpp).
#include "certmesh/pipeline/uniform_refinement.hpp"

#include "certmesh/bezier/corner_angles.hpp"

#include "certmesh/bezier/triangle_subdivision.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/quality/element_certificate.hpp"

#include <algorithm>
#include <map>

namespace certmesh::pipeline {

namespace {

bool is_linear(const BezierTriangle& b) {
  const int n = b.degree;
  const BezierTriangle lin =
      linear_triangle(b.net[triangle_corner_index(n, 0)], b.net[triangle_corner_index(n, 1)],
                      b.net[triangle_corner_index(n, 2)], n);
  return lin.net == b.net;
}

// The better of the inherited and the child's own certified bounds.
void certify_child(MeshElement& child, const BezierTriangle& net, int depth) {
  if (is_linear(net)) return;  // similar to the parent: the same bounds
  EnclosureOptions options;
  options.limits.max_depth = depth;
  const ElementCertificate own = certify_element(net, options);
  if (own.valid != Certainty::Holds) return;
  if (own.sj_lower && (!child.sj_lower || *own.sj_lower > *child.sj_lower)) child.sj_lower = own.sj_lower;
  if (own.mips_upper && (!child.mips_upper || *own.mips_upper < *child.mips_upper)) child.mips_upper = own.mips_upper;
}

Mesh split_once(const Mesh& mesh, int depth) {
  Mesh out;
  out.order = mesh.order;
  out.params = mesh.params;
  out.provenance = mesh.provenance;
  std::map<Point2, std::size_t> index;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::array<BezierTriangle, 4> children = midpoint_split(mesh.element(t));
    for (const BezierTriangle& c : children) {
      MeshElement e = mesh.triangles[t];
      e.nodes.clear();
      for (const Point2& p : c.net) {
        const auto [it, fresh] = index.emplace(p, out.points.size());
        if (fresh) out.points.push_back(p);
        e.nodes.push_back(it->second);
      }
      certify_child(e, c, depth);
      e.angle_lower = smallest_corner_angle_cot(c);  // new corners inside: their own angles
      out.triangles.push_back(std::move(e));
    }
  }
  for (const CurveEdge& ce : mesh.curve_edges) {
    const Rational tm = (ce.t0 + ce.t1) / 2;
    const std::size_t first = 4 * ce.triangle;
    out.curve_edges.push_back({ce.curve, ce.t0, tm, first + static_cast<std::size_t>(ce.edge), ce.edge});
    out.curve_edges.push_back({ce.curve, tm, ce.t1, first + static_cast<std::size_t>((ce.edge + 1) % 3), ce.edge});
  }
  return out;
}

}  // namespace

Mesh refine_uniformly(const Mesh& mesh, int times, std::size_t max_elements, int quality_depth) {
  std::size_t count = mesh.triangles.size();
  for (int k = 0; k < times; ++k) {
    if (count > max_elements / 4)
      throw LimitError("--refine " + std::to_string(times) + " would give " + std::to_string(count) + " x 4^" +
                           std::to_string(times - k) + " elements, above --max-elements " + std::to_string(max_elements),
                       "--max-elements");
    count *= 4;
  }
  Mesh m = mesh;
  for (int k = 0; k < times; ++k) m = split_once(m, quality_depth);
  return m;
}

}  // namespace certmesh::pipeline
