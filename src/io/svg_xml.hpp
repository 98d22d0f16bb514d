// src/io/svg_xml.hpp — (internal to io) the small part of XML that SVG drawings need, and the
// SVG number-list scanner shared by path data, points and transforms.
//
// XML: a flat sequence of start/end tags with attributes and line numbers; comments,
// processing instructions and DOCTYPE (with an internal subset) are skipped. The character
// data directly inside an element (text and CDATA) is kept in its start tag (`text`), for
// <style>. Attribute values are entity-decoded (&amp; &lt; &gt; &quot; &apos; &#N; &#xN;);
// in text, unknown entities are kept as written.
// Malformed markup is an InputError "NAME:LINE: ..." (ErrorSite file and line): unterminated
// tags or comments, unbalanced end tags, and what XML 1.0 (Sec. 2.1, "document") forbids
// around the root: a second root element, or text other than whitespace before or after it
// (a UTF-8 byte order mark at the start is allowed).
//
// Numbers (SVG 1.1 grammar): [+-] (digits [. digits*] | . digits) [(e|E) [+-] digits];
// a number ends where the grammar stops, so "-.5.5" is -0.5 then 0.5 and "1-2" is 1, -2.
// Separators are whitespace and at most one comma. Each number text is read exactly by
// parse_rational.
#pragma once

#include "certmesh/exact/error.hpp"
#include "certmesh/exact/number.hpp"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace certmesh::io::svg_detail {

struct XmlTag {
  enum class Kind { Start, End, Empty };  // <a ...>, </a>, <a .../>
  Kind kind = Kind::Start;
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  int line = 0;
  std::vector<int> attribute_lines;  // line of each attribute (parallel to attributes)
  std::string text;  // character data directly inside (Start tags only)

  const std::string* attribute(std::string_view key) const {
    for (const auto& [k, v] : attributes)
      if (k == key) return &v;
    return nullptr;
  }
};

// An attribute as messages name it: "WHAT attribute KEY", plus " (line N)" when it is on
// another line than its element (Inkscape writes one attribute per line), and the site
// with that line.
struct AttributeRef {
  std::string what;
  ErrorSite site;
};
AttributeRef attribute_ref(const XmlTag& tag, std::string_view key, const std::string& what, const ErrorSite& site);

// All tags of the document in order; checks that start and end tags balance.
std::vector<XmlTag> scan_xml(std::string_view text, const std::string& source_name);

class NumberScanner {
 public:
  // `what` names the attribute in messages (e.g. `<path> (line 3) attribute d`); `site`
  // is attached to every InputError thrown (file, line, element).
  NumberScanner(std::string_view text, std::string what, ErrorSite site = {})
      : s_(text), what_(std::move(what)), site_(std::move(site)) {}

  void skip_separators();     // whitespace, at most one comma, whitespace
  void skip_whitespace();
  bool at_end();              // after whitespace
  bool at_number();           // after separators: does a number start here?
  bool number_here() const;   // does a number start exactly here (nothing skipped)?
  char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }
  char take() { return pos_ < s_.size() ? s_[pos_++] : '\0'; }
  std::size_t position() const { return pos_; }
  Rational number();          // after separators; InputError when none
  bool flag();                // arc flags: a single '0' or '1'
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string_view s_;
  std::string what_;
  ErrorSite site_;
  std::size_t pos_ = 0;
};

// A plain number attribute (optionally followed by "px"); other units are an InputError.
Rational length_attribute(const std::string& text, const std::string& what, const ErrorSite& site = {});

}  // namespace certmesh::io::svg_detail
