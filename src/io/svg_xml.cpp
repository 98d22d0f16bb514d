// Implementation of src/io/svg_xml.hpp.
#include "svg_xml.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"

#include <algorithm>
#include <cctype>

namespace certmesh::io::svg_detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.' ||
         c == ':' || static_cast<unsigned char>(c) >= 0x80;
}

class XmlScanner {
 public:
  XmlScanner(std::string_view text, const std::string& source) : s_(text), source_(source) {}

  std::vector<XmlTag> run() {
    std::vector<XmlTag> tags;
    std::vector<std::size_t> open;  // indices into tags of the open start tags
    int root_end = 0;               // line where the root element ended (0: not yet)
    if (starts("\xEF\xBB\xBF")) pos_ = 3;  // a UTF-8 byte order mark is not text
    while (pos_ < s_.size()) {
      if (s_[pos_] != '<') {
        text(tags, open, root_end);
        continue;
      }
      if (starts("<!--")) skip_past("-->", "comment");
      else if (starts("<![CDATA[")) cdata(tags, open, root_end);
      else if (starts("<?")) skip_past("?>", "processing instruction");
      else if (starts("<!")) skip_declaration();
      else {
        XmlTag tag = read_tag();
        if (tag.kind != XmlTag::Kind::End && open.empty() && !tags.empty())
          fail(tag.line, "a second root element <" + tag.name + "> (the root element <" + tags.front().name +
                             "> of line " + std::to_string(tags.front().line) + " ended at line " +
                             std::to_string(root_end) + "); an XML document has exactly one");
        if (tag.kind == XmlTag::Kind::End) {
          if (open.empty()) fail(tag.line, "end tag </" + tag.name + "> without a start tag");
          const XmlTag& start = tags[open.back()];
          if (start.name != tag.name)
            fail(tag.line, "end tag </" + tag.name + "> does not match <" + start.name + "> of line " +
                               std::to_string(start.line));
          open.pop_back();
        }
        if (tag.kind == XmlTag::Kind::Start) open.push_back(tags.size());
        tags.push_back(std::move(tag));
        if (open.empty()) root_end = line_;
      }
    }
    if (!open.empty())
      fail(tags[open.back()].line, "element <" + tags[open.back()].name + "> is never closed");
    if (tags.empty()) fail(line_, "no XML elements (is this an SVG file?)");
    return tags;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError(source_ + ":" + std::to_string(line) + ": " + message,
                     file_site(source_, static_cast<std::size_t>(line)));
  }
  bool starts(std::string_view p) const { return s_.substr(pos_, p.size()) == p; }
  void advance(std::size_t n) {
    for (std::size_t k = 0; k < n && pos_ < s_.size(); ++k, ++pos_)
      if (s_[pos_] == '\n') ++line_;
  }
  // Character data up to the next '<': kept in the innermost open element; outside the
  // root only whitespace is allowed.
  void text(std::vector<XmlTag>& tags, const std::vector<std::size_t>& open, int root_end) {
    const int start = line_;
    const std::size_t at = std::min(s_.find('<', pos_), s_.size());
    const std::string_view chunk = s_.substr(pos_, at - pos_);
    advance(at - pos_);
    if (!open.empty()) {
      tags[open.back()].text += decode(chunk, start, false);
      return;
    }
    for (std::size_t k = 0; k < chunk.size(); ++k)
      if (!is_space(chunk[k])) {
        const auto newlines = std::count(chunk.begin(), chunk.begin() + static_cast<long>(k), '\n');
        const int line = start + static_cast<int>(newlines);
        if (tags.empty()) fail(line, "text before the root element (is this an SVG file?)");
        fail(line, "text after the root element <" + tags.front().name + "> (which ended at line " +
                       std::to_string(root_end) + ")");
      }
  }
  void cdata(std::vector<XmlTag>& tags, const std::vector<std::size_t>& open, int root_end) {
    const int start = line_;
    const std::size_t from = pos_ + 9;  // after "<![CDATA["
    skip_past("]]>", "CDATA section");
    if (open.empty())
      fail(start, tags.empty() ? std::string("CDATA before the root element")
                               : "CDATA after the root element (which ended at line " + std::to_string(root_end) + ")");
    tags[open.back()].text += s_.substr(from, pos_ - 3 - from);
  }
  void skip_past(std::string_view end, const char* what) {
    const int start = line_;
    const std::size_t at = s_.find(end, pos_);
    if (at == std::string_view::npos) fail(start, std::string("unterminated ") + what);
    advance(at + end.size() - pos_);
  }
  void skip_declaration() {  // <!DOCTYPE ... [ ... ]>
    const int start = line_;
    int depth = 0;
    char quote = 0;
    advance(2);
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') quote = c;
      else if (c == '[') ++depth;
      else if (c == ']') --depth;
      else if (c == '>' && depth <= 0) {
        advance(1);
        return;
      }
      advance(1);
    }
    fail(start, "unterminated <! declaration");
  }
  void skip_spaces() {
    while (pos_ < s_.size() && is_space(s_[pos_])) advance(1);
  }
  std::string read_name(const char* what) {
    const std::size_t b = pos_;
    while (pos_ < s_.size() && is_name_char(s_[pos_])) advance(1);
    if (pos_ == b) {
      std::string found = "end of file";
      if (pos_ < s_.size()) {
        found = "'";
        found += s_[pos_];
        found += "'";
      }
      fail(line_, std::string("expected ") + what + ", found " + found);
    }
    return std::string(s_.substr(b, pos_ - b));
  }
  // Entity references decoded; unknown ones are an error in attributes (strict) and kept
  // as written in text (only <style> text is used, and CSS has no entities).
  std::string decode(std::string_view v, int line, bool strict = true) const {
    std::string out;
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (v[k] != '&') {
        out += v[k];
        continue;
      }
      const std::size_t semi = v.find(';', k);
      if (semi == std::string_view::npos && !strict) {
        out += v[k];
        continue;
      }
      if (semi == std::string_view::npos) fail(line, "unterminated entity reference in attribute value");
      const std::string_view name = v.substr(k + 1, semi - k - 1);
      if (name == "amp") out += '&';
      else if (name == "lt") out += '<';
      else if (name == "gt") out += '>';
      else if (name == "quot") out += '"';
      else if (name == "apos") out += '\'';
      else if (name.size() > 1 && name[0] == '#') {
        const bool hex = name[1] == 'x' || name[1] == 'X';
        unsigned long code = 0;
        const std::string_view digits = name.substr(hex ? 2 : 1);
        if (digits.empty() || digits.size() > 6) fail(line, "bad character reference &" + std::string(name) + ";");
        for (char c : digits) {
          const int d = is_digit(c) ? c - '0'
                        : hex && std::isxdigit(static_cast<unsigned char>(c))
                            ? std::tolower(static_cast<unsigned char>(c)) - 'a' + 10
                            : -1;
          if (d < 0) fail(line, "bad character reference &" + std::string(name) + ";");
          code = code * (hex ? 16 : 10) + static_cast<unsigned long>(d);
        }
        // Only ASCII matters for geometry; other characters are kept as '?' in names.
        out += code < 128 ? static_cast<char>(code) : '?';
      } else if (!strict) {
        out += v.substr(k, semi + 1 - k);
      } else {
        fail(line, "unknown entity &" + std::string(name) + "; in attribute value");
      }
      k = semi;
    }
    return out;
  }
  XmlTag read_tag() {
    XmlTag tag;
    tag.line = line_;
    advance(1);  // '<'
    if (pos_ < s_.size() && s_[pos_] == '/') {
      advance(1);
      tag.kind = XmlTag::Kind::End;
      tag.name = read_name("an element name after '</'");
      skip_spaces();
      if (pos_ >= s_.size() || s_[pos_] != '>') fail(tag.line, "unterminated end tag </" + tag.name);
      advance(1);
      return tag;
    }
    tag.name = read_name("an element name after '<'");
    for (;;) {
      skip_spaces();
      if (pos_ >= s_.size()) fail(tag.line, "unterminated tag <" + tag.name);
      if (s_[pos_] == '>') {
        advance(1);
        return tag;
      }
      if (starts("/>")) {
        advance(2);
        tag.kind = XmlTag::Kind::Empty;
        return tag;
      }
      const int attr_line = line_;
      std::string key = read_name("an attribute name");
      skip_spaces();
      if (pos_ >= s_.size() || s_[pos_] != '=')
        fail(attr_line, "attribute " + key + " of <" + tag.name + "> has no '=' value");
      advance(1);
      skip_spaces();
      if (pos_ >= s_.size() || (s_[pos_] != '"' && s_[pos_] != '\''))
        fail(attr_line, "attribute " + key + " of <" + tag.name + ">: value must be quoted");
      const char quote = s_[pos_];
      advance(1);
      const std::size_t end = s_.find(quote, pos_);
      if (end == std::string_view::npos)
        fail(attr_line, "attribute " + key + " of <" + tag.name + ">: unterminated value");
      const std::string_view raw = s_.substr(pos_, end - pos_);
      advance(end + 1 - pos_);
      if (tag.attribute(key) != nullptr)
        fail(attr_line, "attribute " + key + " given twice in <" + tag.name + ">");
      tag.attributes.emplace_back(std::move(key), decode(raw, attr_line));
      tag.attribute_lines.push_back(attr_line);
    }
  }

  std::string_view s_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

AttributeRef attribute_ref(const XmlTag& tag, std::string_view key, const std::string& what, const ErrorSite& site) {
  AttributeRef ref{what + " attribute " + std::string(key), site};
  for (std::size_t k = 0; k < tag.attributes.size() && k < tag.attribute_lines.size(); ++k)
    if (tag.attributes[k].first == key && tag.attribute_lines[k] != tag.line) {
      ref.what += " (line " + std::to_string(tag.attribute_lines[k]) + ")";
      ref.site.line = static_cast<std::size_t>(tag.attribute_lines[k]);
    }
  return ref;
}

std::vector<XmlTag> scan_xml(std::string_view text, const std::string& source_name) {
  return XmlScanner(text, source_name).run();
}

void NumberScanner::skip_whitespace() {
  while (pos_ < s_.size() && is_space(s_[pos_])) ++pos_;
}

void NumberScanner::skip_separators() {
  skip_whitespace();
  if (pos_ < s_.size() && s_[pos_] == ',') {
    ++pos_;
    skip_whitespace();
  }
}

bool NumberScanner::at_end() {
  skip_whitespace();
  return pos_ >= s_.size();
}

bool NumberScanner::at_number() {
  skip_separators();
  return number_here();
}

bool NumberScanner::number_here() const {
  if (pos_ >= s_.size()) return false;
  const char c = s_[pos_];
  if (is_digit(c)) return true;
  std::size_t k = pos_;
  if (c == '+' || c == '-') ++k;
  if (k < s_.size() && is_digit(s_[k])) return true;
  return k + 1 < s_.size() && s_[k] == '.' && is_digit(s_[k + 1]);
}

void NumberScanner::fail(const std::string& message) const {
  const std::size_t from = pos_ > 12 ? pos_ - 12 : 0;
  throw InputError(what_ + ": " + message + " at offset " + std::to_string(pos_) + " (near \"" +
                   std::string(s_.substr(from, 24)) + "\")",
                   site_);
}

Rational NumberScanner::number() {
  if (!at_number()) fail("expected a number");
  const std::size_t b = pos_;
  if (s_[pos_] == '+' || s_[pos_] == '-') ++pos_;
  while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
  if (pos_ < s_.size() && s_[pos_] == '.') {
    ++pos_;
    while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
  }
  if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
    std::size_t k = pos_ + 1;
    if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
    if (k < s_.size() && is_digit(s_[k])) {  // else the 'e' belongs to what follows
      pos_ = k;
      while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
    }
  }
  std::string text(s_.substr(b, pos_ - b));
  if (text.back() == '.') text.pop_back();  // "5." is 5
  try {
    return parse_rational(text);
  } catch (const InputError& e) {
    pos_ = b;
    fail(e.what());
  } catch (const LimitError& e) {  // over --max-bits (exact/decimal.hpp): where, and which limit
    throw LimitError(what_ + ": " + e.what() + " at offset " + std::to_string(b), e.limit());
  }
}

bool NumberScanner::flag() {
  skip_separators();
  const char c = peek();
  if (c != '0' && c != '1') fail("expected an arc flag 0 or 1");
  ++pos_;
  return c == '1';
}

Rational length_attribute(const std::string& text, const std::string& what, const ErrorSite& site) {
  NumberScanner s(text, what, site);
  const Rational v = s.number();
  s.skip_whitespace();
  const std::size_t rest = s.position();
  std::string unit(text.substr(rest));
  while (!unit.empty() && is_space(unit.back())) unit.pop_back();
  if (!unit.empty() && unit != "px")
    throw InputError(what + ": unit '" + unit + "' is not supported (plain numbers or px only)", site);
  return v;
}

}  // namespace certmesh::io::svg_detail
