// Implementation of src/io/svg_css.hpp.
#include "svg_css.hpp"

#include <cctype>
#include <optional>

namespace certmesh::io::svg_detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
bool is_ident_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return std::isalnum(u) != 0 || c == '-' || c == '_' || u >= 0x80;
}

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && is_space(s[b])) ++b;
  while (e > b && is_space(s[e - 1])) --e;
  return std::string(s.substr(b, e - b));
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The text without comments (strings kept as written).
std::string strip_comments(std::string_view s) {
  std::string out;
  char quote = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const char c = s[k];
    if (quote != 0) {
      if (c == quote) quote = 0;
      out += c;
    } else if (c == '"' || c == '\'') {
      quote = c;
      out += c;
    } else if (c == '/' && k + 1 < s.size() && s[k + 1] == '*') {
      const std::size_t end = s.find("*/", k + 2);
      if (end == std::string_view::npos) break;  // CSS: an unclosed comment runs to the end
      k = end + 1;
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

// Index of the first `stop` at nesting depth zero (outside quotes and brackets), or npos.
std::size_t find_top_level(std::string_view s, std::size_t from, std::string_view stops) {
  int depth = 0;
  char quote = 0;
  for (std::size_t k = from; k < s.size(); ++k) {
    const char c = s[k];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (depth == 0 && stops.find(c) != std::string_view::npos) {
      return k;
    } else if (c == '(' || c == '[' || c == '{') {
      ++depth;
    } else if ((c == ')' || c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string_view::npos;
}

// The trimmed pieces of `s` between top-level `separator`s (empty pieces included).
std::vector<std::string> split_top_level(std::string_view s, char separator) {
  std::vector<std::string> out;
  std::size_t k = 0;
  while (k <= s.size()) {
    std::size_t end = find_top_level(s, k, std::string_view(&separator, 1));
    if (end == std::string_view::npos) end = s.size();
    out.push_back(trim(s.substr(k, end - k)));
    k = end + 1;
  }
  return out;
}

std::optional<CssCompound> parse_compound(std::string_view s, CssSelector& sel) {
  CssCompound c;
  std::size_t k = 0;
  auto ident = [&] {
    const std::size_t b = k;
    while (k < s.size() && is_ident_char(s[k])) ++k;
    return std::string(s.substr(b, k - b));
  };
  if (k < s.size() && s[k] == '*') {
    ++k;
  } else if (k < s.size() && is_ident_char(s[k])) {
    c.type = ident();
    ++sel.specificity[2];
  }
  while (k < s.size()) {
    const char kind = s[k++];
    if (kind != '.' && kind != '#') return std::nullopt;
    std::string name = ident();
    if (name.empty()) return std::nullopt;
    (kind == '.' ? c.classes : c.ids).push_back(std::move(name));
    ++sel.specificity[kind == '.' ? 1 : 0];
  }
  if (s.empty()) return std::nullopt;
  return c;
}

std::optional<CssSelector> parse_selector(const std::string& text) {
  CssSelector sel;
  sel.text = text;
  std::size_t k = 0;
  char pending = 0;  // combinator before the next compound
  while (k < text.size()) {
    if (is_space(text[k]) || text[k] == '>') {
      if (text[k] == '>') pending = '>';
      else if (pending == 0) pending = ' ';
      ++k;
      continue;
    }
    std::size_t e = k;
    while (e < text.size() && !is_space(text[e]) && text[e] != '>') ++e;
    auto compound = parse_compound(std::string_view(text).substr(k, e - k), sel);
    if (!compound) return std::nullopt;
    if (!sel.compounds.empty()) sel.combinators.push_back(pending);
    else if (pending == '>') return std::nullopt;  // "> a": nothing to the left
    sel.compounds.push_back(std::move(*compound));
    pending = 0;
    k = e;
  }
  if (sel.compounds.empty() || pending == '>') return std::nullopt;
  return sel;
}

bool has_token(const std::string* list, const std::string& token) {
  if (list == nullptr) return false;
  std::size_t k = 0;
  while (k < list->size()) {
    while (k < list->size() && is_space((*list)[k])) ++k;
    std::size_t e = k;
    while (e < list->size() && !is_space((*list)[e])) ++e;
    if (list->compare(k, e - k, token) == 0 && e > k) return true;
    k = e;
  }
  return false;
}

bool compound_matches(const CssCompound& c, const CssElement& e) {
  if (!c.type.empty() && (e.name == nullptr || *e.name != c.type)) return false;
  for (const auto& id : c.ids)
    if (e.id == nullptr || *e.id != id) return false;
  for (const auto& cls : c.classes)
    if (!has_token(e.classes, cls)) return false;
  return true;
}

// Compounds [0, i] match with compound i on chain[pos].
bool match_from(const CssSelector& s, std::size_t i, std::size_t pos, const std::vector<CssElement>& chain) {
  if (!compound_matches(s.compounds[i], chain[pos])) return false;
  if (i == 0) return true;
  if (s.combinators[i - 1] == '>') return pos > 0 && match_from(s, i - 1, pos - 1, chain);
  for (std::size_t p = pos; p-- > 0;)
    if (match_from(s, i - 1, p, chain)) return true;
  return false;
}

}  // namespace

std::vector<CssDeclaration> parse_declarations(std::string_view text, std::size_t* malformed) {
  std::vector<CssDeclaration> out;
  for (const std::string& item : split_top_level(strip_comments(text), ';')) {
    if (item.empty()) continue;
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos || trim(item.substr(0, colon)).empty()) {
      if (malformed != nullptr) ++*malformed;
      continue;
    }
    CssDeclaration d;
    d.property = lower(trim(item.substr(0, colon)));
    d.value = trim(item.substr(colon + 1));
    const std::size_t bang = d.value.rfind('!');
    if (bang != std::string::npos && lower(trim(d.value.substr(bang + 1))) == "important") {
      d.important = true;
      d.value = trim(d.value.substr(0, bang));
    }
    out.push_back(std::move(d));
  }
  return out;
}

void parse_style_sheet(std::string_view text, int line, StyleSheet& sheet) {
  std::string s = strip_comments(text);
  for (const char* marker : {"<!--", "-->"})
    for (std::size_t at = s.find(marker); at != std::string::npos; at = s.find(marker, at))
      s.replace(at, std::string_view(marker).size(), " ");
  std::size_t k = 0;
  while (k < s.size()) {
    while (k < s.size() && is_space(s[k])) ++k;
    if (k >= s.size()) break;
    if (s[k] == '@') {  // at-rule: up to ';' or through its block
      std::size_t e = k + 1;
      while (e < s.size() && is_ident_char(s[e])) ++e;
      ++sheet.skipped_at_rules[lower(s.substr(k, e - k))];
      const std::size_t stop = find_top_level(s, e, ";{");
      if (stop == std::string::npos) break;
      if (s[stop] == ';') {
        k = stop + 1;
        continue;
      }
      const std::size_t close = find_top_level(s, stop + 1, "}");
      if (close == std::string::npos) break;
      k = close + 1;
      continue;
    }
    const std::size_t open = find_top_level(s, k, "{");
    if (open == std::string::npos) break;  // a prelude without a block is dropped
    std::size_t close = find_top_level(s, open + 1, "}");
    if (close == std::string::npos) close = s.size();  // an unclosed block runs to the end
    const std::string prelude = s.substr(k, open - k);
    const auto declarations =
        parse_declarations(std::string_view(s).substr(open + 1, close - open - 1), &sheet.malformed_declarations);
    for (const auto& d : declarations) ++sheet.declared[d.property];
    k = close + 1;
    for (const std::string& text_of : split_top_level(prelude, ',')) {
      auto sel = parse_selector(text_of);
      if (!sel) {
        if (sheet.skipped_selectors++ == 0) sheet.skipped_example = text_of;
        continue;
      }
      CssRule rule;
      rule.selector = std::move(*sel);
      rule.declarations = declarations;
      rule.order = sheet.rules.size();
      rule.line = line;
      sheet.rules.push_back(std::move(rule));
    }
  }
}

bool matches(const CssSelector& selector, const std::vector<CssElement>& chain) {
  return !chain.empty() && match_from(selector, selector.compounds.size() - 1, chain.size() - 1, chain);
}

}  // namespace certmesh::io::svg_detail
