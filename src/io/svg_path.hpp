// src/io/svg_path.hpp — (internal to io) SVG path data and arc approximation.
//
// Segments are produced in user space (before transforms), in order, as Bézier curves of
// degree 1, 2 or 3; zero-length segments are dropped (counted). Subpaths not closed by Z
// (whose end differs from their start) are listed: filling closes them with a straight
// line (SVG 2 Sec. 13.2, "fill": open subpaths are filled as if closed), see
// close_open_subpaths. Arcs follow svg_input.hpp: without arcs_to_cubics they are converted
// exactly into rational quadratic pieces of at most 90 degrees (when their centre is
// rational; refused otherwise), with it into cubic pieces of at most 90 degrees whose end
// points are exactly the arc's end points.
//
// Exact arc piece on the unit circle from p to q (angle theta <= 90 degrees): the middle
// pole is the intersection of the end tangents, (p + q) / (1 + p.q), the weights are
// (1, 1, 1/k) with k = cos^2(theta/2) = (1 + p.q) / 2, so w_1^2 / (w_0 w_2) = k (the circle's
// conic invariant); a quarter circle is (1,0), (1,1), (0,1) with weights (1, 1, 2). An
// ellipse is the affine image of the circle: the same weights, the poles mapped.
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/exact/error.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace certmesh::io::svg_detail {

struct OpenSubpath {
  std::size_t end;  // index in segments just after the subpath's last segment
  Point2 last, first;
};

struct PathSegments {
  std::vector<BezierCurve> segments;
  std::vector<std::vector<Rational>> weights;  // parallel to segments: empty = polynomial
  std::vector<OpenSubpath> open;  // in order
  std::size_t dropped_zero_length = 0;
  std::size_t approximated_arcs = 0;
};

// Inserts the straight closing segment of every open subpath after its last segment;
// returns how many were added.
std::size_t close_open_subpaths(PathSegments& path);

// Appends a segment unless all its poles are equal (then counts it as dropped); `weights`
// (one per pole, > 0) makes it a rational segment.
void add_segment(PathSegments& out, BezierCurve c, std::vector<Rational> weights = {});

// `what` names the element in messages, e.g. `<path id="a"> (line 4) attribute d`; `site`
// is attached to every InputError.
PathSegments parse_path_data(std::string_view d, const std::string& what, bool arcs_to_cubics,
                             const ErrorSite& site = {});

// The SVG elliptical arc from `from` to `to` (spec F.6.5 parameters; rotation in degrees),
// appended as exact rational quadratic pieces (exact = true; InputError naming `what` when
// the centre or the radius scale is irrational, suggesting --arcs-to-cubics) or as cubic
// pieces (exact = false, the --arcs-to-cubics approximation).
void append_arc(PathSegments& out, const Point2& from, Rational rx, Rational ry,
                const Rational& rotation_degrees, bool large_arc, bool sweep, const Point2& to,
                const std::string& what, const ErrorSite& site = {}, bool exact = false);

// A quarter of an axis-aligned ellipse from p to q whose bounding corner is `corner`
// (handles kappa * (corner - end)); used for circles, ellipses and rounded rectangles.
BezierCurve quarter_arc(const Point2& p, const Point2& corner, const Point2& q);

// The same quarter exactly: poles p, corner, q with weights (1, 1, 2), appended to `out`.
void add_exact_quarter_arc(PathSegments& out, const Point2& p, const Point2& corner, const Point2& q);

}  // namespace certmesh::io::svg_detail
