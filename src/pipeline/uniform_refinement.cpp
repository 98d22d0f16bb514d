// Exact uniform refinement (pipeline/uniform_refinement.hpp).
#include "certmesh/pipeline/uniform_refinement.hpp"

#include "certmesh/bezier/corner_angles.hpp"
#include "certmesh/bezier/rational_curve.hpp"
#include "certmesh/bezier/rational_triangle.hpp"
#include "certmesh/bezier/triangle_subdivision.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/quality/element_certificate.hpp"
#include "certmesh/quality/rational_certificate.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace certmesh::pipeline {

namespace {

bool is_linear(const BezierTriangle& b) {
  const int n = b.degree;
  const BezierTriangle lin =
      linear_triangle(b.net[triangle_corner_index(n, 0)], b.net[triangle_corner_index(n, 1)],
                      b.net[triangle_corner_index(n, 2)], n);
  return lin.net == b.net;
}

bool has_unit_weights(const RationalBezierTriangle& e) {
  return std::all_of(e.weights.net.begin(), e.weights.net.end(), [](const Rational& w) { return w == 1; });
}

// The better of the inherited and the child's own certified bounds.
void certify_child(MeshElement& child, const RationalBezierTriangle& net, int depth) {
  const bool polynomial = has_unit_weights(net);
  if (polynomial && is_linear(net.poles)) return;  // similar to the parent: the same bounds
  EnclosureOptions options;
  options.limits.max_depth = depth;
  const ElementCertificate own = polynomial ? certify_element(net.poles, options) : certify_element(net, options);
  if (own.valid != Certainty::Holds) return;
  // short bounds on the safe side (exact/bits.hpp), never weaker than the inherited ones
  if (own.sj_lower && (!child.sj_lower || *own.sj_lower > *child.sj_lower))
    child.sj_lower = short_lower_bound(*own.sj_lower, child.sj_lower);
  if (own.mips_upper && (!child.mips_upper || *own.mips_upper < *child.mips_upper))
    child.mips_upper = short_upper_bound(*own.mips_upper, child.mips_upper);
}

// The four children of element t, poles and weights (for a rational mesh the sub-triangles
// of midpoint_split's numbering, taken on the homogeneous net: exact restrictions again).
std::array<RationalBezierTriangle, 4> children_of(const Mesh& mesh, bool rational, std::size_t t) {
  std::array<RationalBezierTriangle, 4> out;
  if (!rational) {
    const std::array<BezierTriangle, 4> c = midpoint_split(mesh.element(t));
    for (std::size_t k = 0; k < 4; ++k) out[k] = with_unit_weights(c[k]);
    return out;
  }
  const RationalBezierTriangle e = mesh.rational_element(t);
  const std::array<Bary, 3> whole{bary_corner(0), bary_corner(1), bary_corner(2)};
  for (int k = 0; k < 4; ++k) out[static_cast<std::size_t>(k)] = subtriangle(e, midpoint_child_corners(whole, k));
  return out;
}

// The input parameter where a curve edge's own parameter is 1/2. The edge is its input
// curve a on [t0, t1] up to a Möbius map, e(s) = a(phi(s)) with phi(s) = rho s / ((1 - s) +
// rho s) (rational_curve.hpp), so e'(0) = rho a'(0) and phi(1/2) = rho / (1 + rho); rho = 1
// where neither is rational (the edge is the elevated restriction itself).
Rational edge_midpoint(const Mesh& mesh, bool rational, const CurveEdge& ce, const CurveInput* input) {
  const Rational half_way = (ce.t0 + ce.t1) / 2;
  if (!rational && (!input || !input->curves.at(ce.curve).is_rational())) return half_way;
  if (!input) throw InputError("refine_uniformly: a rational mesh needs its input curves (curve_edges parameters)");
  const Point2 e0 = derivative_at(edge_curve(mesh.rational_element(ce.triangle), ce.edge), Rational(0));
  const Point2 a0 = derivative_at(restrict_to(input->curves.at(ce.curve).rational(), ce.t0, ce.t1), Rational(0));
  const Rational rho = a0.x != 0 ? e0.x / a0.x : e0.y / a0.y;
  if (rho.sign() <= 0) throw InputError("refine_uniformly: a curve_edge runs against its input curve");
  return ce.t0 + rho / (1 + rho) * (ce.t1 - ce.t0);
}

Mesh split_once(const Mesh& mesh, const CurveInput* input, int depth) {
  Mesh out;
  out.order = mesh.order;
  out.params = mesh.params;
  out.provenance = mesh.provenance;
  const bool rational = mesh.is_rational();  // a scan of the weights: once, not per element
  std::map<Point2, std::size_t> index;
  std::vector<Rational> weights;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const RationalBezierTriangle& c : children_of(mesh, rational, t)) {
      MeshElement e = mesh.triangles[t];
      e.nodes.clear();
      for (std::size_t g = 0; g < c.poles.net.size(); ++g) {
        const auto [it, fresh] = index.emplace(c.poles.net[g], out.points.size());
        if (fresh) {
          out.points.push_back(c.poles.net[g]);
          weights.push_back(c.weights.net[g]);
        } else if (weights[it->second] != c.weights.net[g]) {
          throw std::logic_error("refine_uniformly: two children give one point two weights");
        }
        e.nodes.push_back(it->second);
      }
      certify_child(e, c, depth);
      e.angle_lower = smallest_corner_angle_cot(c.poles);  // new corners inside: their own angles
      if (e.angle_lower) e.angle_lower = short_upper_bound(*e.angle_lower);
      out.triangles.push_back(std::move(e));
    }
  }
  if (rational) out.point_weights = std::move(weights);
  for (const CurveEdge& ce : mesh.curve_edges) {
    const Rational tm = edge_midpoint(mesh, rational, ce, input);
    const std::size_t first = 4 * ce.triangle;
    out.curve_edges.push_back({ce.curve, ce.t0, tm, first + static_cast<std::size_t>(ce.edge), ce.edge});
    out.curve_edges.push_back({ce.curve, tm, ce.t1, first + static_cast<std::size_t>((ce.edge + 1) % 3), ce.edge});
  }
  return out;
}

}  // namespace

Mesh refine_uniformly(const Mesh& mesh, int times, std::size_t max_elements, int quality_depth,
                      const CurveInput* input) {
  std::size_t count = mesh.triangles.size();
  for (int k = 0; k < times; ++k) {
    if (count > max_elements / 4)
      throw LimitError("--refine " + std::to_string(times) + " would give " + std::to_string(count) + " x 4^" +
                           std::to_string(times - k) + " elements, above --max-elements " + std::to_string(max_elements),
                       "--max-elements");
    count *= 4;
  }
  Mesh m = mesh;
  for (int k = 0; k < times; ++k) m = split_once(m, input, quality_depth);
  return m;
}

}  // namespace certmesh::pipeline
