// src/io/svg_walk.hpp — (internal to io) walks an SVG document as a renderer would and
// collects the curves of what it draws, one contour group per drawn shape.
//
// Rendered: the root <svg> and everything below it except never-rendered containers
// (<defs>, <clipPath>, <mask>, <symbol>, <marker>, <pattern>, gradients, <filter>; their
// shapes are drawn only through <use>), <text>, <image>, <foreignObject>, foreign-namespace
// elements (inkscape:*, sodipodi:*), and elements whose computed style (svg_style.hpp) hides
// them: display none, opacity 0 (with their subtrees), visibility hidden.
// Containers: <g>, <a>, nested <svg> (x, y and viewBox), <switch> (its first child without
// requiredExtensions, as no extension is supported; systemLanguage is taken to match). <use href="#id"> (or xlink:href) draws a copy of the element as
// its child (SVG 2 Sec. 5.6): transform, then translate(x, y); the copy inherits from the
// <use>, selectors match it as in its own subtree (not through the <use>); a <symbol> or
// <svg> gets the viewport of the <use>'s width and height (viewBox, preserveAspectRatio;
// percentages of the enclosing viewport, which the root's viewBox or size gives).
// Refused (InputError with line): a <use> that refers to itself (also through other
// <use>s), more than 100000 elements drawn through <use>, nesting deeper than 1000.
// Not rendered, with a note: a <use> whose target is missing, in another file, or not
// drawable (a gradient...).
//
// Style sheets: every <style> element (anywhere, also in <defs>) of type text/css or none, in
// document order; its media attribute is not evaluated.
//
// Each drawn shape becomes one ContourGroup: filled when its fill paints (never for <line>),
// by its fill-rule; stroke-only (filled = false, feature curves) when only its stroke paints;
// a shape that paints neither is skipped. The open subpaths of a filled shape get their
// closing straight segment (filling closes them, svg_path.hpp). Curves are in document order,
// copies of <use> where the <use> is.
#pragma once

#include "certmesh/io/svg_input.hpp"

#include <string>
#include <string_view>

namespace certmesh::io::svg_detail {

// The curves, groups, labels and notes of the drawing (no check that there are curves).
SvgReadResult walk_svg(std::string_view text, const std::string& source, const SvgOptions& options);

}  // namespace certmesh::io::svg_detail
