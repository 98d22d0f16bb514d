// Curve edges against the input curves (verify/curve_conformity.hpp).
#include "certmesh/verify/curve_conformity.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/rational_curve.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/decimal.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <tuple>

namespace certmesh::verify {

namespace {

using Interval = std::pair<Rational, Rational>;

// How far [0, reach] is covered by the sorted intervals, and whether two of them overlap.
struct Cover {
  Rational reach = 0;
  bool overlap = false;
};

Cover cover_of(std::vector<Interval> iv) {
  std::sort(iv.begin(), iv.end());
  Cover c;
  Rational furthest = 0;  // the largest end so far, gaps included
  for (const auto& [a, b] : iv) {
    if (a < furthest) c.overlap = true;
    if (a <= c.reach) c.reach = std::max(c.reach, b);
    furthest = std::max(furthest, b);
  }
  return c;
}

// Whether the curve_edge fits the input at all (index, parameters, degree); else why not.
std::string unfit(const CurveEdge& ce, const Mesh& mesh, const CurveInput& input) {
  if (ce.curve >= input.curves.size())
    return "curve " + std::to_string(ce.curve) + " is not in the input (" + std::to_string(input.curves.size()) + " curves)";
  if (ce.triangle >= mesh.triangles.size() || ce.edge < 0 || ce.edge > 2) return "no such element edge";
  const auto in_range = [](const Rational& t) { return t >= 0 && t <= 1; };
  const int degree = input.curves[ce.curve].curve.degree();
  if (!in_range(ce.t0) || !in_range(ce.t1) || ce.t0 == ce.t1 || degree > mesh.order)
    return "parameters [" + to_fraction_string(ce.t0) + ", " + to_fraction_string(ce.t1) + "] or degree " +
           std::to_string(degree) + " do not fit an edge of order " + std::to_string(mesh.order);
  return {};
}

// The line through a != b as a canonical key: A x + B y = C scaled so that the first
// nonzero of (A, B) is 1 (equal keys: the same line).
using LineKey = std::tuple<Rational, Rational, Rational>;
LineKey line_key(const Point2& a, const Point2& b) {
  Rational A = b.y - a.y, B = a.x - b.x;
  const Rational s = A != 0 ? A : B;
  A /= s;
  B /= s;
  return {A, B, A * a.x + B * a.y};
}

// Whether p lies on the closed segment [a, b] (p on its line already).
bool within(const Point2& p, const Point2& a, const Point2& b) {
  const Rational along = dot(p - a, b - a);
  return along >= 0 && along <= squared_length(b - a);
}

// Every listed (triangle, edge) whose edge is straight must be listed for each straight
// input curve that contains it.
void check_coincident_entries(const Mesh& mesh, const CurveInput& input,
                              const std::set<std::tuple<std::size_t, int, std::size_t>>& seen, CurveConformity& r,
                              const std::function<void(const std::string&)>& note) {
  std::map<LineKey, std::vector<std::size_t>> on_line;  // straight input curves by their line
  for (std::size_t c = 0; c < input.curves.size(); ++c) {
    const BezierCurve& b = input.curves[c].curve;
    if (b.degree() == 1 && b.front() != b.back()) on_line[line_key(b.front(), b.back())].push_back(c);
  }
  if (on_line.empty()) return;
  std::set<std::pair<std::size_t, int>> done;
  for (const auto& [triangle, edge, curve] : seen) {
    if (input.curves[curve].curve.degree() != 1 || !done.insert({triangle, edge}).second) continue;
    const std::vector<Point2> net = edge_net(mesh.element(triangle), edge);
    const auto it = on_line.find(line_key(net.front(), net.back()));
    if (it == on_line.end()) continue;
    for (std::size_t other : it->second) {
      const BezierCurve& b = input.curves[other].curve;
      if (!within(net.front(), b.front(), b.back()) || !within(net.back(), b.front(), b.back())) continue;
      if (seen.count({triangle, edge, other})) continue;
      ++r.missing_coincident;
      note("element " + std::to_string(triangle) + " edge " + std::to_string(edge) + " lies on curve " +
           std::to_string(other) + " (curve_id " + std::to_string(input.curves[other].id) +
           ") but has a curve_edge only for the curves coinciding with it");
    }
  }
}

// Whether the element edge of ce is exactly its input curve on [t0, t1]. Rational mesh or
// curve: as rational curves, up to Möbius reparametrisation, elevation and scale
// (same_rational_curve), since per-point weights fix one representation per edge that need
// not be the input's (a straight side between points of different weights is a
// reparametrised line).
bool edge_reproduces(const Mesh& mesh, const CurveEdge& ce, const InputCurve& curve) {
  if (!mesh.is_rational() && !curve.is_rational())
    return edge_net(mesh.element(ce.triangle), ce.edge) ==
           elevate(restrict_to(curve.curve, ce.t0, ce.t1), mesh.order).poles;
  return same_rational_curve(restrict_to(curve.rational(), ce.t0, ce.t1),
                             edge_curve(mesh.rational_element(ce.triangle), ce.edge));
}

}  // namespace

CurveConformity check_curve_edges(const Mesh& mesh, const CurveInput& input, const std::vector<bool>& not_required) {
  CurveConformity r;
  auto note = [&](const std::string& s) {
    if (r.problems.size() < 20) r.problems.push_back(s);
  };
  std::map<std::pair<std::size_t, int>, std::vector<Interval>> sides;  // (curve, side) -> intervals
  std::set<std::tuple<std::size_t, int, std::size_t>> seen;           // (triangle, edge, curve)
  for (const CurveEdge& ce : mesh.curve_edges) {
    const std::string who = "curve_edge of element " + std::to_string(ce.triangle) + " edge " + std::to_string(ce.edge);
    if (const std::string why = unfit(ce, mesh, input); !why.empty()) {
      ++r.mismatched;
      note(who + ": " + why);
      continue;
    }
    if (!seen.insert({ce.triangle, ce.edge, ce.curve}).second) {
      ++r.duplicates;
      note(who + " is listed twice for curve " + std::to_string(ce.curve));
      continue;
    }
    if (!edge_reproduces(mesh, ce, input.curves[ce.curve])) {
      ++r.mismatched;
      note(who + " differs from curve " + std::to_string(ce.curve) + " on [" + to_fraction_string(ce.t0) + ", " +
           to_fraction_string(ce.t1) + "]");
      continue;
    }
    ++r.exact;
    sides[{ce.curve, ce.t0 < ce.t1 ? 0 : 1}].push_back({std::min(ce.t0, ce.t1), std::max(ce.t0, ce.t1)});
  }
  check_coincident_entries(mesh, input, seen, r, note);
  std::vector<std::vector<Interval>> both(input.curves.size());
  for (const auto& [key, iv] : sides) {
    const Cover c = cover_of(iv);
    ++r.covered_sides;
    if (c.reach != 1) ++r.partial_sides;
    if (c.overlap) {
      ++r.overlapping_sides;
      note("curve " + std::to_string(key.first) + " side " + std::to_string(key.second) +
           ": two curve_edges on the same side overlap");
    }
    both[key.first].insert(both[key.first].end(), iv.begin(), iv.end());
  }
  for (std::size_t c = 0; c < both.size(); ++c) {
    const Rational reach = cover_of(both[c]).reach;
    if (reach == 1) continue;
    if (c < not_required.size() && not_required[c]) {
      ++r.not_required;
      continue;
    }
    ++r.uncovered_curves;
    note("curve " + std::to_string(c) + " (curve_id " + std::to_string(input.curves[c].id) +
         ") is covered by curve_edges only on [0, " + to_fraction_string(reach) + "]");
  }
  return r;
}

}  // namespace certmesh::verify
