// certmesh/verify/line_conformity.hpp — whether the line elements of a Lagrange mesh file
// (Gmsh MSH) lie on the input curves, given that the file's coordinates are binary64
// roundings of exact points, so exact equality with a curve is out of reach.
//
// The rule, decided exactly (bezier/curve_box.hpp, exact/binary64.hpp):
//  - Cell of a node: the closed box, per coordinate, of the reals whose nearest binary64 is
//    the node's binary64 (the nearest binary64 of the decimal in the file): half an ulp on
//    each side (ties included). A node is on curve c when some point c(t) lies in its cell,
//    i.e. the node is a correct rounding of a point of the curve.
//  - A line element of order n, nodes p_0 .. p_n in parameter order (Lagrange nodes at
//    s = k/n), conforms to c when there are t_0 < t_1 < ... < t_n (or > throughout) with
//    c(t_k) in cell(p_k). Each node's cell is located on c by subdivision; the enclosures
//    of consecutive nodes must be disjoint and ordered, else the element does not conform
//    (undecided: the subdivision depth ran out, reported apart and also a failure).
//  - A curve is covered when its conforming line elements, sorted by parameter, form one
//    chain: the first starts at a node whose cell holds c(0), the last ends at one whose
//    cell holds c(1), and each ends at the node (the same binary64 pair, the same
//    parameter enclosure) where the next one starts. A missing element is a gap; two
//    elements over the same parameters overlap. Where a curve's own lines leave it
//    uncovered, conforming lines naming other curves may complete the chain (MSH 2.2 puts
//    an edge on coinciding input curves in the lowest curve's group only).
//  - Each line element names its curves (Gmsh physical groups "curve c ..."): a line that
//    names none, a curve not in the input, or that is no edge of a triangle (exact Bernstein
//    nets equal, in either direction) fails.
//  - Element edges on the boundary (used by one triangle) must be line elements, except
//    straight edges on the side of the mesh's bounding box (the padded box of `mesh --box`
//    bounds the domain there, not an input curve).
//
//   c(0)          c(1)      line elements of curve c, nodes in their cells:
//    [*]--*--*--[*]--*--*--[*]      [*] shared end nodes, chained end to end
#pragma once

#include "certmesh/model/curve_input.hpp"
#include "certmesh/model/mesh.hpp"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace certmesh::verify {

struct LineElement {
  std::string name;                 // for messages, e.g. "line element 17 (line 230)"
  std::vector<std::size_t> curves;  // input curves it lies on, as the file says
  BezierCurve curve;                // exact Bernstein form of its Lagrange nodes, first to second node
};

struct CurveLines {
  std::size_t curve = 0;
  std::size_t lines = 0, conforming = 0;  // line elements naming this curve; of those, conforming
  bool required = true;                   // its cover is asked (VerifyOptions::curves_not_required)
  bool covered = false;                   // one chain of conforming lines from c(0) to c(1)
};

struct LineConformity {
  std::size_t conforming = 0;    // (line, curve) pairs
  std::size_t failed = 0;        // (line, curve) pairs proven off the curve or out of order
  std::size_t undecided = 0;     // (line, curve) pairs left undecided at the depth limit
  std::size_t unattributed = 0;  // lines naming no input curve (or one not in the input)
  std::size_t not_element_edges = 0;     // lines that are no edge of any triangle
  std::size_t boundary_on_lines = 0;     // boundary element edges that are line elements
  std::size_t boundary_on_box = 0;       // straight boundary edges on the bounding box
  std::size_t boundary_off = 0;          // other boundary edges (fail)
  std::size_t uncovered_curves = 0;      // required curves not covered
  std::vector<CurveLines> per_curve;     // one per input curve
  std::vector<std::string> problems;     // the first 20, in words

  bool conforming_all() const {
    return failed + undecided + unattributed + not_element_edges + boundary_off + uncovered_curves == 0;
  }
};

// boundary_edges: the (triangle, local edge) pairs used by one element only
// (EdgeConformity::boundary_edges). max_depth: subdivision levels per node search.
LineConformity check_line_elements(const Mesh& mesh, const std::vector<std::pair<std::size_t, int>>& boundary_edges,
                                   const std::vector<LineElement>& lines, const CurveInput& input,
                                   const std::vector<bool>& not_required, int max_depth);

}  // namespace certmesh::verify
