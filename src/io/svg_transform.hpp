// src/io/svg_transform.hpp — (internal to io) SVG coordinate systems, exactly: affine maps,
// the transform attribute and CSS property, and the viewBox mapping of <svg>/<symbol>.
//
// Affine{a, b, c, d, e, f} is SVG's matrix(a b c d e f): x' = a x + c y + e, y' = b x + d y + f.
// A list "A B C" is the product A * B * C (C applies first), as in the SVG spec.
//
// Two syntaxes (CSS Transforms 1, Sec. 7 "SVG syntax" and Sec. 9 "the transform property"):
//   Attribute: matrix, translate, scale, rotate(a [cx cy]), skewX, skewY with plain numbers;
//     arguments separated by one comma-wsp (a comma with optional spaces, or spaces), no
//     leading or trailing comma inside the parentheses ("scale(2,)" is an error); functions
//     separated by whitespace and commas, none before the first or after the last.
//   Css (style="transform: ..." and <style> rules): the same functions, names in any case,
//     plus translateX/Y, scaleX/Y and skew(ax [, ay]); lengths unitless or px, angles
//     unitless (degrees), deg, grad or turn, scale factors numbers or percentages. Percent
//     translations (they depend on a reference box) and rad (an irrational number of
//     degrees unless zero) are refused, as are 3D functions.
// Both accept "none" (the identity). Everything must stay rational: rotations by multiples
// of 90 degrees, skews by multiples of 45 degrees (tangent 0, 1 or -1); anything else, and a
// singular result, is an InputError naming the element (`what`) with `site`.
#pragma once

#include "certmesh/exact/error.hpp"
#include "certmesh/geom/point.hpp"

#include <string>

namespace certmesh::io::svg_detail {

struct Affine {
  Rational a{1}, b{0}, c{0}, d{1}, e{0}, f{0};
  Point2 apply(const Point2& p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  // (*this) after `r`: first r, then this.
  Affine then_inner(const Affine& r) const {
    return {a * r.a + c * r.b, b * r.a + d * r.b, a * r.c + c * r.d, b * r.c + d * r.d,
            a * r.e + c * r.f + e, b * r.e + d * r.f + f};
  }
  static Affine translation(const Rational& x, const Rational& y) { return {1, 0, 0, 1, x, y}; }
  bool is_identity() const { return a == 1 && b == 0 && c == 0 && d == 1 && e == 0 && f == 0; }
};

enum class TransformSyntax { Attribute, Css };

// `what` names the attribute or declaration in messages, e.g.
// `t.svg:4: <path id="leaf"> attribute transform`.
Affine parse_transform(const std::string& text, TransformSyntax syntax, const std::string& what,
                       const ErrorSite& site);

// The viewBox of an <svg> or an instanced <symbol> (SVG 2 Sec. 8.2 and 8.3, "equivalent
// transform"): the box `view_box` ("min-x min-y width height") fitted into the viewport
// x, y, width, height by preserve_aspect_ratio ("[defer] none | x{Min,Mid,Max}Y{Min,Mid,Max}
// [meet | slice]", empty: xMidYMid meet). Clipping to the viewport is not applied. A viewBox
// of zero width or height is read (the caller skips the element: it is not rendered);
// negative sizes are an InputError.
struct ViewBox {
  Rational x, y, width, height;
};
ViewBox parse_view_box(const std::string& text, const std::string& what, const ErrorSite& site);  // what: the attribute
Affine view_box_transform(const ViewBox& box, const std::string& preserve_aspect_ratio, const Rational& x,
                          const Rational& y, const Rational& width, const Rational& height,
                          const std::string& what, const ErrorSite& site);

}  // namespace certmesh::io::svg_detail
