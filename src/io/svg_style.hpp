// src/io/svg_style.hpp — (internal to io) the computed style of an SVG element, as far as
// it decides which curves bound the domain: is the element rendered, is it filled (and by
// which rule) or only stroked, and its transform.
//
// The cascade (CSS Cascade 4 Sec. 6, SVG 2 Sec. 6.4 presentation attributes), per property:
//   important declarations beat normal ones; then the style attribute beats <style> rules,
//   which beat presentation attributes (fill="none"...); among rules the higher specificity,
//   then the later rule wins. A declaration whose value is not valid for its property is
//   dropped (the next one applies), as in CSS. inherit, initial and unset (revert = unset)
//   are understood. Inherited: fill, fill-rule, fill-opacity, stroke, stroke-opacity,
//   stroke-width, visibility; not inherited: display, opacity, transform.
// Values:
//   fill, stroke: none, transparent and colours of alpha 0 (#rgba, #rrggbbaa, rgba(), hsla(),
//     "/ 0") paint nothing; every other value (named colours, currentColor, url(#paint)...)
//     paints. fill-opacity, stroke-opacity 0 (or 0%) and stroke-width 0 paint nothing.
//   display: none hides the element and its subtree; visibility: hidden or collapse hides
//     the element (a descendant may be visible again); opacity 0 on an element hides its
//     subtree (group opacity multiplies).
//   transform: the attribute grammar for the presentation attribute, the CSS grammar for
//     CSS (svg_transform.hpp); a CSS transform replaces the attribute, as the cascade says.
//     A transform that cannot be read is an InputError (never dropped: it moves curves), and
//     so are transform-origin other than 0 0 (top left) and transform-box other than
//     view-box on a transformed element.
// Refused in CSS (InputError): geometry properties of SVG 2 (d, x, y, width, height, cx,
// cy, r, rx, ry) on the shapes they apply to. Ignored and counted (notes): clip-path, mask,
// filter and markers (the shape is used unclipped and without markers), var() in a property
// that matters, and the declarations of all other CSS properties.
#pragma once

#include "svg_css.hpp"
#include "svg_transform.hpp"
#include "svg_xml.hpp"

#include "certmesh/model/curve_input.hpp"

#include <map>
#include <string>
#include <vector>

namespace certmesh::io::svg_detail {

struct ComputedStyle {
  // inherited
  bool fill_paint = true;  // initial: black
  bool fill_opacity_zero = false;
  FillRule fill_rule = FillRule::NonZero;
  bool stroke_paint = false;  // initial: none
  bool stroke_opacity_zero = false;
  bool stroke_width_zero = false;
  bool visible = true;
  // not inherited
  bool display_none = false;
  bool opacity_zero = false;
  Affine transform;
  bool origin_moved = false;  // transform-origin or transform-box not the default

  bool filled() const { return fill_paint && !fill_opacity_zero; }
  bool stroked() const { return stroke_paint && !stroke_opacity_zero && !stroke_width_zero; }
};

// Is the CSS property one that this reader applies, refuses or notes as an effect?
bool decides_domain(const std::string& property);

class StyleResolver {
 public:
  explicit StyleResolver(const StyleSheet& sheet) : sheet_(sheet) {}

  // `chain` is the element with its ancestors as selectors see them (chain.back() is the
  // element); `what` names it in messages (file and line are in `site`).
  ComputedStyle compute(const XmlTag& tag, const std::string& name, const std::vector<CssElement>& chain,
                        const ComputedStyle& parent, const std::string& what, const ErrorSite& site);

  // Counted for the notes: properties of style attributes ignored (name -> declarations;
  // those of <style> are in StyleSheet::declared), appearance effects ignored (clip-path,
  // mask, filter, markers -> elements), var() declarations.
  const std::map<std::string, std::size_t>& ignored_properties() const { return ignored_properties_; }
  const std::map<std::string, std::size_t>& ignored_effects() const { return ignored_effects_; }
  std::size_t ignored_var() const { return ignored_var_; }

 private:
  const StyleSheet& sheet_;
  std::map<std::string, std::size_t> ignored_properties_, ignored_effects_;
  std::size_t ignored_var_ = 0;
};

}  // namespace certmesh::io::svg_detail
