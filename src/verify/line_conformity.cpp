// Line elements of a Lagrange mesh file against the input curves (verify/line_conformity.hpp).
#include "certmesh/verify/line_conformity.hpp"

#include "certmesh/bezier/curve_box.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/binary64.hpp"
#include "certmesh/exact/decimal.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

namespace certmesh::verify {

namespace {

// A node as a reader sees it: its binary64 pair and the cell of reals rounding to it.
struct Node {
  Binary64 x, y;
  Point2 rounded;
  BoundingBox cell;
};

std::optional<Node> node_of(const Point2& p) {
  const auto x = nearest_binary64(p.x), y = nearest_binary64(p.y);
  if (!x || !y) return std::nullopt;
  const RationalInterval cx = rounding_interval(*x), cy = rounding_interval(*y);
  return Node{*x, *y, {to_rational(*x), to_rational(*y)}, {{cx.lo, cy.lo}, {cx.hi, cy.hi}}};
}

std::string node_text(const Node& n) { return "(" + shortest_decimal(n.x) + ", " + shortest_decimal(n.y) + ")"; }
std::string interval_text(const RationalInterval& i) { return "[" + to_decimal(i.lo, 6) + ", " + to_decimal(i.hi, 6) + "]"; }

// A conforming line element as it runs along its curve.
struct Span {
  std::size_t line = 0;
  RationalInterval start, end;  // parameter enclosures of its first and last node along the curve
  Node start_node, end_node;
};

// One enclosure per node, strictly increasing (each interval entirely after the previous
// one); greedy: the earliest that fits, which finds such a choice whenever one exists.
std::optional<std::vector<RationalInterval>> increasing(const std::vector<std::vector<RationalInterval>>& per_node) {
  std::vector<RationalInterval> chosen;
  for (const auto& options : per_node) {
    const auto it = std::find_if(options.begin(), options.end(),
                                 [&](const RationalInterval& i) { return chosen.empty() || chosen.back().hi < i.lo; });
    if (it == options.end()) return std::nullopt;
    chosen.push_back(*it);
  }
  return chosen;
}

// The net in a direction independent of how it is listed.
std::vector<Point2> canonical(std::vector<Point2> net) {
  std::vector<Point2> rev(net.rbegin(), net.rend());
  return rev < net ? rev : net;
}

// A straight edge (the elevated chord) along one side of the box.
bool straight_on_box(const std::vector<Point2>& e, const BoundingBox& box) {
  const BezierCurve chord(std::vector<Point2>{e.front(), e.back()});
  if (elevate(chord, static_cast<int>(e.size()) - 1).poles != e) return false;
  const Point2 &a = e.front(), &b = e.back();
  return (a.x == b.x && (a.x == box.lo.x || a.x == box.hi.x)) || (a.y == b.y && (a.y == box.lo.y || a.y == box.hi.y));
}

}  // namespace

LineConformity check_line_elements(const Mesh& mesh, const std::vector<std::pair<std::size_t, int>>& boundary_edges,
                                   const std::vector<LineElement>& lines, const CurveInput& input,
                                   const std::vector<bool>& not_required, int max_depth) {
  LineConformity r;
  auto note = [&](const std::string& s) {
    if (r.problems.size() < 20) r.problems.push_back(s);
  };
  auto curve_name = [&](std::size_t c) { return "curve " + std::to_string(c) + " (curve_id " + std::to_string(input.curves[c].id) + ")"; };
  for (std::size_t c = 0; c < input.curves.size(); ++c)
    r.per_curve.push_back({c, 0, 0, !(c < not_required.size() && not_required[c]), false});

  std::vector<BezierTriangle> nets;
  std::set<std::vector<Point2>> element_edges;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    nets.push_back(mesh.element(t));
    for (int l = 0; l < 3; ++l) element_edges.insert(canonical(edge_net(nets.back(), l)));
  }

  std::set<std::vector<Point2>> line_nets;
  std::vector<std::vector<Span>> spans(input.curves.size());
  std::map<std::pair<std::size_t, Point2>, CurveInBox> searched;  // (curve, node): shared end nodes once
  auto locate = [&](std::size_t c, const Node& node) -> const CurveInBox& {
    auto it = searched.find({c, node.rounded});
    if (it == searched.end()) it = searched.emplace(std::pair{c, node.rounded}, curve_in_box(input.curves[c].curve, node.cell, max_depth)).first;
    return it->second;
  };
  // Nodes of every line in parameter order (nullopt beyond the binary64 range).
  std::vector<std::optional<std::vector<Node>>> line_nodes;
  for (const LineElement& line : lines) {
    const int n = line.curve.degree();
    std::vector<Node> nodes;
    for (int k = 0; k <= n; ++k)
      if (const auto node = node_of(evaluate(line.curve, Rational(k, n)))) nodes.push_back(*node);
    line_nodes.push_back(nodes.size() == static_cast<std::size_t>(n) + 1 ? std::optional(nodes) : std::nullopt);
  }
  // Whether line i conforms to curve c: its span, or why not (undecided: "undecided ...").
  struct Verdict {
    std::optional<Span> span;
    bool undecided = false;
    std::string why;
  };
  auto conform = [&](std::size_t i, std::size_t c) -> Verdict {
    if (!line_nodes[i]) return {std::nullopt, false, "a node is beyond the binary64 range"};
    const std::vector<Node>& nodes = *line_nodes[i];
    std::vector<std::vector<RationalInterval>> per_node;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const CurveInBox& found = locate(c, nodes[k]);
      if (found.answer == Certainty::Fails)
        return {std::nullopt, false, "node " + std::to_string(k) + " " + node_text(nodes[k]) + " is not within half an ulp of the curve"};
      if (found.answer == Certainty::Undecided)
        return {std::nullopt, true, "undecided at subdivision depth " + std::to_string(max_depth)};
      per_node.push_back(found.parameters);
    }
    if (const auto up = increasing(per_node)) return {Span{i, up->front(), up->back(), nodes.front(), nodes.back()}, false, {}};
    if (const auto down = increasing(std::vector(per_node.rbegin(), per_node.rend())))
      return {Span{i, down->front(), down->back(), nodes.back(), nodes.front()}, false, {}};
    return {std::nullopt, false, "its nodes are not in parameter order along the curve"};
  };

  for (std::size_t i = 0; i < lines.size(); ++i) {
    const LineElement& line = lines[i];
    const std::vector<Point2> key = canonical(line.curve.poles);
    line_nets.insert(key);
    if (!element_edges.count(key)) ++r.not_element_edges, note(line.name + " is no edge of any triangle");
    if (line.curves.empty()) ++r.unattributed, note(line.name + " names no input curve (physical group \"curve C ...\")");
    for (const std::size_t c : line.curves) {
      if (c >= input.curves.size()) {
        ++r.unattributed;
        note(line.name + " names curve " + std::to_string(c) + ", not in the input (" + std::to_string(input.curves.size()) + " curves)");
        continue;
      }
      ++r.per_curve[c].lines;
      const Verdict v = conform(i, c);
      if (!v.span) {
        ++(v.undecided ? r.undecided : r.failed);
        note(line.name + " on " + curve_name(c) + ": " + v.why);
        continue;
      }
      ++r.conforming, ++r.per_curve[c].conforming;
      spans[c].push_back(*v.span);
    }
  }

  if (!mesh.points.empty()) {
    const BoundingBox box = bounding_box(mesh.points);
    for (const auto& [t, l] : boundary_edges) {
      const std::vector<Point2> e = edge_net(nets[t], l);
      if (line_nets.count(canonical(e))) ++r.boundary_on_lines;
      else if (straight_on_box(e, box)) ++r.boundary_on_box;
      else ++r.boundary_off, note("element " + std::to_string(t) + " edge " + std::to_string(l) + " is on the boundary but is no line element");
    }
  }

  // Why curve c is not covered by the spans (empty: covered).
  auto cover_problem = [&](std::size_t c, std::vector<Span>& sp) {
    std::sort(sp.begin(), sp.end(), [](const Span& a, const Span& b) { return a.start.lo < b.start.lo; });
    const BezierCurve& curve = input.curves[c].curve;
    std::string why;
    if (sp.empty()) why = "has no conforming line element";
    else if (!box_contains(sp.front().start_node.cell, curve.front()))
      why = "is not covered from its start: the first line element, " + lines[sp.front().line].name + ", starts at " +
            node_text(sp.front().start_node) + ", t in " + interval_text(sp.front().start);
    for (std::size_t k = 0; why.empty() && k + 1 < sp.size(); ++k) {
      const Span &a = sp[k], &b = sp[k + 1];
      if (a.end_node.rounded == b.start_node.rounded && a.end.lo == b.start.lo && a.end.hi == b.start.hi) continue;
      const bool overlap = b.start.lo < a.end.lo;
      why = std::string(overlap ? "has overlapping line elements " : "is not covered between line elements ") +
            lines[a.line].name + " (ends at " + node_text(a.end_node) + ", t in " + interval_text(a.end) + ") and " +
            lines[b.line].name + " (starts at " + node_text(b.start_node) + ", t in " + interval_text(b.start) + ")";
    }
    if (why.empty() && !box_contains(sp.back().end_node.cell, curve.back()))
      why = "is not covered to its end: the last line element, " + lines[sp.back().line].name + ", ends at " +
            node_text(sp.back().end_node) + ", t in " + interval_text(sp.back().end);
    return why;
  };
  for (std::size_t c = 0; c < input.curves.size(); ++c) {
    std::string why = cover_problem(c, spans[c]);
    if (!why.empty() && r.per_curve[c].required) {
      // MSH 2.2 gives a line element one physical group: an edge on coinciding input curves
      // is in the lowest one's group only. Lines of other curves lying on c count too.
      std::vector<Span> more = spans[c];
      for (std::size_t i = 0; i < lines.size(); ++i)
        if (std::find(lines[i].curves.begin(), lines[i].curves.end(), c) == lines[i].curves.end())
          if (const Verdict v = conform(i, c); v.span) more.push_back(*v.span);
      if (more.size() > spans[c].size() && cover_problem(c, more).empty()) why.clear();
    }
    r.per_curve[c].covered = why.empty();
    if (why.empty() || !r.per_curve[c].required) continue;
    ++r.uncovered_curves;
    note(curve_name(c) + " " + why);
  }
  return r;
}

}  // namespace certmesh::verify
