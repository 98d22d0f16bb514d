// Implementation of src/io/svg_walk.hpp.
#include "svg_walk.hpp"

#include "svg_css.hpp"
#include "svg_notes.hpp"
#include "svg_shapes.hpp"
#include "svg_style.hpp"
#include "svg_transform.hpp"
#include "svg_xml.hpp"

#include "certmesh/exact/error.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

namespace certmesh::io::svg_detail {
namespace {

constexpr std::size_t kMaxInstanced = 100000;  // elements drawn through <use>
constexpr int kMaxDepth = 1000;                // nesting, <use> copies included

bool never_rendered(const std::string& n) {
  static const std::set<std::string> names{"defs", "clipPath", "mask", "symbol", "marker", "pattern",
                                           "linearGradient", "radialGradient", "filter"};
  return names.count(n) > 0;
}

// No geometry and nothing worth a note.
bool silent(const std::string& n) {
  static const std::set<std::string> names{"metadata", "title", "desc", "style", "script"};
  return names.count(n) > 0;
}

struct Node {
  std::size_t tag;
  std::string name;  // local name
  bool foreign = false;
  std::vector<std::size_t> children;
  std::string container;  // nearest never-rendered ancestor ("<defs>"), or empty
};

struct Viewport {
  std::optional<Rational> width, height;  // in the user units of the content
};

struct Context {
  ComputedStyle style;
  Affine ctm;
  std::vector<CssElement> chain;  // ancestors as selectors see them
  std::string via;                // " via <use> (line N)" inside copies
  Viewport viewport;
  int depth = 0;
};

class Walker {
 public:
  Walker(const std::string& source, const SvgOptions& options) : source_(source), options_(options), styles_(sheet_) {
    result_.curves.source_name = source;
  }

  SvgReadResult run(std::string_view text) {
    tags_ = scan_xml(text, source_);
    build();
    const Node& root = nodes_[0];
    if (root.name != "svg" || root.foreign)
      throw InputError(source_ + ":" + std::to_string(tags_[0].line) + ": the root element is <" + tags_[0].name +
                           ">, not <svg> (is this an SVG file?)",
                       file_site(source_, static_cast<std::size_t>(tags_[0].line)));
    Context top;
    top.viewport = root_viewport();
    visit(0, top);
    for (std::size_t n = 0; n < nodes_.size(); ++n)
      if (!nodes_[n].container.empty() && !reached_[n] && is_shape(nodes_[n].name))
        ++counts_.skipped_in[nodes_[n].container];
    result_.notes = svg_notes(counts_, sheet_, styles_);
    return std::move(result_);
  }

 private:
  // The element tree, ids (the first of equal ones, as getElementById), style sheets.
  void build() {
    std::vector<std::size_t> open;
    for (std::size_t t = 0; t < tags_.size(); ++t) {
      const XmlTag& tag = tags_[t];
      if (tag.kind == XmlTag::Kind::End) {
        open.pop_back();
        continue;
      }
      Node node;
      node.tag = t;
      const auto colon = tag.name.find(':');
      node.foreign = colon != std::string::npos && tag.name.substr(0, colon) != "svg";
      node.name = colon == std::string::npos ? tag.name : tag.name.substr(colon + 1);
      if (!open.empty()) {
        const Node& parent = nodes_[open.back()];
        node.container = never_rendered(parent.name) && !parent.foreign ? "<" + parent.name + ">" : parent.container;
        nodes_[open.back()].children.push_back(nodes_.size());
      }
      if (open.size() >= static_cast<std::size_t>(kMaxDepth)) fail(tag, "elements nested deeper than 1000 levels");
      if (const auto* id = tag.attribute("id")) ids_.emplace(*id, nodes_.size());
      if (node.name == "style" && !node.foreign) {
        const auto* type = tag.attribute("type");
        if (type == nullptr || type->empty() || *type == "text/css") parse_style_sheet(tag.text, tag.line, sheet_);
        else ++counts_.ignored_style_elements;
      }
      if (tag.kind == XmlTag::Kind::Start) open.push_back(nodes_.size());
      nodes_.push_back(std::move(node));
    }
    reached_.assign(nodes_.size(), false);
    active_use_.assign(nodes_.size(), false);
  }

  [[noreturn]] void fail(const XmlTag& tag, const std::string& message) const {
    throw InputError(source_ + ":" + std::to_string(tag.line) + ": " + message,
                     file_site(source_, static_cast<std::size_t>(tag.line)));
  }

  std::string label_of(const Node& node, const XmlTag& tag) const {
    std::string s = source_ + ":" + std::to_string(tag.line) + ": <" + node.name;
    if (const auto* id = tag.attribute("id")) return s + " id=\"" + *id + "\">";
    if (!is_shape(node.name)) return s + ">";
    return s + "> (shape element " + std::to_string(shape_index_ + 1) + ")";
  }

  ErrorSite site_of(const XmlTag& tag, const std::string& what) const {
    ErrorSite site = file_site(source_, static_cast<std::size_t>(tag.line));
    site.item = what.substr(std::min(what.size(), source_.size() + std::to_string(tag.line).size() + 3));
    return site;
  }

  // A width or height: plain or px, a percentage of the viewport's, or (missing, auto) 100%.
  Rational extent(const XmlTag& tag, const char* key, const std::optional<Rational>& reference,
                  const std::string& what, const ErrorSite& site) const {
    const std::string* v = tag.attribute(key);
    std::string text = v == nullptr || *v == "auto" ? "100%" : *v;
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.pop_back();
    const AttributeRef ref = attribute_ref(tag, key, what, site);
    if (text.empty() || text.back() != '%') return length_attribute(text, ref.what, ref.site);
    if (!reference)
      throw InputError(what + ": its " + key + " is " + text +
                           " of a viewport of unknown size (give the root <svg> a viewBox, or the element a " + key +
                           ")",
                       site);
    text.pop_back();
    return length_attribute(text, ref.what, ref.site) * *reference / 100;
  }

  Viewport root_viewport() const {
    const XmlTag& tag = tags_[0];
    Viewport v;
    const std::string what = label_of(nodes_[0], tag);
    if (const auto* box = tag.attribute("viewBox")) {
      const AttributeRef ref = attribute_ref(tag, "viewBox", what, site_of(tag, what));
      const ViewBox b = parse_view_box(*box, ref.what, ref.site);
      v.width = b.width;
      v.height = b.height;
      return v;
    }
    for (const char* key : {"width", "height"}) {
      const auto* s = tag.attribute(key);
      if (s == nullptr) continue;
      try {  // units other than px leave the size unknown (it matters only for percentages)
        (std::string(key) == "width" ? v.width : v.height) = length_attribute(*s, what);
      } catch (const InputError&) {
      }
    }
    return v;
  }

  // The viewport an <svg> (nested) or an instanced <symbol> establishes: x, y, and the
  // viewBox fitted into width x height. `size_tag` gives width and height (the <use> when
  // it has them), `box_tag` the viewBox.
  bool enter_viewport(const XmlTag& size_tag, const XmlTag& box_tag, const Rational& x, const Rational& y,
                      Context& ctx, const std::string& what, const ErrorSite& site) const {
    const auto* box = box_tag.attribute("viewBox");
    if (box == nullptr) {
      ctx.ctm = ctx.ctm.then_inner(Affine::translation(x, y));
      return true;
    }
    const AttributeRef ref = attribute_ref(box_tag, "viewBox", what, site);
    const ViewBox b = parse_view_box(*box, ref.what, ref.site);
    const Rational w = extent(size_tag, "width", ctx.viewport.width, what, site);
    const Rational h = extent(size_tag, "height", ctx.viewport.height, what, site);
    if (b.width == 0 || b.height == 0 || w <= 0 || h <= 0) return false;  // not rendered
    const auto* par = box_tag.attribute("preserveAspectRatio");
    ctx.ctm = ctx.ctm.then_inner(view_box_transform(b, par != nullptr ? *par : "", x, y, w, h, what, site));
    ctx.viewport.width = b.width;
    ctx.viewport.height = b.height;
    return true;
  }

  Rational coordinate(const XmlTag& tag, const char* key, const std::string& what, const ErrorSite& site) const {
    const auto* v = tag.attribute(key);
    if (v == nullptr) return Rational(0);
    const AttributeRef ref = attribute_ref(tag, key, what, site);
    return length_attribute(*v, ref.what, ref.site);
  }

  void visit(std::size_t n, const Context& parent) {
    const Node& node = nodes_[n];
    const XmlTag& tag = tags_[node.tag];
    if (node.foreign || silent(node.name)) return;
    if (parent.depth >= kMaxDepth) fail(tag, "elements nested deeper than 1000 levels (with <use> copies)");
    if (!parent.via.empty() && ++instanced_elements_ > kMaxInstanced)
      fail(tag, "more than 100000 elements drawn through <use> (nested copies multiply)");
    reached_[n] = true;
    if (never_rendered(node.name)) return;
    if (node.name == "text" || node.name == "image" || node.name == "foreignObject") {
      ++counts_.ignored_elements["<" + node.name + ">"];
      return;
    }
    const std::string what = label_of(node, tag) + parent.via;
    if (is_shape(node.name)) ++shape_index_;
    const ErrorSite site = site_of(tag, what);
    Context ctx = parent;
    ctx.depth = parent.depth + 1;
    ctx.chain.push_back({&node.name, tag.attribute("id"), tag.attribute("class")});
    ctx.style = styles_.compute(tag, node.name, ctx.chain, parent.style, what, site);
    if (ctx.style.display_none) {
      ++counts_.display_none;
      return;
    }
    if (ctx.style.opacity_zero) {
      ++counts_.opacity_zero;
      return;
    }
    ctx.ctm = parent.ctm.then_inner(ctx.style.transform);
    if (node.name == "svg" && n != 0) {
      const Rational x = coordinate(tag, "x", what, site), y = coordinate(tag, "y", what, site);
      if (!enter_viewport(tag, tag, x, y, ctx, what, site)) return;
    }
    if (node.name == "g" || node.name == "svg" || node.name == "a") {
      for (std::size_t c : node.children) visit(c, ctx);
      return;
    }
    if (node.name == "switch") {  // the first child whose conditions hold (SVG 2 Sec. 5.8.2)
      for (std::size_t c : node.children) {
        const XmlTag& child = tags_[nodes_[c].tag];
        const auto* extensions = child.attribute("requiredExtensions");
        if (nodes_[c].foreign || silent(nodes_[c].name) || (extensions != nullptr && !extensions->empty())) continue;
        visit(c, ctx);
        return;
      }
      return;
    }
    if (node.name == "use") return use(n, ctx, what, site);
    if (is_shape(node.name)) return shape(node, tag, ctx, what, site);
    ++counts_.ignored_elements["<" + node.name + ">"];  // animation, unknown elements: no geometry
  }

  void use(std::size_t n, Context& ctx, const std::string& what, const ErrorSite& site) {
    const XmlTag& tag = tags_[nodes_[n].tag];
    const std::string* href = tag.attribute("href");
    if (href == nullptr) href = tag.attribute("xlink:href");
    if (href == nullptr || href->empty() || (*href)[0] != '#') {
      ++(href != nullptr && !href->empty() ? counts_.use_external : counts_.use_missing);
      return;
    }
    const auto target = ids_.find(href->substr(1));
    if (target == ids_.end()) {
      ++counts_.use_missing;
      return;
    }
    if (active_use_[n]) throw InputError(what + ": refers to itself (through " + *href + ")", site);
    const Node& t = nodes_[target->second];
    const bool viewport = t.name == "symbol" || t.name == "svg";
    if (t.foreign || (never_rendered(t.name) && t.name != "symbol")) {
      ++counts_.use_undrawable;
      return;
    }
    const Rational x = coordinate(tag, "x", what, site), y = coordinate(tag, "y", what, site);
    ctx.via = " via <use> (line " + std::to_string(tag.line) + ")" + ctx.via;
    ctx.chain.clear();  // the copy's selectors see only its own subtree
    active_use_[n] = true;
    if (!viewport) {
      ctx.ctm = ctx.ctm.then_inner(Affine::translation(x, y));
      visit(target->second, ctx);
    } else {
      // The <symbol>/<svg> itself: styled as the copy's root, then its viewport.
      const XmlTag& ttag = tags_[t.tag];
      const std::string twhat = label_of(t, ttag) + ctx.via;
      const ErrorSite tsite = site_of(ttag, twhat);
      reached_[target->second] = true;
      Context inner = ctx;
      inner.depth = ctx.depth + 1;
      inner.chain.push_back({&t.name, ttag.attribute("id"), ttag.attribute("class")});
      inner.style = styles_.compute(ttag, t.name, inner.chain, ctx.style, twhat, tsite);
      const bool shown = !inner.style.display_none && !inner.style.opacity_zero;
      if (inner.style.display_none) ++counts_.display_none;
      else if (inner.style.opacity_zero) ++counts_.opacity_zero;
      inner.ctm = ctx.ctm.then_inner(inner.style.transform);
      const bool sized = tag.attribute("width") != nullptr || tag.attribute("height") != nullptr;
      if (shown && enter_viewport(sized ? tag : ttag, ttag, x, y, inner, twhat, tsite))
        for (std::size_t c : t.children) visit(c, inner);
    }
    active_use_[n] = false;
  }

  void shape(const Node& node, const XmlTag& tag, const Context& ctx, const std::string& what, const ErrorSite& site) {
    if (!ctx.style.visible) {
      ++counts_.hidden;
      return;
    }
    const bool filled = node.name != "line" && ctx.style.filled();  // a line has no inside
    if (!filled && !ctx.style.stroked()) {
      ++counts_.unpainted;
      return;
    }
    PathSegments seg = shape_segments(tag, node.name, what, site, options_.arcs_to_cubics);
    counts_.dropped_zero_length += seg.dropped_zero_length;
    if (seg.approximated_arcs > 0) {
      result_.approximated = true;
      counts_.approximated_arcs += seg.approximated_arcs;
    }
    if (filled) counts_.closed_subpaths += close_open_subpaths(seg);
    if (seg.segments.empty()) {
      ++counts_.empty;
      return;
    }
    ContourGroup group;
    const auto* id = tag.attribute("id");
    group.name = node.name + (id != nullptr ? "#" + *id : std::string()) + " (line " + std::to_string(tag.line) + ")" +
                 ctx.via;
    group.fill_rule = ctx.style.fill_rule;
    group.filled = filled;
    ++(!filled                                    ? counts_.stroke_only
       : group.fill_rule == FillRule::EvenOdd ? counts_.filled_evenodd
                                              : counts_.filled_nonzero);
    if (!ctx.via.empty()) ++counts_.instanced;
    const std::size_t g = result_.curves.groups.size();
    result_.curves.groups.push_back(std::move(group));
    for (std::size_t k = 0; k < seg.segments.size(); ++k) {
      BezierCurve& c = seg.segments[k];
      for (auto& p : c.poles) p = ctx.ctm.apply(p);  // affine: a rational curve keeps its weights
      InputCurve ic;
      ic.id = static_cast<long long>(result_.curves.curves.size());
      ic.curve = std::move(c);
      ic.weights = std::move(seg.weights[k]);
      ic.source_line = tag.line;
      ic.group = g;
      result_.curves.curves.push_back(std::move(ic));
      result_.labels.push_back(what);
    }
  }

  const std::string& source_;
  SvgOptions options_;
  std::vector<XmlTag> tags_;
  std::vector<Node> nodes_;
  std::map<std::string, std::size_t> ids_;
  std::vector<bool> reached_, active_use_;
  StyleSheet sheet_;
  StyleResolver styles_;
  SvgCounts counts_;
  SvgReadResult result_;
  std::size_t shape_index_ = 0, instanced_elements_ = 0;
};

}  // namespace

SvgReadResult walk_svg(std::string_view text, const std::string& source, const SvgOptions& options) {
  return Walker(source, options).run(text);
}

}  // namespace certmesh::io::svg_detail
