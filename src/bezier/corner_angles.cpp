// Exact corner angles of a Bézier triangle (bezier/corner_angles.hpp).
#include "certmesh/bezier/corner_angles.hpp"

#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/bits.hpp"

namespace certmesh {

namespace {

// dot(a, b) and cross(a, b) of one corner's legs, scaled by one positive factor (the square of
// the common denominator of the three points' coordinates, so that everything is an Integer
// and no gcd is taken): their quotient is the cot, unchanged by the scale.
struct CornerCot {
  Integer dot, cross;
};

using CornerCots = std::array<std::optional<CornerCot>, 3>;

// The corner's legs v -> p and v -> q over one denominator (cd.num holds v, p, q at
// offsets iv, ip, iq, each x then y).
std::optional<CornerCot> corner_cot(const CommonDenominator& cd, std::size_t iv, std::size_t ip, std::size_t iq) {
  const Integer ax = cd.num[ip] - cd.num[iv], ay = cd.num[ip + 1] - cd.num[iv + 1];
  const Integer bx = cd.num[iq] - cd.num[iv], by = cd.num[iq + 1] - cd.num[iv + 1];
  Integer cross = ax * by - ay * bx;
  if (cross.sign() <= 0) return std::nullopt;
  return CornerCot{ax * bx + ay * by, std::move(cross)};
}

CornerCots scaled_corner_cots(const BezierTriangle& t) {
  require_triangle_net(t, "corner_angle_cots");
  if (t.degree < 1) throw InputError("corner_angle_cots: a Bézier triangle of degree 0 has no edges");
  const int n = t.degree;
  // (corner, towards the next corner, towards the previous one) as multi-indices (i, j).
  const std::array<std::array<std::array<int, 2>, 3>, 3> legs{{
      {{{n, 0}, {n - 1, 1}, {n - 1, 0}}},  // v0: towards v1, towards v2
      {{{0, n}, {0, n - 1}, {1, n - 1}}},  // v1: towards v2, towards v0
      {{{0, 0}, {1, 0}, {0, 1}}},          // v2: towards v0, towards v1
  }};
  CornerCots cots;
  for (int c = 0; c < 3; ++c) {
    const auto& l = legs[static_cast<std::size_t>(c)];
    const Point2& v = t.at(l[0][0], l[0][1], n - l[0][0] - l[0][1]);
    const Point2& p = t.at(l[1][0], l[1][1], n - l[1][0] - l[1][1]);
    const Point2& q = t.at(l[2][0], l[2][1], n - l[2][0] - l[2][1]);
    cots[static_cast<std::size_t>(c)] = corner_cot(common_denominator_of({&v.x, &v.y, &p.x, &p.y, &q.x, &q.y}), 0, 2, 4);
  }
  return cots;
}

// The same for a straight triangle: its legs are its edges (over n in any elevation), so
// one denominator of the three corners serves all of them.
CornerCots scaled_corner_cots(const Point2& a, const Point2& b, const Point2& c) {
  const CommonDenominator cd = common_denominator_of({&a.x, &a.y, &b.x, &b.y, &c.x, &c.y});
  return {corner_cot(cd, 0, 2, 4), corner_cot(cd, 2, 4, 0), corner_cot(cd, 4, 0, 2)};
}

std::optional<Rational> smallest_of(const CornerCots& cots) {
  // Compared by cross-multiplication (the crosses are > 0); one quotient at the end.
  const CornerCot* worst = nullptr;
  for (const auto& c : cots) {
    if (!c) return std::nullopt;
    if (!worst || c->dot * worst->cross > worst->dot * c->cross) worst = &*c;
  }
  return Rational(worst->dot, worst->cross);
}

}  // namespace

std::array<std::optional<Rational>, 3> corner_angle_cots(const BezierTriangle& t) {
  std::array<std::optional<Rational>, 3> out;
  const CornerCots cots = scaled_corner_cots(t);
  for (std::size_t c = 0; c < 3; ++c)
    if (cots[c]) out[c] = Rational(cots[c]->dot, cots[c]->cross);
  return out;
}

std::optional<Rational> smallest_corner_angle_cot(const BezierTriangle& t) { return smallest_of(scaled_corner_cots(t)); }

std::optional<Rational> smallest_corner_angle_cot(const Point2& a, const Point2& b, const Point2& c) {
  return smallest_of(scaled_corner_cots(a, b, c));
}

}  // namespace certmesh
