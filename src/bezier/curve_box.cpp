// Parameters of a curve inside a box (bezier/curve_box.hpp).
#include "certmesh/bezier/curve_box.hpp"

#include "certmesh/bezier/curve_ops.hpp"

#include <algorithm>

namespace certmesh {

namespace {

enum class PieceState { Inside, Witness, Open };

struct Piece {
  Rational a, b;
  BezierCurve curve;
  PieceState state = PieceState::Open;
  bool tight = false;  // control box within the box grown by its larger side
};

// Coordinate k (0: x, 1: y) of p.
const Rational& coord(const Point2& p, int k) { return k == 0 ? p.x : p.y; }

// The control range of coordinate k inside the box's range, and the end values of the
// other coordinate on both sides of (or in) its range: by intermediate values some
// parameter of the piece maps into the box.
bool crosses(const BezierCurve& c, const BoundingBox& box, int k) {
  for (const Point2& p : c.poles)
    if (coord(p, k) < coord(box.lo, k) || coord(p, k) > coord(box.hi, k)) return false;
  const int o = 1 - k;
  const Rational& u = coord(c.front(), o);
  const Rational& v = coord(c.back(), o);
  return std::min(u, v) <= coord(box.hi, o) && std::max(u, v) >= coord(box.lo, o);
}

// Dropped (nullopt) or classified.
std::optional<PieceState> classify(const BezierCurve& c, const BoundingBox& box) {
  if (boxes_disjoint(bounding_box(c.poles), box)) return std::nullopt;
  if (std::all_of(c.poles.begin(), c.poles.end(), [&](const Point2& p) { return box_contains(box, p); }))
    return PieceState::Inside;
  if (box_contains(box, c.front()) || box_contains(box, c.back()) || crosses(c, box, 0) || crosses(c, box, 1))
    return PieceState::Witness;
  return PieceState::Open;
}

// Grown by the larger side on both axes, at least by `floor`: a cell can be far thinner in
// one coordinate than the other (around 0 a binary64 cell is 2^-1074 wide).
bool is_tight(const BezierCurve& c, const BoundingBox& box, const Rational& floor) {
  const Rational w = box.hi.x - box.lo.x, h = box.hi.y - box.lo.y;
  const Rational g = std::max({w, h, floor});
  const BoundingBox near{{box.lo.x - g, box.lo.y - g}, {box.hi.x + g, box.hi.y + g}};
  const BoundingBox cb = bounding_box(c.poles);
  return box_contains(near, cb.lo) && box_contains(near, cb.hi);
}

Piece make_piece(const Rational& a, const Rational& b, BezierCurve c, PieceState s, const BoundingBox& box,
                 const Rational& floor) {
  const bool tight = is_tight(c, box, floor);
  return {a, b, std::move(c), s, tight};
}

struct Component {
  std::size_t begin, end;  // pieces [begin, end), sorted by parameter
  bool witnessed = false;
};

std::vector<Component> components_of(const std::vector<Piece>& pieces) {
  std::vector<Component> out;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (out.empty() || pieces[out.back().end - 1].b != pieces[i].a) out.push_back({i, i, false});
    out.back().end = i + 1;
    if (pieces[i].state != PieceState::Open) out.back().witnessed = true;
  }
  return out;
}

}  // namespace

bool box_contains(const BoundingBox& b, const Point2& p) {
  return b.lo.x <= p.x && p.x <= b.hi.x && b.lo.y <= p.y && p.y <= b.hi.y;
}

CurveInBox curve_in_box(const BezierCurve& c, const BoundingBox& box, int max_depth) {
  CurveInBox r;
  std::vector<Piece> pieces;  // sorted by parameter, disjoint interiors
  // 2^-64 of the curve's size: far below any distance between the nodes of a mesh.
  const BoundingBox whole = bounding_box(c.poles);
  Rational floor = std::max(whole.hi.x - whole.lo.x, whole.hi.y - whole.lo.y);
  mpq_div_2exp(floor.backend().data(), floor.backend().data(), 64);
  if (const auto s = classify(c, box)) pieces.push_back(make_piece(0, 1, c, *s, box, floor));
  const Rational half(1, 2);
  for (int level = 0;; ++level) {
    const std::vector<Component> comps = components_of(pieces);
    if (comps.empty()) {
      r.answer = Certainty::Fails;
      return r;
    }
    const bool all_tight = std::all_of(pieces.begin(), pieces.end(), [](const Piece& p) { return p.tight; });
    if (all_tight && std::all_of(comps.begin(), comps.end(), [](const Component& k) { return k.witnessed; })) {
      r.answer = Certainty::Holds;
      for (const Component& k : comps) r.parameters.push_back({pieces[k.begin].a, pieces[k.end - 1].b});
      return r;
    }
    if (level == max_depth) return r;
    std::vector<Piece> next;
    for (const Component& k : comps)
      for (std::size_t i = k.begin; i < k.end; ++i) {
        Piece& p = pieces[i];
        if (p.tight && (k.witnessed || p.state != PieceState::Open)) {
          next.push_back(std::move(p));
          continue;
        }
        auto [left, right] = split(p.curve, half);
        const Rational mid = (p.a + p.b) * half;
        if (const auto s = classify(left, box)) next.push_back(make_piece(p.a, mid, std::move(left), *s, box, floor));
        if (const auto s = classify(right, box)) next.push_back(make_piece(mid, p.b, std::move(right), *s, box, floor));
      }
    pieces = std::move(next);
  }
}

}  // namespace certmesh
