// Implementation of src/io/svg_style.hpp.
#include "svg_style.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>
#include <set>
#include <tuple>

namespace certmesh::io::svg_detail {
namespace {

enum Prop { kFill, kFillOpacity, kFillRule, kStroke, kStrokeOpacity, kStrokeWidth, kVisibility,
            kDisplay, kOpacity, kTransform, kTransformOrigin, kTransformBox, kPropCount };
const std::array<const char*, kPropCount> kNames = {
    "fill", "fill-opacity", "fill-rule", "stroke", "stroke-opacity", "stroke-width", "visibility",
    "display", "opacity", "transform", "transform-origin", "transform-box"};
constexpr int kFirstNotInherited = kDisplay;

int prop_of(const std::string& name) {
  for (int p = 0; p < kPropCount; ++p)
    if (name == kNames[static_cast<std::size_t>(p)]) return p;
  return -1;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A number with its unit ("50%" -> 50, "%"); nothing when the text is not one.
std::optional<std::pair<Rational, std::string>> css_number(const std::string& text) {
  NumberScanner s(text, "CSS value");
  s.skip_whitespace();
  if (!s.number_here()) return std::nullopt;
  Rational v = s.number();
  std::string unit = lower(text.substr(s.position()));
  while (!unit.empty() && is_space(unit.back())) unit.pop_back();
  for (char c : unit)
    if (std::isalpha(static_cast<unsigned char>(c)) == 0 && c != '%') return std::nullopt;
  return std::make_pair(std::move(v), std::move(unit));
}

// Alpha value (number or percentage) is zero; nothing when not a number.
std::optional<bool> alpha_zero(const std::string& text) {
  const auto n = css_number(text);
  if (!n || (!n->second.empty() && n->second != "%")) return std::nullopt;
  return n->first <= 0;
}

// Does a paint value paint anything? Nothing when it is not a paint.
std::optional<bool> paints(const std::string& raw) {
  const std::string v = lower(raw);
  if (v.empty()) return std::nullopt;
  if (v == "none" || v == "transparent") return false;
  if (v.rfind("url(", 0) == 0) return true;  // a paint server (its fallback is not consulted)
  if (v[0] == '#') {
    const std::string hex = v.substr(1);
    if ((hex.size() != 3 && hex.size() != 4 && hex.size() != 6 && hex.size() != 8) ||
        !std::all_of(hex.begin(), hex.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }))
      return std::nullopt;
    if (hex.size() == 4) return hex[3] != '0';
    if (hex.size() == 8) return hex.substr(6) != "00";
    return true;
  }
  const std::size_t open = v.find('(');
  if (open != std::string::npos) {
    const std::string fn = v.substr(0, open);
    if (v.back() != ')') return std::nullopt;
    if (fn != "rgb" && fn != "rgba" && fn != "hsl" && fn != "hsla") return true;  // other colour functions
    std::vector<std::string> args;
    std::string cur;
    for (char c : v.substr(open + 1, v.size() - open - 2) + " ") {
      if (is_space(c) || c == ',' || c == '/') {
        if (!cur.empty()) args.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    if (args.size() == 3) return true;
    if (args.size() != 4) return std::nullopt;
    const auto zero = alpha_zero(args[3]);
    if (!zero) return std::nullopt;
    return !*zero;
  }
  for (char c : v)
    if (std::isalpha(static_cast<unsigned char>(c)) == 0 && c != '-') return std::nullopt;
  return true;  // a colour keyword (currentColor, context-fill, named colours)
}

struct Candidate {
  std::tuple<bool, int, std::array<int, 3>, std::size_t> key;  // important, origin, specificity, order
  std::string value;
  bool css = false;    // CSS syntax (not a presentation attribute)
  std::string source;  // for messages
};

// Top left is the only origin that leaves the attribute's meaning of transform unchanged.
bool zero_origin(const std::string& value) {
  std::string word;
  for (char c : lower(value) + " ") {
    if (!is_space(c)) {
      word += c;
      continue;
    }
    if (!word.empty() && word != "0" && word != "0px" && word != "0%" && word != "left" && word != "top") return false;
    word.clear();
  }
  return true;
}

const std::map<std::string, std::set<std::string>>& geometry_properties() {
  static const std::map<std::string, std::set<std::string>> kGeometry = {
      {"path", {"d"}},
      {"rect", {"x", "y", "width", "height", "rx", "ry"}},
      {"circle", {"cx", "cy", "r"}},
      {"ellipse", {"cx", "cy", "rx", "ry"}},
      {"use", {"x", "y", "width", "height"}}};
  return kGeometry;
}

const std::set<std::string>& effect_properties() {
  static const std::set<std::string> kEffects = {"clip-path", "mask", "filter", "marker", "marker-start",
                                                 "marker-mid", "marker-end"};
  return kEffects;
}

// Copies property p (inherit, initial, unset).
void copy_property(int p, const ComputedStyle& from, ComputedStyle& to) {
  switch (p) {
    case kFill: to.fill_paint = from.fill_paint; break;
    case kFillOpacity: to.fill_opacity_zero = from.fill_opacity_zero; break;
    case kFillRule: to.fill_rule = from.fill_rule; break;
    case kStroke: to.stroke_paint = from.stroke_paint; break;
    case kStrokeOpacity: to.stroke_opacity_zero = from.stroke_opacity_zero; break;
    case kStrokeWidth: to.stroke_width_zero = from.stroke_width_zero; break;
    case kVisibility: to.visible = from.visible; break;
    case kDisplay: to.display_none = from.display_none; break;
    case kOpacity: to.opacity_zero = from.opacity_zero; break;
    case kTransform: to.transform = from.transform; break;
    default: to.origin_moved = from.origin_moved; break;
  }
}

// Sets property p (not transform) from a declared value; false when the value is not valid
// for it (the declaration is then dropped).
bool apply_value(int p, const std::string& value, ComputedStyle& out) {
  const std::string v = lower(value);
  switch (p) {
    case kFill:
    case kStroke: {
      const auto paint = paints(value);
      if (paint) (p == kFill ? out.fill_paint : out.stroke_paint) = *paint;
      return paint.has_value();
    }
    case kFillOpacity:
    case kStrokeOpacity:
    case kOpacity: {
      const auto zero = alpha_zero(value);
      bool& target = p == kFillOpacity ? out.fill_opacity_zero : p == kStrokeOpacity ? out.stroke_opacity_zero
                                                                                     : out.opacity_zero;
      if (zero) target = *zero;
      return zero.has_value();
    }
    case kFillRule:
      if (v != "nonzero" && v != "evenodd") return false;
      out.fill_rule = v == "evenodd" ? FillRule::EvenOdd : FillRule::NonZero;
      return true;
    case kStrokeWidth: {
      const auto n = css_number(value);
      if (!n || n->first < 0) return false;
      out.stroke_width_zero = n->first == 0;
      return true;
    }
    case kVisibility:
      if (v != "visible" && v != "hidden" && v != "collapse") return false;
      out.visible = v == "visible";
      return true;
    case kDisplay:
      out.display_none = v == "none";
      return true;
    case kTransformOrigin:
      out.origin_moved = out.origin_moved || !zero_origin(value);
      return true;
    case kTransformBox:
      out.origin_moved = out.origin_moved || v != "view-box";
      return true;
    default:
      return false;
  }
}

}  // namespace

bool decides_domain(const std::string& property) {
  if (prop_of(property) >= 0 || effect_properties().count(property) > 0) return true;
  for (const auto& [element, names] : geometry_properties())
    if (names.count(property) > 0) return true;
  return false;
}

ComputedStyle StyleResolver::compute(const XmlTag& tag, const std::string& name, const std::vector<CssElement>& chain,
                                     const ComputedStyle& parent, const std::string& what, const ErrorSite& site) {
  const auto& kGeometry = geometry_properties();
  const auto& kEffects = effect_properties();
  std::array<std::vector<Candidate>, kPropCount> found;
  std::set<std::string> effects;
  // origin: 0 presentation attribute, 1 <style> rule, 2 style attribute.
  auto consider = [&](const CssDeclaration& d, int origin, const std::array<int, 3>& specificity,
                      std::size_t order, const std::string& source) {
    const int p = prop_of(d.property);
    if (p < 0) {
      const auto g = kGeometry.find(name);
      if (g != kGeometry.end() && g->second.count(d.property) > 0)
        throw InputError(what + ": CSS property " + d.property + " (" + source +
                             ") sets geometry; write it as an attribute (SVG 1.1)",
                         site);
      if (kEffects.count(d.property) > 0) effects.insert(d.property.rfind("marker", 0) == 0 ? "markers" : d.property);
      else if (origin == 2) ++ignored_properties_[d.property];
      return;
    }
    if (lower(d.value).find("var(") != std::string::npos) {
      ++ignored_var_;
      return;
    }
    found[static_cast<std::size_t>(p)].push_back(
        {{d.important, origin, specificity, order}, d.value, true, source});
  };
  for (const auto& [key, value] : tag.attributes) {
    const int p = prop_of(key);
    if (p >= 0 && p != kTransformBox)
      found[static_cast<std::size_t>(p)].push_back({{false, 0, {0, 0, 0}, 0}, value, false, "attribute " + key});
    if (kEffects.count(key) > 0) effects.insert(key.rfind("marker", 0) == 0 ? "markers" : key);
  }
  for (const CssRule& rule : sheet_.rules) {
    if (!matches(rule.selector, chain)) continue;
    const std::string source = "rule `" + rule.selector.text + "` of <style> (line " + std::to_string(rule.line) + ")";
    for (const auto& d : rule.declarations) consider(d, 1, rule.selector.specificity, rule.order, source);
  }
  if (const auto* style = tag.attribute("style")) {
    std::size_t malformed = 0;
    for (const auto& d : parse_declarations(*style, &malformed)) consider(d, 2, {0, 0, 0}, 0, "style attribute");
    if (malformed > 0) ignored_properties_["(malformed)"] += malformed;
  }
  for (const auto& e : effects) ++ignored_effects_[e];

  ComputedStyle out;
  const ComputedStyle initial;
  for (int p = 0; p < kFirstNotInherited; ++p) copy_property(p, parent, out);  // inherited by default
  for (int p = 0; p < kPropCount; ++p) {
    auto& list = found[static_cast<std::size_t>(p)];
    std::stable_sort(list.begin(), list.end(), [](const Candidate& a, const Candidate& b) { return a.key > b.key; });
    for (const Candidate& c : list) {
      const std::string v = lower(c.value);
      if (v == "inherit" || v == "initial" || v == "unset" || v == "revert") {
        const bool from_parent = v == "inherit" || (p < kFirstNotInherited && v != "initial");
        copy_property(p, from_parent ? parent : initial, out);
        break;
      }
      if (p == kTransform) {
        const AttributeRef ref = c.css ? AttributeRef{what + " CSS transform (" + c.source + ")", site}
                                       : attribute_ref(tag, "transform", what, site);
        out.transform = parse_transform(c.value, c.css ? TransformSyntax::Css : TransformSyntax::Attribute, ref.what,
                                        ref.site);
        break;
      }
      if (apply_value(p, c.value, out)) break;
    }
  }
  if (!out.transform.is_identity() && out.origin_moved)
    throw InputError(what + ": transform-origin or transform-box other than the top left of the view box is not "
                         "supported (it moves the transform's origin)",
                     site);
  return out;
}

}  // namespace certmesh::io::svg_detail
