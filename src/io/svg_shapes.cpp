// Implementation of src/io/svg_shapes.hpp.
#include "svg_shapes.hpp"

#include <algorithm>
#include <set>

namespace certmesh::io::svg_detail {
namespace {

class ShapeReader {
 public:
  ShapeReader(const XmlTag& tag, const std::string& what, const ErrorSite& site, bool arcs)
      : tag_(tag), what_(what), site_(site), arcs_(arcs) {}

  Rational attr(const char* key, bool required) const {
    const auto* v = tag_.attribute(key);
    if (v == nullptr) {
      if (required) throw InputError(what_ + ": attribute " + key + " is missing", site_);
      return Rational(0);
    }
    const AttributeRef ref = attribute_ref(tag_, key, what_, site_);
    return length_attribute(*v, ref.what, ref.site);
  }

  // A quarter of an axis-aligned ellipse: exact (rational quadratic), or the cubic
  // approximation with --arcs-to-cubics.
  void quarter(PathSegments& out, const Point2& p, const Point2& corner, const Point2& q) const {
    if (!arcs_) {
      add_exact_quarter_arc(out, p, corner, q);
      return;
    }
    add_segment(out, quarter_arc(p, corner, q));
    ++out.approximated_arcs;
  }

  [[noreturn]] void fail(const std::string& message) const { throw InputError(what_ + ": " + message, site_); }

  PathSegments path() const {
    const auto* d = tag_.attribute("d");
    if (d == nullptr) return {};
    const AttributeRef ref = attribute_ref(tag_, "d", what_, site_);
    return parse_path_data(*d, ref.what, arcs_, ref.site);
  }

  PathSegments points(bool closed) const {
    PathSegments out;
    const auto* pts = tag_.attribute("points");
    if (pts == nullptr) fail("attribute points is missing");
    const AttributeRef ref = attribute_ref(tag_, "points", what_, site_);
    NumberScanner s(*pts, ref.what, ref.site);
    std::vector<Point2> p;
    while (s.at_number()) {
      Rational x = s.number();
      if (!s.at_number()) s.fail("odd number of coordinates (x without y)");
      Rational y = s.number();
      p.push_back({std::move(x), std::move(y)});
    }
    if (!s.at_end()) s.fail("expected a number");
    for (std::size_t k = 0; k + 1 < p.size(); ++k) add_segment(out, BezierCurve({p[k], p[k + 1]}));
    if (p.size() > 1 && p.back() != p.front()) {
      if (closed && p.size() > 2) add_segment(out, BezierCurve({p.back(), p.front()}));
      else if (!closed) out.open.push_back({out.segments.size(), p.back(), p.front()});
    }
    return out;
  }

  PathSegments line() const {
    PathSegments out;
    add_segment(out, BezierCurve({{attr("x1", false), attr("y1", false)}, {attr("x2", false), attr("y2", false)}}));
    return out;
  }

  PathSegments ellipse(bool circle) const {
    const Point2 c{attr("cx", false), attr("cy", false)};
    const Rational rx = attr(circle ? "r" : "rx", true);
    const Rational ry = circle ? rx : attr("ry", true);
    if (rx < 0 || ry < 0) fail("negative radius");
    if (rx == 0 || ry == 0) return {};  // spec: not rendered
    PathSegments out;
    const Point2 px{c.x + rx, c.y}, py{c.x, c.y + ry}, mx{c.x - rx, c.y}, my{c.x, c.y - ry};
    quarter(out, px, {c.x + rx, c.y + ry}, py);
    quarter(out, py, {c.x - rx, c.y + ry}, mx);
    quarter(out, mx, {c.x - rx, c.y - ry}, my);
    quarter(out, my, {c.x + rx, c.y - ry}, px);
    return out;
  }

  PathSegments rect() const {
    const Rational x = attr("x", false), y = attr("y", false);
    const Rational w = attr("width", true), h = attr("height", true);
    if (w < 0 || h < 0) fail("negative width or height");
    if (w == 0 || h == 0) return {};  // spec: not rendered
    const bool has_rx = tag_.attribute("rx") != nullptr, has_ry = tag_.attribute("ry") != nullptr;
    Rational rx = has_rx ? attr("rx", false) : Rational(0);
    Rational ry = has_ry ? attr("ry", false) : Rational(0);
    if (rx < 0 || ry < 0) fail("negative corner radius");
    if (!has_rx) rx = ry;
    if (!has_ry) ry = rx;
    rx = std::min(rx, w / 2);
    ry = std::min(ry, h / 2);
    PathSegments out;
    auto segment = [&](const Point2& a, const Point2& b) { add_segment(out, BezierCurve({a, b})); };
    if (rx == 0 || ry == 0) {
      const Point2 p0{x, y}, p1{x + w, y}, p2{x + w, y + h}, p3{x, y + h};
      segment(p0, p1);
      segment(p1, p2);
      segment(p2, p3);
      segment(p3, p0);
      return out;
    }
    const Rational x1 = x + w, y1 = y + h;
    segment({x + rx, y}, {x1 - rx, y});
    quarter(out, {x1 - rx, y}, {x1, y}, {x1, y + ry});
    segment({x1, y + ry}, {x1, y1 - ry});
    quarter(out, {x1, y1 - ry}, {x1, y1}, {x1 - rx, y1});
    segment({x1 - rx, y1}, {x + rx, y1});
    quarter(out, {x + rx, y1}, {x, y1}, {x, y1 - ry});
    segment({x, y1 - ry}, {x, y + ry});
    quarter(out, {x, y + ry}, {x, y}, {x + rx, y});
    return out;
  }

 private:
  const XmlTag& tag_;
  const std::string& what_;
  const ErrorSite& site_;
  bool arcs_;
};

}  // namespace

bool is_shape(const std::string& name) {
  static const std::set<std::string> names{"path", "polygon", "polyline", "line", "rect", "circle", "ellipse"};
  return names.count(name) > 0;
}

PathSegments shape_segments(const XmlTag& tag, const std::string& name, const std::string& what,
                            const ErrorSite& site, bool arcs_to_cubics) {
  const ShapeReader r(tag, what, site, arcs_to_cubics);
  if (name == "path") return r.path();
  if (name == "polygon" || name == "polyline") return r.points(name == "polygon");
  if (name == "line") return r.line();
  if (name == "circle" || name == "ellipse") return r.ellipse(name == "circle");
  return r.rect();
}

}  // namespace certmesh::io::svg_detail
