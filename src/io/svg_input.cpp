// Implementation of certmesh/io/svg_input.hpp: reading (svg_walk.hpp does the work) and the
// intersection report.
#include "certmesh/io/svg_input.hpp"

#include "svg_walk.hpp"

#include "certmesh/bezier/curve_intersection.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/weighted_curve.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/read_file.hpp"

#include <algorithm>
#include <set>

namespace certmesh::io {
namespace {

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
  // rational curves (SVG circles, ellipses, arcs) are tested and located with their weights
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const BezierCurve& ci = cs[i].curve;
    const std::vector<Rational>& wi = cs[i].weights;
    if (ci.degree() >= 2) {
      const SelfIntersection si = self_intersection(ci, 16, wi);
      if (si.kind == SelfIntersectionKind::Intersect) {
        const Point2 p = si.point ? *si.point : evaluate(ci, wi, (si.where.a0 + si.where.a1) / 2);
        emit(labels[i], labels[i], labels[i] + ": curve " + std::to_string(i) + " crosses itself near " + where(p));
      } else if (si.kind == SelfIntersectionKind::Undecided) {
        emit(labels[i], labels[i], labels[i] + ": curve " + std::to_string(i) + " may cross itself (undecided)");
      }
    }
    for (std::size_t j = i + 1; j < cs.size(); ++j) {
      if (!boxes_meet(boxes[i], boxes[j])) continue;
      const CurveIntersection x = intersect(ci, cs[j].curve, 24, wi, cs[j].weights);
      const std::string pair = labels[i] == labels[j] ? labels[i] + " crosses itself"
                                                      : labels[i] + " and " + labels[j];
      if (x.kind == IntersectionKind::Intersect) {
        const Point2 p = x.point ? *x.point : evaluate(ci, wi, (x.where.a0 + x.where.a1) / 2);
        emit(labels[i], labels[j], pair + (x.overlap ? ": curves overlap" : ": curves intersect") + " near " + where(p) +
                                       " (curves " + std::to_string(i) + ", " + std::to_string(j) + ")");
      } else if (x.kind == IntersectionKind::Undecided) {
        // a zero angle at its joint, else the middle of the undecided pieces
        const Point2 p = x.point ? *x.point : evaluate(ci, wi, (x.where.a0 + x.where.a1) / 2);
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
  SvgReadResult r = svg_detail::walk_svg(text, source_name, options);
  if (r.curves.curves.empty()) {
    std::string message = source_name + ": the drawing has no curves (paths, polygons, rectangles, lines...)";
    for (const auto& note : r.notes) message += "; " + note;
    throw InputError(message, file_site(source_name));
  }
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
