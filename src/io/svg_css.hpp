// src/io/svg_css.hpp — (internal to io) the part of CSS syntax that SVG drawings use for
// styling: declaration lists (style="..." and rule blocks) and style sheets (<style>).
//
// Declarations (CSS Syntax 3, simplified): "name: value [!important]" separated by ';'
// (not inside parentheses or quotes); names are lower-cased, values trimmed; comments
// /* */ removed; a declaration without ':' is dropped (counted).
// Style sheets: rules "selector-list { declarations }"; at-rules (@media, @import,
// @font-face...) are skipped whole and counted by name; HTML comment markers <!-- -->
// are ignored.
// Selectors read: compound selectors of a type (`path`) or `*`, classes (`.a.b`) and ids
// (`#x`), joined by the descendant (whitespace) and child (`>`) combinators, in comma
// lists. Others (attribute selectors, pseudo-classes and pseudo-elements, `+` and `~`,
// namespaces, escapes) are skipped one selector at a time, counted with an example.
// Specificity (ids, classes, types) as in Selectors 4 Sec. 16.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace certmesh::io::svg_detail {

struct CssDeclaration {
  std::string property;  // lower case
  std::string value;     // trimmed, without "!important"
  bool important = false;
};

// `malformed` (optional) counts the dropped declarations.
std::vector<CssDeclaration> parse_declarations(std::string_view text, std::size_t* malformed = nullptr);

struct CssCompound {
  std::string type;  // element name, or empty for any (`*` or none written)
  std::vector<std::string> classes, ids;
};

struct CssSelector {
  std::vector<CssCompound> compounds;  // left to right
  std::vector<char> combinators;       // between compounds k and k+1: ' ' descendant, '>' child
  std::array<int, 3> specificity{};    // ids, classes, types
  std::string text;                    // as written, for messages
};

struct CssRule {
  CssSelector selector;  // one selector of the rule's list (a list gives several rules)
  std::vector<CssDeclaration> declarations;
  std::size_t order = 0;  // position in the document's style sheets
  int line = 0;           // line of the <style> element
};

struct StyleSheet {
  std::vector<CssRule> rules;
  std::map<std::string, std::size_t> skipped_at_rules;  // "@media" -> count
  std::size_t skipped_selectors = 0;
  std::string skipped_example;                          // the first skipped selector
  std::size_t malformed_declarations = 0;
  std::map<std::string, std::size_t> declared;  // property -> declarations in the sheets
};

// Appends the rules of one <style> element's text (from line `line`).
void parse_style_sheet(std::string_view text, int line, StyleSheet& sheet);

// An element as selectors see it.
struct CssElement {
  const std::string* name = nullptr;     // local name
  const std::string* id = nullptr;       // may be null
  const std::string* classes = nullptr;  // class attribute (whitespace-separated), may be null
};

// Does `selector` match chain.back(), with chain[0..] its ancestors from the outermost?
bool matches(const CssSelector& selector, const std::vector<CssElement>& chain);

}  // namespace certmesh::io::svg_detail
