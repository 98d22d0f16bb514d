// certmesh/io/svg_input.hpp — SVG drawings as input curves, one contour group per drawn shape.
//
// What is read (everything exact: decimals of the file are read as written, "0.1" = 1/10):
//   <path d>     M L H V C S Q T Z, absolute and relative, implicit repeats ("M 0 0 1 1"
//                is M then L), numbers "1.5e-3", "-.5.5" (= -0.5 0.5), commas/whitespace;
//   <polygon points>, <polyline points>, <line x1 y1 x2 y2>, <rect x y width height>;
//   transform on any element, as attribute or CSS property: matrix, translate, scale,
//   rotate(a [cx cy]) with a a multiple of 90 degrees, skewX/skewY by a multiple of 45 degrees
//   (tan in {0, 1, -1}), in CSS also translateX/Y, scaleX/Y, skew and the units px, deg, grad,
//   turn (src/io/svg_transform.hpp); nested elements compose (parent * child). Anything
//   irrational is an InputError naming the element, e.g. rotate(33); so is a trailing comma
//   in the arguments ("scale(2,)").
//   <use href="#id"> (or xlink:href) with x, y, transform, also of a <symbol> (viewBox,
//   preserveAspectRatio, the <use>'s width and height); nested <svg> with x, y, viewBox.
// Which shapes are drawn, and how, follows the computed style (src/io/svg_style.hpp): the
// cascade of presentation attributes, <style> rules (selectors: type, *, .class, #id, the
// descendant and child combinators, comma lists; src/io/svg_css.hpp) and style attributes,
// with inheritance, for fill, fill-rule, fill-opacity, stroke, stroke-opacity, stroke-width,
// display, visibility, opacity and transform.
//   filled shape (fill paints): a ContourGroup with filled = true and its fill-rule
//     (nonzero by default); its open subpaths are closed by a straight segment, as filling
//     does (a <polyline> too; a <line> is never filled);
//   stroke-only shape (fill none or fully transparent, stroke paints): filled = false, its
//     curves are feature curves;
//   skipped with a note: shapes that paint neither; display none, opacity 0 (with their
//     subtrees), visibility hidden; shapes inside <defs>, <clipPath>, <mask>, <symbol>,
//     <marker>, <pattern> not drawn through <use>; <use> of a missing or external target.
// Ignored with a note (one line per kind, with counts): <text>, <image>, <foreignObject>,
// unknown elements, clip-path/mask/filter/markers (shapes are used unclipped), CSS
// selectors and at-rules not read, var(), other CSS properties; foreign elements
// (inkscape:*, sodipodi:*), metadata, title, desc, script silently.
// Not polynomial: path arcs A/a, <circle>, <ellipse>, <rect> with rx/ry. By default they are
// converted EXACTLY into rational quadratic Bézier curves (InputCurve::weights; the meshing
// pipeline refuses those for now, model/curve_input.hpp): circles, ellipses and rounded
// corners as quarter arcs (p, corner, q) with weights (1, 1, 2); path arcs split at the
// ellipse's axis points, each piece p -> q with the end tangents' intersection as middle pole
// and weights (1, 1, 2 / (1 + cos theta)) in the unit-circle frame (src/io/svg_path.hpp),
// refused by name when the centre (spec F.6.5) or the radius scale is irrational. Transforms
// are affine, so they map the poles and keep the weights: the result is exact after any
// transform. With SvgOptions::arcs_to_cubics they become cubic Béziers with rational
// control points instead, and SvgReadResult::approximated is set:
//   circles, ellipses, rounded corners: quarter arcs, handles kappa = 0.55228475 exactly
//     (4/3 (sqrt2 - 1) = 0.5522847498..., radial error about 2.7e-4 of the radius);
//   path arcs: the SVG endpoint-to-centre conversion (spec F.6.5) with the square root
//     replaced by a 2^-48-close rational when it is not exact, x-axis-rotation a multiple of
//     90 degrees (any rotation when rx = ry), split at the ellipse's axis points into pieces
//     of at most 90 degrees, handle 4/3 tan(theta/4) rounded to 2^-40; the arc's end points
//     stay exactly the path's points (curves still join exactly).
// Malformed XML is refused with the line (src/io/svg_xml.hpp), also a second root element and
// text after the root.
//
// Coordinates are kept as written: SVG's y axis points down, ours up, so the drawing is
// mirrored, which does not matter to the mesher (orientation is recomputed) and keeps
// numbers identical to the file. The root's viewBox and width/height are not applied (they
// only size percentages). Each segment becomes one InputCurve (degree 1, 2 or 3) in document
// order (a <use> copy where the <use> is), id = its index, source_line = the line of its
// element, group = its shape's ContourGroup. A subpath closed with Z gets a closing line
// segment when its last point differs from its first.
//
// Overlaps and self-intersections are common in real drawings: svg_intersection_report
// names the elements whose curves cross (bezier/curve_intersection.hpp), so that a refusal
// by the mesher's validation can be traced to the drawing.
#pragma once

#include "certmesh/model/curve_input.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace certmesh::io {

struct SvgOptions {
  bool arcs_to_cubics = false;  // approximate arcs/circles/ellipses/rounded rects by cubics (else exact rational)
};

struct SvgReadResult {
  CurveInput curves;
  bool approximated = false;          // some arc was replaced by cubics (the domain differs)
  std::vector<std::string> notes;     // what was used, skipped, ignored, approximated: one line per kind
  std::vector<std::string> labels;    // per curve: its element, e.g. `<path id="leaf"> (line 7)`
};

SvgReadResult parse_svg(std::string_view text, const std::string& source_name,
                        const SvgOptions& options = {});
SvgReadResult read_svg(const std::string& path, const SvgOptions& options = {});

// The curves only (for `certmesh mesh drawing.svg`).
CurveInput read_svg_curves(const std::string& path, const SvgOptions& options = {});

// One line per pair of elements whose curves intersect other than at shared end points
// (and per self-intersecting curve), with an approximate location; empty when none.
// Undecided pairs (depth limit, tangent joints) are listed as such. At most max_lines.
std::vector<std::string> svg_intersection_report(const SvgReadResult& svg, std::size_t max_lines = 50);
// The same naming curves by index and source line (no element labels known).
std::vector<std::string> svg_intersection_report(const CurveInput& curves, std::size_t max_lines = 50);

}  // namespace certmesh::io
