// Implementation of certmesh/io/svg_input.hpp: elements, transforms, intersection report.
#include "certmesh/io/svg_input.hpp"

#include "svg_path.hpp"
#include "svg_xml.hpp"

#include "certmesh/bezier/curve_intersection.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/read_file.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace certmesh::io {
namespace {

using svg_detail::NumberScanner;
using svg_detail::PathSegments;
using svg_detail::XmlTag;

// x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Affine {
  Rational a{1}, b{0}, c{0}, d{1}, e{0}, f{0};
  Point2 apply(const Point2& p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  // (*this) after `r`: first r, then this.
  Affine then_inner(const Affine& r) const {
    return {a * r.a + c * r.b, b * r.a + d * r.b, a * r.c + c * r.d, b * r.c + d * r.d,
            a * r.e + c * r.f + e, b * r.e + d * r.f + f};
  }
};

// (cos, sin) of a multiple of `step` degrees among {0, 1, -1}, or nothing.
Affine exact_rotation(const Rational& degrees, const std::string& what) {
  const Rational quarters = degrees / 90;
  if (denominator_of(quarters) != 1)
    throw InputError(what + ": rotate(" + to_decimal(degrees, 12) +
                     ") is not a multiple of 90 degrees; its cosine is irrational, so the "
                     "transformed curves could not be exact");
  const long k = static_cast<long>(((numerator_of(quarters) % 4) + 4) % 4);
  const int cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  Affine r;
  r.a = cs[k][0];
  r.b = cs[k][1];
  r.c = -cs[k][1];
  r.d = cs[k][0];
  return r;
}

Rational exact_skew(const Rational& degrees, const std::string& what, const char* name) {
  const Rational eighths = degrees / 45;
  if (denominator_of(eighths) == 1) {
    const long k = static_cast<long>(((numerator_of(eighths) % 4) + 4) % 4);
    if (k == 0) return Rational(0);
    if (k == 1) return Rational(1);
    if (k == 3) return Rational(-1);
  }
  throw InputError(what + ": " + name + "(" + to_decimal(degrees, 12) +
                   ") has no rational tangent (only multiples of 45 degrees other than 90 are exact)");
}

Affine parse_transform(const std::string& text, const std::string& what) {
  Affine total;
  NumberScanner s(text, what + " attribute transform");
  for (;;) {
    s.skip_separators();
    if (s.at_end()) break;
    std::string name;
    while (std::isalpha(static_cast<unsigned char>(s.peek())) != 0) name += s.take();
    if (name.empty()) s.fail("expected a transform name");
    s.skip_whitespace();
    if (s.take() != '(') s.fail("expected '(' after " + name);
    std::vector<Rational> v;
    while (s.at_number()) v.push_back(s.number());
    s.skip_whitespace();
    if (s.take() != ')') s.fail("expected ')' to close " + name);
    auto need = [&](std::initializer_list<std::size_t> counts) {
      if (std::find(counts.begin(), counts.end(), v.size()) == counts.end())
        s.fail(name + " takes " + std::to_string(*counts.begin()) +
               (counts.size() > 1 ? " or " + std::to_string(*(counts.end() - 1)) : std::string()) +
               " numbers, got " + std::to_string(v.size()));
    };
    Affine m;
    if (name == "matrix") {
      need({6});
      m = {v[0], v[1], v[2], v[3], v[4], v[5]};
    } else if (name == "translate") {
      need({1, 2});
      m.e = v[0];
      m.f = v.size() > 1 ? v[1] : Rational(0);
    } else if (name == "scale") {
      need({1, 2});
      m.a = v[0];
      m.d = v.size() > 1 ? v[1] : v[0];
    } else if (name == "rotate") {
      need({1, 3});
      m = exact_rotation(v[0], what);
      if (v.size() == 3) {  // translate(cx, cy) rotate(a) translate(-cx, -cy)
        Affine to, from;
        to.e = v[1];
        to.f = v[2];
        from.e = -v[1];
        from.f = -v[2];
        m = to.then_inner(m).then_inner(from);
      }
    } else if (name == "skewX") {
      need({1});
      m.c = exact_skew(v[0], what, "skewX");
    } else if (name == "skewY") {
      need({1});
      m.b = exact_skew(v[0], what, "skewY");
    } else {
      s.fail("unknown transform '" + name + "'");
    }
    total = total.then_inner(m);
  }
  if (total.a * total.d - total.b * total.c == 0)
    throw InputError(what + ": transform \"" + text + "\" is singular (it flattens the drawing)");
  return total;
}

std::string local_name(const std::string& name, bool& foreign) {
  const auto colon = name.find(':');
  foreign = colon != std::string::npos && name.substr(0, colon) != "svg";
  return colon == std::string::npos ? name : name.substr(colon + 1);
}

bool hidden(const XmlTag& tag) {
  if (const auto* d = tag.attribute("display"); d != nullptr && *d == "none") return true;
  if (const auto* st = tag.attribute("style"); st != nullptr) {
    std::string compact;
    for (char c : *st)
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r') compact += c;
    if (compact.find("display:none") != std::string::npos) return true;
  }
  return false;
}

class SvgReader {
 public:
  SvgReader(const std::string& source, const SvgOptions& options) : source_(source), options_(options) {
    result_.curves.source_name = source;
  }

  SvgReadResult run(std::string_view text) {
    const std::vector<XmlTag> tags = svg_detail::scan_xml(text, source_);
    bool seen_svg = false;
    std::vector<Frame> stack{{Affine{}, false}};
    for (const XmlTag& tag : tags) {
      if (tag.kind == XmlTag::Kind::End) {
        stack.pop_back();
        continue;
      }
      bool foreign = false;
      const std::string name = local_name(tag.name, foreign);
      if (!seen_svg) {
        if (name != "svg" || foreign)
          throw InputError(source_ + ":" + std::to_string(tag.line) + ": the root element is <" + tag.name +
                           ">, not <svg> (is this an SVG file?)");
        seen_svg = true;
      }
      Frame frame = stack.back();
      if (!frame.skip) frame = visit(tag, name, foreign, frame.ctm);
      if (tag.kind == XmlTag::Kind::Start) stack.push_back(frame);
    }
    finish_notes();
    return std::move(result_);
  }

 private:
  struct Frame {
    Affine ctm;
    bool skip;
  };

  static bool is_shape(const std::string& n) {
    static const std::set<std::string> names{"path", "polygon", "polyline", "line", "rect", "circle", "ellipse"};
    return names.count(n) > 0;
  }

  static bool is_skipped_container(const std::string& n) {
    static const std::set<std::string> names{"defs", "clipPath", "mask", "symbol", "marker", "pattern",
                                             "linearGradient", "radialGradient", "filter", "metadata",
                                             "title", "desc", "style", "script", "text", "foreignObject"};
    return names.count(n) > 0;
  }

  // Handles one start tag; returns the frame for the element's children.
  Frame visit(const XmlTag& tag, const std::string& name, bool foreign, const Affine& parent) {
    if (foreign) return {parent, true};
    if (is_skipped_container(name)) {
      if (name != "title" && name != "desc" && name != "metadata" && name != "style") ++skipped_["<" + name + ">"];
      return {parent, true};
    }
    const std::string what = label_of(tag, name);
    if (hidden(tag)) {
      ++skipped_["display=\"none\" elements"];
      return {parent, true};
    }
    Affine ctm = parent;
    if (const auto* t = tag.attribute("transform")) ctm = parent.then_inner(parse_transform(*t, what));
    if (name == "g" || name == "svg" || name == "a" || name == "switch") return {ctm, false};
    if (name == "use" || name == "image") {
      ++skipped_["<" + name + ">"];
      return {ctm, true};
    }
    if (!is_shape(name)) {  // animation, unknown elements: no geometry
      ++skipped_["<" + name + ">"];
      return {ctm, true};
    }
    ++shape_index_;
    PathSegments seg = shape(tag, name, what);
    dropped_ += seg.dropped_zero_length;
    if (seg.approximated_arcs > 0) {
      result_.approximated = true;
      approximated_ += seg.approximated_arcs;
    }
    for (auto& c : seg.segments) {
      for (auto& p : c.poles) p = ctm.apply(p);
      InputCurve ic;
      ic.id = static_cast<long long>(result_.curves.curves.size());
      ic.curve = std::move(c);
      ic.source_line = tag.line;
      result_.curves.curves.push_back(std::move(ic));
      result_.labels.push_back(what);
    }
    return {ctm, true};  // children of shapes (title, animate) carry no geometry
  }

  std::string label_of(const XmlTag& tag, const std::string& name) const {
    std::string s = source_ + ":" + std::to_string(tag.line) + ": <" + name;
    if (const auto* id = tag.attribute("id")) return s + " id=\"" + *id + "\">";
    if (!is_shape(name)) return s + ">";
    return s + "> (shape element " + std::to_string(shape_index_ + 1) + ")";
  }

  Rational attr(const XmlTag& tag, const char* key, const std::string& what, bool required) {
    const auto* v = tag.attribute(key);
    if (v == nullptr) {
      if (required) throw InputError(what + ": attribute " + key + " is missing");
      return Rational(0);
    }
    return svg_detail::length_attribute(*v, what + " attribute " + key);
  }

  void require_arcs(const std::string& what, const std::string& thing) const {
    if (!options_.arcs_to_cubics)
      throw InputError(what + ": " + thing + " is not polynomial; use --arcs-to-cubics to approximate it by cubics");
  }

  PathSegments ellipse(const Point2& c, const Rational& rx, const Rational& ry) {
    PathSegments out;
    const Point2 px{c.x + rx, c.y}, py{c.x, c.y + ry}, mx{c.x - rx, c.y}, my{c.x, c.y - ry};
    out.segments.push_back(svg_detail::quarter_arc(px, {c.x + rx, c.y + ry}, py));
    out.segments.push_back(svg_detail::quarter_arc(py, {c.x - rx, c.y + ry}, mx));
    out.segments.push_back(svg_detail::quarter_arc(mx, {c.x - rx, c.y - ry}, my));
    out.segments.push_back(svg_detail::quarter_arc(my, {c.x + rx, c.y - ry}, px));
    out.approximated_arcs = 4;
    return out;
  }

  PathSegments points_shape(const XmlTag& tag, const std::string& what, bool closed) {
    PathSegments out;
    const auto* pts = tag.attribute("points");
    if (pts == nullptr) throw InputError(what + ": attribute points is missing");
    NumberScanner s(*pts, what + " attribute points");
    std::vector<Point2> p;
    while (s.at_number()) {
      Rational x = s.number();
      if (!s.at_number()) s.fail("odd number of coordinates (x without y)");
      Rational y = s.number();
      p.push_back({std::move(x), std::move(y)});
    }
    if (!s.at_end()) s.fail("expected a number");
    for (std::size_t k = 0; k + 1 < p.size(); ++k) svg_detail::add_segment(out, BezierCurve({p[k], p[k + 1]}));
    if (closed && p.size() > 2 && p.back() != p.front()) svg_detail::add_segment(out, BezierCurve({p.back(), p.front()}));
    return out;
  }

  PathSegments shape(const XmlTag& tag, const std::string& name, const std::string& what) {
    if (name == "path") {
      const auto* d = tag.attribute("d");
      if (d == nullptr) return {};
      return svg_detail::parse_path_data(*d, what + " attribute d", options_.arcs_to_cubics);
    }
    if (name == "polygon" || name == "polyline") return points_shape(tag, what, name == "polygon");
    if (name == "line") {
      PathSegments out;
      svg_detail::add_segment(out, BezierCurve({{attr(tag, "x1", what, false), attr(tag, "y1", what, false)},
                                                {attr(tag, "x2", what, false), attr(tag, "y2", what, false)}}));
      return out;
    }
    if (name == "circle" || name == "ellipse") {
      const Point2 c{attr(tag, "cx", what, false), attr(tag, "cy", what, false)};
      const Rational rx = attr(tag, name == "circle" ? "r" : "rx", what, true);
      const Rational ry = name == "circle" ? rx : attr(tag, "ry", what, true);
      if (rx < 0 || ry < 0) throw InputError(what + ": negative radius");
      if (rx == 0 || ry == 0) return {};  // spec: not rendered
      require_arcs(what, "a <" + name + ">");
      return ellipse(c, rx, ry);
    }
    // rect
    const Rational x = attr(tag, "x", what, false), y = attr(tag, "y", what, false);
    const Rational w = attr(tag, "width", what, true), h = attr(tag, "height", what, true);
    if (w < 0 || h < 0) throw InputError(what + ": negative width or height");
    if (w == 0 || h == 0) return {};  // spec: not rendered
    const bool has_rx = tag.attribute("rx") != nullptr, has_ry = tag.attribute("ry") != nullptr;
    Rational rx = has_rx ? attr(tag, "rx", what, false) : Rational(0);
    Rational ry = has_ry ? attr(tag, "ry", what, false) : Rational(0);
    if (rx < 0 || ry < 0) throw InputError(what + ": negative corner radius");
    if (!has_rx) rx = ry;
    if (!has_ry) ry = rx;
    rx = std::min(rx, w / 2);
    ry = std::min(ry, h / 2);
    PathSegments out;
    auto line = [&](const Point2& a, const Point2& b) { svg_detail::add_segment(out, BezierCurve({a, b})); };
    if (rx == 0 || ry == 0) {
      const Point2 p0{x, y}, p1{x + w, y}, p2{x + w, y + h}, p3{x, y + h};
      line(p0, p1);
      line(p1, p2);
      line(p2, p3);
      line(p3, p0);
      return out;
    }
    require_arcs(what, "a <rect> with rounded corners (rx/ry)");
    const Rational x1 = x + w, y1 = y + h;
    line({x + rx, y}, {x1 - rx, y});
    out.segments.push_back(svg_detail::quarter_arc({x1 - rx, y}, {x1, y}, {x1, y + ry}));
    line({x1, y + ry}, {x1, y1 - ry});
    out.segments.push_back(svg_detail::quarter_arc({x1, y1 - ry}, {x1, y1}, {x1 - rx, y1}));
    line({x1 - rx, y1}, {x + rx, y1});
    out.segments.push_back(svg_detail::quarter_arc({x + rx, y1}, {x, y1}, {x, y1 - ry}));
    line({x, y1 - ry}, {x, y + ry});
    out.segments.push_back(svg_detail::quarter_arc({x, y + ry}, {x, y}, {x + rx, y}));
    out.approximated_arcs = 4;
    return out;
  }

  void finish_notes() {
    if (approximated_ > 0)
      result_.notes.push_back("APPROXIMATED: " + std::to_string(approximated_) +
                              " elliptical arcs / circle quarters were replaced by cubic Béziers "
                              "(--arcs-to-cubics); the meshed domain is not the drawing's exact domain");
    if (dropped_ > 0) result_.notes.push_back("dropped " + std::to_string(dropped_) + " zero-length segments");
    for (const auto& [what, n] : skipped_)
      result_.notes.push_back("ignored " + std::to_string(n) + " " + what + (n > 1 ? " (each)" : ""));
  }

  const std::string& source_;
  SvgOptions options_;
  SvgReadResult result_;
  std::size_t shape_index_ = 0, dropped_ = 0, approximated_ = 0;
  std::map<std::string, std::size_t> skipped_;
};

struct Box {
  Rational x0, y0, x1, y1;
};

Box box_of(const BezierCurve& c) {
  Box b{c.poles[0].x, c.poles[0].y, c.poles[0].x, c.poles[0].y};
  for (const auto& p : c.poles) {
    b.x0 = std::min(b.x0, p.x);
    b.y0 = std::min(b.y0, p.y);
    b.x1 = std::max(b.x1, p.x);
    b.y1 = std::max(b.y1, p.y);
  }
  return b;
}

bool boxes_meet(const Box& a, const Box& b) {
  return !(a.x1 < b.x0 || b.x1 < a.x0 || a.y1 < b.y0 || b.y1 < a.y0);
}

std::string where(const Point2& p) {
  std::string s = "(";  // built by appending: GCC 12 warns falsely on "(" + std::string
  s += to_decimal(p.x, 6);
  s += ", ";
  s += to_decimal(p.y, 6);
  s += ")";
  return s;
}

std::vector<std::string> report(const CurveInput& in, const std::vector<std::string>& labels, std::size_t max_lines) {
  std::vector<std::string> out;
  std::set<std::pair<std::string, std::string>> seen;  // one line per pair of elements
  std::size_t more = 0;
  auto emit = [&](const std::string& a, const std::string& b, const std::string& line) {
    if (!seen.insert({a, b}).second) return;
    if (out.size() < max_lines) out.push_back(line);
    else ++more;
  };
  const auto& cs = in.curves;
  std::vector<Box> boxes;
  boxes.reserve(cs.size());
  for (const auto& c : cs) boxes.push_back(box_of(c.curve));
  for (std::size_t i = 0; i < cs.size(); ++i) {
    if (cs[i].curve.degree() >= 2) {
      const SelfIntersection si = self_intersection(cs[i].curve);
      if (si.kind == SelfIntersectionKind::Intersect) {
        const Point2 p = si.point ? *si.point : evaluate(cs[i].curve, (si.where.a0 + si.where.a1) / 2);
        emit(labels[i], labels[i], labels[i] + ": curve " + std::to_string(i) + " crosses itself near " + where(p));
      } else if (si.kind == SelfIntersectionKind::Undecided) {
        emit(labels[i], labels[i], labels[i] + ": curve " + std::to_string(i) + " may cross itself (undecided)");
      }
    }
    for (std::size_t j = i + 1; j < cs.size(); ++j) {
      if (!boxes_meet(boxes[i], boxes[j])) continue;
      const CurveIntersection x = intersect(cs[i].curve, cs[j].curve);
      const std::string pair = labels[i] == labels[j] ? labels[i] + " crosses itself"
                                                      : labels[i] + " and " + labels[j];
      if (x.kind == IntersectionKind::Intersect) {
        const Point2 p = x.point ? *x.point : evaluate(cs[i].curve, (x.where.a0 + x.where.a1) / 2);
        emit(labels[i], labels[j], pair + (x.overlap ? ": curves overlap" : ": curves intersect") + " near " + where(p) +
                                       " (curves " + std::to_string(i) + ", " + std::to_string(j) + ")");
      } else if (x.kind == IntersectionKind::Undecided) {
        const Point2 p = evaluate(cs[i].curve, (x.where.a0 + x.where.a1) / 2);
        emit(labels[i], labels[j], pair + (x.tangent_at_joint ? ": zero angle (tangent) at a shared point near "
                                                               : ": undecided contact near ") +
                                       where(p) + " (curves " + std::to_string(i) + ", " + std::to_string(j) + ")");
      }
    }
  }
  if (more > 0) out.push_back("... and " + std::to_string(more) + " more pairs of elements");
  return out;
}

}  // namespace

SvgReadResult parse_svg(std::string_view text, const std::string& source_name, const SvgOptions& options) {
  SvgReadResult r = SvgReader(source_name, options).run(text);
  if (r.curves.curves.empty())
    throw InputError(source_name + ": the drawing has no curves (paths, polygons, rectangles, lines...)");
  return r;
}

SvgReadResult read_svg(const std::string& path, const SvgOptions& options) {
  return parse_svg(read_file_bytes(path), path, options);
}

CurveInput read_svg_curves(const std::string& path, const SvgOptions& options) {
  return read_svg(path, options).curves;
}

std::vector<std::string> svg_intersection_report(const SvgReadResult& svg, std::size_t max_lines) {
  return report(svg.curves, svg.labels, max_lines);
}

std::vector<std::string> svg_intersection_report(const CurveInput& curves, std::size_t max_lines) {
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < curves.curves.size(); ++i)
    labels.push_back(curves.source_name + ":" + std::to_string(curves.curves[i].source_line) + ": element");
  return report(curves, labels, max_lines);
}

}  // namespace certmesh::io
