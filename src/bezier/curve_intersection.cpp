// Curve/curve intersection by breadth-first subdivision with exact tests (see header).
#include "certmesh/bezier/curve_intersection.hpp"

#include "certmesh/bezier/bernstein.hpp"
#include "certmesh/bezier/control_hull.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/direction_cone.hpp"
#include "certmesh/bezier/polynomial.hpp"
#include "certmesh/geom/segment.hpp"

#include <algorithm>
#include <memory>

namespace certmesh {

const char* to_string(IntersectionKind kind) {
  switch (kind) {
    case IntersectionKind::Disjoint: return "disjoint";
    case IntersectionKind::MeetAtSharedEndpoints: return "meet at shared end points";
    case IntersectionKind::Intersect: return "intersect";
    case IntersectionKind::Undecided: return "undecided";
  }
  return "?";
}

const char* to_string(SelfIntersectionKind kind) {
  switch (kind) {
    case SelfIntersectionKind::Simple: return "simple";
    case SelfIntersectionKind::Intersect: return "intersect";
    case SelfIntersectionKind::Undecided: return "undecided";
  }
  return "?";
}

namespace {

// Pairs alive on one subdivision level beyond this mean coincident or tangent arcs that
// the tests cannot separate: stop there (Undecided) instead of growing without bound.
constexpr std::size_t kMaxPairsPerLevel = 4096;

// A piece of one input curve over [t0, t1], with its cached tests data and halves.
struct Piece {
  BezierCurve c;
  std::vector<Rational> w;  // empty: polynomial (bezier/weighted_curve.hpp)
  Rational t0, t1;
  BoundingBox box;
  mutable std::optional<std::vector<Point2>> hull_cache;  // only when boxes overlap
  mutable std::shared_ptr<const Piece> left, right;

  Piece(WeightedCurve curve, Rational a, Rational b)
      : c(std::move(curve.curve)), w(std::move(curve.weights)), t0(std::move(a)), t1(std::move(b)),
        box(bounding_box(c.poles)) {}

  const std::vector<Point2>& hull() const {
    if (!hull_cache) hull_cache = convex_hull(c.poles);
    return *hull_cache;
  }

  const Point2& end_point(int e) const { return e == 0 ? c.front() : c.back(); }
  const Rational& end_parameter(int e) const { return e == 0 ? t0 : t1; }
  // The end is an end of the input curve (a possible joint), not a subdivision point.
  bool is_curve_end(int e) const { return e == 0 ? sign_of(t0) == 0 : t1 == 1; }

  void ensure_halves() const {
    if (left) return;
    auto h = split(c, w, Rational(1, 2));
    const Rational mid = (t0 + t1) / 2;
    left = std::make_shared<const Piece>(std::move(h.first), t0, mid);
    right = std::make_shared<const Piece>(std::move(h.second), mid, t1);
  }
};
using PiecePtr = std::shared_ptr<const Piece>;

struct Pair {
  PiecePtr a, b;
};

ParameterBox box_of(const Piece& a, const Piece& b) { return {a.t0, a.t1, b.t0, b.t1}; }

// The strip parallel to the chord p_0 -> p_n holding all poles: lo <= dot(normal, x) <= hi.
struct Strip {
  Point2 normal;
  Rational lo, hi;
};

std::optional<Strip> chord_strip(const BezierCurve& c) {
  const Point2 d = c.back() - c.front();
  if (is_zero_vector(d)) return std::nullopt;
  Strip s{Point2(-d.y, d.x), Rational(0), Rational(0)};
  s.lo = s.hi = dot(s.normal, c.front());
  for (const Point2& p : c.poles) {
    Rational v = dot(s.normal, p);
    if (v < s.lo) s.lo = v;
    if (v > s.hi) s.hi = std::move(v);
  }
  return s;
}

// -1 / +1 strictly below / above the strip, 0 inside it.
int side_of(const Strip& s, const Point2& p) {
  const Rational v = dot(s.normal, p);
  return v < s.lo ? -1 : (v > s.hi ? 1 : 0);
}

bool ends_on_opposite_sides(const Strip& s, const BezierCurve& c) {
  const int s0 = side_of(s, c.front()), s1 = side_of(s, c.back());
  return s0 != 0 && s1 != 0 && s0 != s1;
}

// The parallelogram certificate of the header (step 4).
bool certified_crossing(const BezierCurve& a, const BezierCurve& b) {
  const auto sa = chord_strip(a);
  const auto sb = chord_strip(b);
  return sa && sb && ends_on_opposite_sides(*sb, a) && ends_on_opposite_sides(*sa, b);
}

// Poles seen from the joint P at end `e` of c, nearest first, without P itself.
std::vector<Point2> vectors_from_joint(const BezierCurve& c, int e, const Point2& p) {
  std::vector<Point2> v;
  v.reserve(c.poles.size());
  const std::size_t m = c.poles.size();
  for (std::size_t k = 0; k < m; ++k) {
    const Point2& q = c.poles[e == 0 ? k : m - 1 - k];
    if (q != p) v.push_back(q - p);
  }
  return v;
}

struct Search {
  const WeightedCurve& a;  // the input curves (common degree), for widened pieces
  const WeightedCurve& b;
  int max_depth;
  std::vector<Point2> joints;
  std::optional<CurveIntersection> open;

  // tangent_joint: the joint of a zero angle that left the pair open, if that is why
  void leave_open(const Piece& pa, const Piece& pb, const std::optional<Point2>& tangent_joint = std::nullopt) {
    if (open) return;
    open = CurveIntersection{};
    open->kind = IntersectionKind::Undecided;
    open->where = box_of(pa, pb);
    open->tangent_at_joint = tangent_joint.has_value();
    open->point = tangent_joint;
  }
  void add_joint(const Point2& p) {
    if (std::find(joints.begin(), joints.end(), p) == joints.end()) joints.push_back(p);
  }
};

CurveIntersection hit(ParameterBox where) {
  CurveIntersection r;
  r.kind = IntersectionKind::Intersect;
  r.where = std::move(where);
  return r;
}

// Step 4 with one piece widened to [t - w/2, t + w/2] around each of its subdivision
// points t inside the other piece's box (w its parameter length): a crossing exactly at
// t is never strictly inside the unwidened pieces.
std::optional<CurveIntersection> widened_crossing(const Piece& pa, const Piece& pb, const Search& s) {
  for (int side = 0; side < 2; ++side) {
    const Piece& p = side == 0 ? pa : pb;
    const Piece& q = side == 0 ? pb : pa;
    const WeightedCurve& whole = side == 0 ? s.a : s.b;
    const Rational half_width = (p.t1 - p.t0) / 2;
    for (int e = 0; e < 2; ++e) {
      if (p.is_curve_end(e)) continue;
      if (boxes_disjoint(BoundingBox{p.end_point(e), p.end_point(e)}, q.box)) continue;
      const Rational& t = p.end_parameter(e);
      const Rational lo = std::max(Rational(0), t - half_width);
      const Rational hi = std::min(Rational(1), t + half_width);
      const BezierCurve wide = restrict_to(whole.curve, whole.weights, lo, hi).curve;
      if (side == 0 ? certified_crossing(wide, q.c) : certified_crossing(q.c, wide))
        return hit(side == 0 ? ParameterBox{lo, hi, q.t0, q.t1} : ParameterBox{q.t0, q.t1, lo, hi});
    }
  }
  return std::nullopt;
}

// Decides one pair or appends its four children to `next`; an intersection ends the search.
std::optional<CurveIntersection> examine(const Pair& pair, int depth, Search& s, std::vector<Pair>& next) {
  const Piece& pa = *pair.a;
  const Piece& pb = *pair.b;
  if ((pa.c.poles == pb.c.poles && pa.w == pb.w) ||
      (std::equal(pa.c.poles.begin(), pa.c.poles.end(), pb.c.poles.rbegin()) &&
       std::equal(pa.w.begin(), pa.w.end(), pb.w.rbegin(), pb.w.rend()))) {
    CurveIntersection r = hit(box_of(pa, pb));
    r.overlap = true;
    return r;
  }
  struct Joint { int ea, eb; };
  std::vector<Joint> joints;
  for (int ea = 0; ea < 2; ++ea)
    for (int eb = 0; eb < 2; ++eb) {
      if (pa.end_point(ea) != pb.end_point(eb)) continue;
      if (pa.is_curve_end(ea) && pb.is_curve_end(eb)) {
        joints.push_back({ea, eb});
        continue;
      }
      CurveIntersection r = hit({pa.end_parameter(ea), pa.end_parameter(ea), pb.end_parameter(eb),
                                 pb.end_parameter(eb)});
      r.point = pa.end_point(ea);
      return r;
    }
  if (boxes_disjoint(pa.box, pb.box) || hulls_disjoint(pa.hull(), pb.hull())) return std::nullopt;

  if (joints.size() == 1) {
    const Point2& p = pa.end_point(joints[0].ea);
    const auto va = vectors_from_joint(pa.c, joints[0].ea, p);
    const auto vb = vectors_from_joint(pb.c, joints[0].eb, p);
    const auto ca = pointed_cone(va);
    const auto cb = pointed_cone(vb);
    if (ca && cb && !cones_overlap(*ca, *cb)) {
      s.add_joint(p);
      return std::nullopt;
    }
    // The first vectors are the tangent directions at P (lowest non-vanishing derivative).
    if (sign_of(cross(va.front(), vb.front())) == 0 && sign_of(dot(va.front(), vb.front())) > 0) {
      s.leave_open(pa, pb, p);
      return std::nullopt;
    }
  } else if (joints.empty()) {
    if (certified_crossing(pa.c, pb.c)) return hit(box_of(pa, pb));
    if (depth >= 2)
      if (auto r = widened_crossing(pa, pb, s)) return r;
  }
  if (depth >= s.max_depth) {
    s.leave_open(pa, pb);
    return std::nullopt;
  }
  pa.ensure_halves();
  pb.ensure_halves();
  for (const PiecePtr& x : {pa.left, pa.right})
    for (const PiecePtr& y : {pb.left, pb.right}) next.push_back({x, y});
  return std::nullopt;
}

Rational segment_parameter(const BezierCurve& s, const Point2& p) {
  const Point2 d = s.back() - s.front();
  return dot(p - s.front(), d) / squared_length(d);
}

// Two straight segments, exactly (geom/segment.hpp).
CurveIntersection intersect_segments(const BezierCurve& a, const BezierCurve& b) {
  CurveIntersection r;
  switch (segment_relation(a.front(), a.back(), b.front(), b.back())) {
    case SegmentRelation::Disjoint:
      r.kind = IntersectionKind::Disjoint;
      return r;
    case SegmentRelation::Overlapping:
      r.kind = IntersectionKind::Intersect;
      r.overlap = true;
      return r;
    case SegmentRelation::Crossing:
    case SegmentRelation::TouchAtEndpoint: break;
  }
  const Point2 p = *segment_intersection_point(a.front(), a.back(), b.front(), b.back());
  const bool end_of_a = p == a.front() || p == a.back();
  const bool end_of_b = p == b.front() || p == b.back();
  if (end_of_a && end_of_b) {
    r.kind = IntersectionKind::MeetAtSharedEndpoints;
    r.joints.push_back(p);
    return r;
  }
  const Rational ta = segment_parameter(a, p), tb = segment_parameter(b, p);
  r.kind = IntersectionKind::Intersect;
  r.where = {ta, ta, tb, tb};
  r.point = p;
  return r;
}

// An end point E of `a` on `b` at a parameter strictly inside (0, 1) (a T-contact that
// halving at 1/2 cannot hit): a root of gcd(x_b - E.x, y_b - E.y) in (0, 1). Roots at
// 0 and 1 are joints (b's end is E) and are divided out first.
std::optional<CurveIntersection> end_point_on_curve(const BezierCurve& a, const WeightedCurve& b, bool swapped,
                                                    int max_depth) {
  for (int e = 0; e < 2; ++e) {
    const Point2& p = e == 0 ? a.front() : a.back();
    std::vector<Rational> bx, by;
    for (const Point2& q : seen_from(b.curve, b.weights, p).poles) {
      bx.push_back(q.x - p.x);
      by.push_back(q.y - p.y);
    }
    PowerPolynomial g = polynomial_gcd(power_from_bernstein(bx), power_from_bernstein(by));
    for (const Rational& end : {Rational(0), Rational(1)})
      while (g.size() > 1 && sign_of(evaluate_power(g, end)) == 0) g = divide(g, PowerPolynomial{-end, Rational(1)}).first;
    if (g.size() <= 1) continue;
    const Rational width = Rational(1) / Rational(Integer(1) << (max_depth > 0 ? max_depth : 1));
    const auto root = first_root(g, Rational(0), Rational(1), width);
    if (!root) continue;
    const Rational t(e);
    CurveIntersection r = hit(swapped ? ParameterBox{root->lo, root->hi, t, t} : ParameterBox{t, t, root->lo, root->hi});
    r.point = p;
    return r;
  }
  return std::nullopt;
}

// A segment with its linear parameterisation, possibly degree-elevated.
bool is_straight(const BezierCurve& c) {
  return c.degree() == 1 || (c.front() != c.back() && c == elevate(BezierCurve({c.front(), c.back()}), c.degree()));
}

}  // namespace

CurveIntersection intersect(const BezierCurve& a_in, const BezierCurve& b_in, int max_depth,
                            const std::vector<Rational>& a_weights, const std::vector<Rational>& b_weights) {
  require_nondegenerate(a_in, "intersect (first curve)");
  require_nondegenerate(b_in, "intersect (second curve)");
  if (boxes_disjoint(bounding_box(a_in.poles), bounding_box(b_in.poles))) {
    CurveIntersection r;
    r.kind = IntersectionKind::Disjoint;
    return r;
  }
  // The segment tests read the other curve's polynomial form; a straight rational curve
  // is the segment as a point set, so it may be the segment side (only `where` differs).
  if (a_in.degree() == 1 && b_in.degree() == 1) return intersect_segments(a_in, b_in);
  if (is_straight(a_in) && b_weights.empty())
    if (auto r = intersect_segment_curve(a_in.front(), a_in.back(), b_in, max_depth)) return *r;
  if (is_straight(b_in) && a_weights.empty())
    if (auto r = intersect_segment_curve(b_in.front(), b_in.back(), a_in, max_depth)) {
      r->where = {r->where.b0, r->where.b1, r->where.a0, r->where.a1};
      return *r;
    }
  // A common degree makes identical arcs have identical poles.
  const int n = std::max(a_in.degree(), b_in.degree());
  const WeightedCurve a = elevate(a_in, a_weights, n), b = elevate(b_in, b_weights, n);

  Search s{a, b, max_depth, {}, std::nullopt};
  std::vector<Pair> level{{std::make_shared<const Piece>(a, Rational(0), Rational(1)),
                           std::make_shared<const Piece>(b, Rational(0), Rational(1))}};
  std::vector<Pair> next;
  for (int depth = 0; !level.empty(); ++depth) {
    if (level.size() > kMaxPairsPerLevel) {
      s.leave_open(*level.front().a, *level.front().b);
      break;
    }
    next.clear();
    for (const Pair& pair : level)
      if (auto r = examine(pair, depth, s, next)) {
        r->joints = s.joints;
        return *r;
      }
    level.swap(next);
  }
  if (s.open) {
    // Before giving up: the exact test for end points touching the other curve.
    auto contact = end_point_on_curve(a.curve, b, false, max_depth);
    if (!contact) contact = end_point_on_curve(b.curve, a, true, max_depth);
    if (contact) {
      contact->joints = s.joints;
      return *contact;
    }
    s.open->joints = s.joints;
    return *s.open;
  }
  CurveIntersection r;
  r.kind = s.joints.empty() ? IntersectionKind::Disjoint : IntersectionKind::MeetAtSharedEndpoints;
  r.joints = s.joints;
  return r;
}

namespace {

// Maps a parameter of the piece over [t0, t1] (own parameter u) to the whole curve.
Rational to_whole(const Rational& t0, const Rational& t1, const Rational& u) { return t0 + (t1 - t0) * u; }

}  // namespace

SelfIntersection self_intersection(const BezierCurve& c, int max_depth, const std::vector<Rational>& weights) {
  require_nondegenerate(c, "self_intersection");
  SelfIntersection result;
  result.closed = c.front() == c.back();
  std::optional<SelfIntersection> open;
  struct Job {
    BezierCurve piece;
    std::vector<Rational> w;
    Rational t0, t1;
    int depth;
  };
  std::vector<Job> stack{{c, weights, Rational(0), Rational(1), 0}};
  const Rational half(1, 2);
  while (!stack.empty()) {
    Job job = std::move(stack.back());
    stack.pop_back();
    const bool whole = job.depth == 0;
    if (!whole && job.piece.front() == job.piece.back()) {  // a closed sub-arc: c(t0) == c(t1)
      result.kind = SelfIntersectionKind::Intersect;
      result.where = {job.t0, job.t0, job.t1, job.t1};
      result.point = job.piece.front();
      return result;
    }
    if (job.piece.degree() <= 1 || pointed_cone(bernstein_derivative(job.piece.poles))) continue;
    if (job.depth >= max_depth) {
      if (!open) {
        open = result;
        open->kind = SelfIntersectionKind::Undecided;
        open->where = {job.t0, job.t1, job.t0, job.t1};
      }
      continue;
    }
    auto halves = split(job.piece, job.w, half);
    const Rational mid = (job.t0 + job.t1) / 2;
    const CurveIntersection r =
        intersect(halves.first.curve, halves.second.curve, max_depth, halves.first.weights, halves.second.weights);
    const ParameterBox where{to_whole(job.t0, mid, r.where.a0), to_whole(job.t0, mid, r.where.a1),
                             to_whole(mid, job.t1, r.where.b0), to_whole(mid, job.t1, r.where.b1)};
    if (r.kind == IntersectionKind::Intersect) {
      result.kind = SelfIntersectionKind::Intersect;
      result.where = where;
      result.point = r.point;
      result.overlap = r.overlap;
      return result;
    }
    if (r.kind == IntersectionKind::Undecided && !open) {
      open = result;
      open->kind = SelfIntersectionKind::Undecided;
      open->where = where;
    }
    stack.push_back({std::move(halves.second.curve), std::move(halves.second.weights), mid, job.t1, job.depth + 1});
    stack.push_back({std::move(halves.first.curve), std::move(halves.first.weights), job.t0, mid, job.depth + 1});
  }
  if (open) return *open;
  result.kind = SelfIntersectionKind::Simple;
  return result;
}

}  // namespace certmesh
