// certmesh/io/svg_picture.hpp — SVG pictures of meshes and of quality histograms.
//
// Mesh pictures draw every element with its exact edges: an order-1 edge is a line 'L', an
// order-2 edge the exact quadratic 'Q', an order-3 edge the exact cubic 'C' (SVG's Bézier
// commands are the same Bernstein forms); higher orders are split into 4 pieces, and
// rational edges and curves (weights) into 8, each drawn as the cubic with the piece's
// exact end points and end tangents (for drawing only: within about 3e-5 of the radius on
// a quarter circle). Numbers are
// printed with to_decimal (9 significant digits). The y axis is flipped (SVG's points down)
// so that the picture looks like the math: a counter-clockwise element appears
// counter-clockwise. Layers, bottom to top: element fills with thin outlines, highlighted
// outlines (envelopes), input curves, legend text.
//
// Histograms (like the paper's Figs. 16-17): one panel per measure, bins on the x axis,
// grouped bars per series (e.g. corner / curve envelope / free), counts on a log scale
// (bar height proportional to log2(1 + count), computed exactly to 2^-16).
// Colours are "#rrggbb" strings; color_ramp gives green (t = 0) -> yellow -> red (t = 1).
#pragma once

#include "certmesh/model/curve_input.hpp"
#include "certmesh/model/mesh.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace certmesh::io {

struct MeshPicture {
  std::vector<std::string> fill;          // per element; empty string: light grey
  std::vector<std::string> highlight;     // per element outline colour; empty: none
  const CurveInput* curves = nullptr;     // drawn on top when given
  std::vector<std::string> legend;        // text lines, top left
  int digits = 9;
  int width_px = 900;
};

void write_mesh_picture(std::ostream& out, const Mesh& mesh, const MeshPicture& picture);

// t clamped to [0, 1]; green -> yellow -> red.
std::string color_ramp(const Rational& t);

struct HistogramPanel {
  std::string title;
  std::vector<std::string> bin_labels;          // one per bin (shown below the bars)
  std::vector<std::string> series;              // names, one colour each
  std::vector<std::string> colors;              // per series
  std::vector<std::vector<std::size_t>> counts;  // [series][bin]
};

void write_histogram_picture(std::ostream& out, const std::vector<HistogramPanel>& panels,
                             const std::string& title);

// log2(x) for x >= 1, within 2^-bits below the true value (exact integer arithmetic).
Rational log2_lower(const Integer& x, int bits = 16);

}  // namespace certmesh::io
