// src/io/svg_notes.hpp — (internal to io) what the SVG reader used, skipped and ignored,
// counted while walking and said in a few lines (SvgReadResult::notes), one line per kind:
//   used 3 filled elements (2 nonzero, 1 evenodd) and 1 stroke-only element as feature curves
//   skipped 2 shapes in <defs> (drawn only through <use>), 1 hidden (visibility), ...
//   ignored 1 <text>, 2 <image>
//   ignored clip-path on 3 elements (the shapes are used without these effects)
//   ignored CSS: 1 selector (e.g. `a:hover`; ...), 1 @media rule, 4 declarations of
//     properties that do not decide the domain (font-size, ...)
// plus the approximation, closing and zero-length lines.
#pragma once

#include "svg_css.hpp"
#include "svg_style.hpp"

#include <map>
#include <string>
#include <vector>

namespace certmesh::io::svg_detail {

struct SvgCounts {
  std::size_t filled_nonzero = 0, filled_evenodd = 0, stroke_only = 0, instanced = 0;
  std::map<std::string, std::size_t> skipped_in;  // "<defs>" -> shapes not drawn
  std::size_t hidden = 0, display_none = 0, opacity_zero = 0, unpainted = 0, empty = 0;
  std::size_t use_missing = 0, use_external = 0, use_undrawable = 0;
  std::map<std::string, std::size_t> ignored_elements;  // "<text>" -> count
  std::size_t ignored_style_elements = 0;                // <style type="..."> not CSS
  std::size_t closed_subpaths = 0, dropped_zero_length = 0, approximated_arcs = 0;
};

std::vector<std::string> svg_notes(const SvgCounts& counts, const StyleSheet& sheet, const StyleResolver& styles);

}  // namespace certmesh::io::svg_detail
