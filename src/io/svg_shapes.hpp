// src/io/svg_shapes.hpp — (internal to io) the geometry of one SVG shape element in its user
// space (before transforms): <path d>, <polygon>/<polyline points>, <line>, <rect> (rounded
// corners), <circle>, <ellipse>, as in SVG 2 Sec. 9 "equivalent path".
//
// Arcs (rounded corners, circles, ellipses, path A) are converted exactly to rational
// quadratics (svg_path.hpp), or approximated by cubics with arcs_to_cubics (svg_input.hpp). Zero radii or sizes render nothing (an empty
// result). A <polyline>'s open end is listed in PathSegments::open (filling closes it).
#pragma once

#include "svg_path.hpp"
#include "svg_xml.hpp"

#include "certmesh/exact/error.hpp"

#include <string>

namespace certmesh::io::svg_detail {

bool is_shape(const std::string& name);

// `what` names the element in messages; `site` is attached to every InputError.
PathSegments shape_segments(const XmlTag& tag, const std::string& name, const std::string& what,
                            const ErrorSite& site, bool arcs_to_cubics);

}  // namespace certmesh::io::svg_detail
