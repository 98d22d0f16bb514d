// Exact corner angles of a Bézier triangle (bezier/corner_angles.hpp).
#include "certmesh/bezier/corner_angles.hpp"

#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/fixed_int.hpp"
#include "certmesh/geom/integer_predicates.hpp"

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

// The same on fixed-width integers when a corner's coordinates align within 125 bits (the
// usual dyadic mesh points): legs below 2^126, dot and cross below 2^253 in four limbs, the
// comparison products in eight; no allocation before the one quotient. Where a corner does
// not align (aligned() false), the Integer route above decides.
struct FixedCornerCot {
  FixedInt<4> dot, cross;
  bool valid = false;  // cross > 0
};
using Aligned = std::array<FixedInt<2>, 6>;

// One corner of aligned coordinates c (x then y of v, p, q at offsets iv, ip, iq).
FixedCornerCot fixed_corner_cot(const Aligned& c, std::size_t iv, std::size_t ip, std::size_t iq) {
  using namespace integer_predicates_detail;
  const SignedMagnitude<2> ax = diff(c[ip], c[iv]), ay = diff(c[ip + 1], c[iv + 1]);
  const SignedMagnitude<2> bx = diff(c[iq], c[iv]), by = diff(c[iq + 1], c[iv + 1]);
  FixedCornerCot out{dot(ax, ay, bx, by), cross(ax, ay, bx, by)};
  out.valid = sign_of(out.cross) > 0;
  return out;
}

bool aligned(const std::array<const Point2*, 3>& pts, Aligned& c) {
  int bits = 0;
  return align_to_fixed({&pts[0]->x, &pts[0]->y, &pts[1]->x, &pts[1]->y, &pts[2]->x, &pts[2]->y},
                        fixed_tier_max_bits<2>, c, bits);
}

// smallest_of for fixed corners.
std::optional<Rational> fixed_smallest(const std::array<FixedCornerCot, 3>& cots) {
  const FixedCornerCot* worst = nullptr;
  for (const FixedCornerCot& c : cots) {
    if (!c.valid) return std::nullopt;
    if (!worst || compare(mul(c.dot, worst->cross), mul(worst->dot, c.cross)) > 0) worst = &c;
  }
  return Rational(to_integer(worst->dot), to_integer(worst->cross));
}

// The (corner, towards the next corner, towards the previous one) control points of t.
std::array<std::array<const Point2*, 3>, 3> corner_legs(const BezierTriangle& t) {
  const int n = t.degree;
  const auto at = [&](int i, int j) { return &t.at(i, j, n - i - j); };
  return {{{at(n, 0), at(n - 1, 1), at(n - 1, 0)}, {at(0, n), at(0, n - 1), at(1, n - 1)}, {at(0, 0), at(1, 0), at(0, 1)}}};
}

}  // namespace

std::array<std::optional<Rational>, 3> corner_angle_cots(const BezierTriangle& t) {
  std::array<std::optional<Rational>, 3> out;
  const CornerCots cots = scaled_corner_cots(t);
  for (std::size_t c = 0; c < 3; ++c)
    if (cots[c]) out[c] = Rational(cots[c]->dot, cots[c]->cross);
  return out;
}

std::optional<Rational> smallest_corner_angle_cot(const BezierTriangle& t) {
  require_triangle_net(t, "corner_angle_cots");
  if (t.degree >= 1) {
    // each corner over its own denominator (the cots are quotients: scales cancel)
    std::array<FixedCornerCot, 3> cots;
    bool fits = true;
    const auto legs = corner_legs(t);
    for (std::size_t k = 0; k < 3 && fits; ++k) {
      Aligned c;
      fits = aligned(legs[k], c);
      if (fits) cots[k] = fixed_corner_cot(c, 0, 2, 4);
    }
    if (fits) return fixed_smallest(cots);
  }
  return smallest_of(scaled_corner_cots(t));
}

std::optional<Rational> smallest_corner_angle_cot(const Point2& a, const Point2& b, const Point2& c) {
  // the legs are the edges: one alignment of the three corners serves all of them
  if (Aligned v; aligned({&a, &b, &c}, v))
    return fixed_smallest({fixed_corner_cot(v, 0, 2, 4), fixed_corner_cot(v, 2, 4, 0), fixed_corner_cot(v, 4, 0, 2)});
  return smallest_of(scaled_corner_cots(a, b, c));
}

}  // namespace certmesh
