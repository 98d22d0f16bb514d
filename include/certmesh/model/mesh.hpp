// certmesh/model/mesh.hpp — the output: a mesh of order-n Bézier triangles.
//
// Mirrors the exact mesh JSON of FORMATS.md: shared control points stored once,
// each element references its (n+1)(n+2)/2 control points in the Bézier-triangle
// order of bezier/triangle.hpp (corners v0, v1, v2 counter-clockwise).
// curve_edges lists element edges lying on input curves: local edge l runs from
// v_l to v_{(l+1) mod 3}; its control points equal input curve `curve` restricted
// to [t0, t1] (t0 > t1 when the edge runs against the curve).
//
// Rational elements (README "Rational curves"): point_weights holds one weight > 0 per
// point, so an element is the rational Bézier triangle of its nodes' points and weights
// (bezier/rational_triangle.hpp). Weights are per point, not per element node: nodes are
// shared, and two elements sharing an edge reproduce the same rational edge curve only if
// they agree on its weights too, which per-point storage makes true by construction.
// Empty: every weight 1 (a polynomial mesh; the mesher writes weights only for domains with
// rational curves, README "Rational curves").
#pragma once

#include "certmesh/bezier/rational_triangle.hpp"
#include "certmesh/bezier/triangle.hpp"

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace certmesh {

enum class ElementTag { Corner, Curve, Free };

const char* to_string(ElementTag tag);                       // "corner", "curve", "free"
std::optional<ElementTag> element_tag_from_string(const std::string& s);

struct MeshElement {
  std::vector<std::size_t> nodes;       // indices into Mesh::points
  ElementTag tag = ElementTag::Free;
  int region = 0;
  std::optional<Rational> sj_lower;     // certified scaled Jacobian lower bound
  std::optional<Rational> mips_upper;   // certified MIPS upper bound (vs equilateral)
  // In a corner sharper than phi where MIPS <= mu cannot be guaranteed (paper Sec. 5.4.1):
  // the only elements exempt from mu (FORMATS.md "sharp_corner").
  bool sharp_corner = false;
  // cot of the element's smallest interior corner angle (bezier/corner_angles.hpp): the angle
  // is >= arccot(angle_lower), in (0°, 180°); the mesher writes the exact value, or above
  // 1024 bits a 64-bit dyadic rounded up (exact/bits.hpp short_upper_bound). nullopt:
  // not claimed (files of older writers, or a corner without an interior angle).
  std::optional<Rational> angle_lower;
};

struct CurveEdge {
  std::size_t curve = 0;   // index in the input curve array
  Rational t0, t1;
  std::size_t triangle = 0;
  int edge = 0;            // local edge 0, 1, 2
};

struct Mesh {
  int order = 1;
  std::vector<Point2> points;
  std::vector<Rational> point_weights;  // one per point, each > 0; empty: all 1
  std::vector<MeshElement> triangles;
  std::vector<CurveEdge> curve_edges;
  // Free-form, deterministic (sorted) key/values: "mu", "rho", "tan_phi", "lambda".
  std::map<std::string, std::string> params;
  // Whether the elements' sharp_corner flags were recorded: true for every mesh the mesher
  // makes and every file that has them; false for the exact JSON of older writers (no flag),
  // whose corner elements were all exempt from mu: verify treats them so (verify_mesh.hpp).
  bool sharp_corner_known = true;
  // Provenance (FORMATS.md): certmesh version, input name and sha256, options.
  std::map<std::string, std::string> provenance;

  BezierTriangle element(std::size_t t) const;  // the control net of triangle t (poles only)
  // Some weight differs from 1: the elements are rational (rational_element).
  bool is_rational() const;
  // Triangle t with its nodes' weights (all 1 when point_weights is empty).
  RationalBezierTriangle rational_element(std::size_t t) const;

  // Topology first (order >= 1, node counts of the order, node indices in range, each
  // point stored once, point_weights empty or one > 0 per point, curve_edges naming existing element edges with t0 != t1, both in
  // [0, 1]), then geometry (every element's corners counter-clockwise). Empty when valid,
  // else what is wrong. Certification and conformity are verify/'s job.
  std::string is_valid() const;
};

}  // namespace certmesh
