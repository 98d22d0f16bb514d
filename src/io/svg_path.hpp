// src/io/svg_path.hpp — (internal to io) SVG path data and arc approximation.
//
// Segments are produced in user space (before transforms), in order, as Bézier curves of
// degree 1, 2 or 3; zero-length segments are dropped (counted). Arcs follow svg_input.hpp:
// refused unless arcs_to_cubics, then cubic pieces of at most 90 degrees whose end points
// are exactly the arc's end points.
#pragma once

#include "certmesh/bezier/curve.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace certmesh::io::svg_detail {

struct PathSegments {
  std::vector<BezierCurve> segments;
  std::size_t dropped_zero_length = 0;
  std::size_t approximated_arcs = 0;
};

// Appends a segment unless all its poles are equal (then counts it as dropped).
void add_segment(PathSegments& out, BezierCurve c);

// `what` names the element in messages, e.g. `<path id="a"> (line 4) attribute d`.
PathSegments parse_path_data(std::string_view d, const std::string& what, bool arcs_to_cubics);

// The SVG elliptical arc from `from` to `to` (spec F.6.5 parameters; rotation in degrees),
// appended as cubic pieces. Requires arcs_to_cubics to have been checked by the caller.
void append_arc(PathSegments& out, const Point2& from, Rational rx, Rational ry,
                const Rational& rotation_degrees, bool large_arc, bool sweep, const Point2& to,
                const std::string& what);

// A quarter of an axis-aligned ellipse from p to q whose bounding corner is `corner`
// (handles kappa * (corner - end)); used for circles, ellipses and rounded rectangles.
BezierCurve quarter_arc(const Point2& p, const Point2& corner, const Point2& q);

}  // namespace certmesh::io::svg_detail
