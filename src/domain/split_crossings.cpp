// Splitting straight curves at their crossings (domain/split_crossings.hpp).
#include "certmesh/domain/split_crossings.hpp"

#include "certmesh/bezier/control_hull.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/geom/predicates.hpp"
#include "certmesh/geom/segment.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

namespace certmesh::domain {

namespace {

// Parameter of a point known to lie on the straight curve c (linear in t).
Rational parameter_on(const BezierCurve& c, const Point2& p) {
  const Point2 d = c.back() - c.front();
  return dot(p - c.front(), d) / squared_length(d);
}

struct SplitRecorder {
  const CurveNetwork& net;
  std::vector<std::vector<Rational>> params;  // per curve, unsorted
  std::set<Point2> points;

  // p lies on the line of curve i; record it when it is interior to that curve.
  void add_if_interior(std::size_t i, const Point2& p) {
    const BezierCurve& c = net.curves[i].curve;
    if (p == c.front() || p == c.back()) return;
    const Rational t = parameter_on(c, p);
    if (t <= 0 || t >= 1) return;
    params[i].push_back(t);
    points.insert(p);
  }

  void consider(std::size_t i, std::size_t j) {
    const BezierCurve& a = net.curves[i].curve;
    const BezierCurve& b = net.curves[j].curve;
    const SegmentRelation rel = segment_relation(a.front(), a.back(), b.front(), b.back());
    if (rel == SegmentRelation::Overlapping) {  // collinear: cut each at the other's ends
      add_if_interior(i, b.front());
      add_if_interior(i, b.back());
      add_if_interior(j, a.front());
      add_if_interior(j, a.back());
      return;
    }
    if (rel != SegmentRelation::Crossing && rel != SegmentRelation::TouchAtEndpoint) return;
    const auto p = segment_intersection_point(a.front(), a.back(), b.front(), b.back());
    if (!p) return;
    // Crossing: interior to both; touching: interior to at most one (a T-junction).
    add_if_interior(i, *p);
    add_if_interior(j, *p);
  }
};

// The pieces of nc between the sorted distinct interior parameters `cuts`.
std::vector<NetworkCurve> pieces_of(const NetworkCurve& nc, const std::vector<Rational>& cuts) {
  std::vector<NetworkCurve> out;
  Rational s0 = 0;
  const Rational range = nc.input_t1 - nc.input_t0;
  for (std::size_t k = 0; k <= cuts.size(); ++k) {
    const Rational s1 = k < cuts.size() ? cuts[k] : Rational(1);
    NetworkCurve piece = nc;
    piece.curve = restrict_to(nc.curve, s0, s1);
    piece.input_t0 = nc.input_t0 + s0 * range;
    piece.input_t1 = nc.input_t0 + s1 * range;
    piece.is_virtual = false;
    out.push_back(std::move(piece));
    s0 = s1;
  }
  return out;
}

}  // namespace

bool is_straight(const BezierCurve& c) {
  if (c.poles.size() < 2) return false;
  const Point2& p0 = c.front();
  const Point2 d = c.back() - p0;
  if (d.x.is_zero() && d.y.is_zero()) return false;
  const Rational n(static_cast<long>(c.degree()));
  for (std::size_t i = 1; i + 1 < c.poles.size(); ++i) {
    // n (p_i - p_0) == i (p_n - p_0), division free
    if ((c.poles[i] - p0) * n != d * Rational(static_cast<long>(i))) return false;
  }
  return true;
}

std::size_t split_straight_crossings(CurveNetwork& net) {
  const std::size_t n = net.curves.size();
  std::vector<std::size_t> straight;
  for (std::size_t i = 0; i < n; ++i)
    // a straight rational curve is cut nowhere (its parameter is not the segment's)
    if (!net.curves[i].is_virtual && !net.curves[i].is_rational() && is_straight(net.curves[i].curve))
      straight.push_back(i);

  // Pairs pruned by the boxes of the segments (sweep on x), as in validate_network.
  std::vector<BoundingBox> boxes(n);
  for (std::size_t i : straight) boxes[i] = bounding_box({net.curves[i].curve.front(), net.curves[i].curve.back()});
  std::sort(straight.begin(), straight.end(), [&](std::size_t a, std::size_t b) {
    return boxes[a].lo.x < boxes[b].lo.x || (boxes[a].lo.x == boxes[b].lo.x && a < b);
  });
  SplitRecorder rec{net, std::vector<std::vector<Rational>>(n), {}};
  for (std::size_t a = 0; a < straight.size(); ++a) {
    for (std::size_t b = a + 1; b < straight.size(); ++b) {
      const std::size_t i = straight[a], j = straight[b];
      if (boxes[j].lo.x > boxes[i].hi.x) break;
      if (boxes_disjoint(boxes[i], boxes[j])) continue;
      rec.consider(std::min(i, j), std::max(i, j));
    }
  }
  // An end point of a curved curve inside a straight one: a T-contact at a rational point.
  std::vector<Point2> curved_ends;
  for (std::size_t i = 0; i < n; ++i)
    if (!net.curves[i].is_virtual && (net.curves[i].is_rational() || !is_straight(net.curves[i].curve))) {
      curved_ends.push_back(net.curves[i].curve.front());
      curved_ends.push_back(net.curves[i].curve.back());
    }
  std::sort(curved_ends.begin(), curved_ends.end());  // by x, then y
  for (std::size_t i : straight) {
    const BezierCurve& c = net.curves[i].curve;
    auto first = std::lower_bound(curved_ends.begin(), curved_ends.end(), Point2(boxes[i].lo.x, boxes[i].lo.y));
    for (auto it = first; it != curved_ends.end() && it->x <= boxes[i].hi.x; ++it)
      if (it->y >= boxes[i].lo.y && it->y <= boxes[i].hi.y && orient2d(c.front(), c.back(), *it) == 0)
        rec.add_if_interior(i, *it);
  }
  if (rec.points.empty()) return 0;

  std::vector<NetworkCurve> curves;
  curves.reserve(n + 2 * rec.points.size());
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Rational>& cuts = rec.params[i];
    if (cuts.empty()) {
      curves.push_back(std::move(net.curves[i]));
      continue;
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    for (NetworkCurve& piece : pieces_of(net.curves[i], cuts)) curves.push_back(std::move(piece));
  }
  net.curves = std::move(curves);
  net.rebuild_joints();
  return rec.points.size();
}

std::size_t merge_duplicate_curves(CurveNetwork& net) {
  // poles and weights, in the smaller of both directions
  using Key = std::pair<std::vector<Point2>, std::vector<Rational>>;
  std::map<Key, std::size_t> first;
  std::vector<NetworkCurve> kept;
  std::size_t removed = 0;
  for (NetworkCurve& nc : net.curves) {
    Key key{nc.curve.poles, nc.weights};
    Key back{{key.first.rbegin(), key.first.rend()}, {key.second.rbegin(), key.second.rend()}};
    const bool reversed = back < key;
    if (reversed) key = back;
    auto [it, fresh] = first.emplace(key, kept.size());
    if (fresh) {
      kept.push_back(std::move(nc));
      continue;
    }
    NetworkCurve& same = kept[it->second];
    const bool same_direction = same.curve.poles == nc.curve.poles && same.weights == nc.weights;
    same.aliases.push_back({nc.input_index, same_direction ? nc.input_t0 : nc.input_t1,
                            same_direction ? nc.input_t1 : nc.input_t0});
    for (const CurveAlias& a : nc.aliases)
      same.aliases.push_back(same_direction ? a : CurveAlias{a.input_index, a.input_t_end, a.input_t_start});
    ++removed;
  }
  net.curves = std::move(kept);  // the curves were moved into kept in any case
  if (removed > 0) net.rebuild_joints();
  return removed;
}

}  // namespace certmesh::domain
