#include "certmesh/geom/angle.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/fixed_int.hpp"
#include "certmesh/geom/integer_predicates.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>

namespace certmesh {

RationalAngle angle_from_tan(const Rational& t) {
  if (t.sign() < 0) throw std::invalid_argument("angle_from_tan: tangent must be >= 0");
  return {Rational(1), t};
}

RationalAngle right_angle() { return {Rational(0), Rational(1)}; }

RationalAngle supplement(const RationalAngle& a) { return {-a.c, a.s}; }

RationalAngle add_angles(const RationalAngle& a, const RationalAngle& b) {
  RationalAngle sum{a.c * b.c - a.s * b.s, a.c * b.s + a.s * b.c};
  // The product direction has s < 0 for sums in (180°, 360°); s == 0 with both inputs
  // at 180° is the sum 360°, not 0°.
  const bool both_straight = a.s.is_zero() && b.s.is_zero() && a.c.sign() < 0 && b.c.sign() < 0;
  if (sum.s.sign() < 0 || both_straight) {
    throw std::logic_error("add_angles: the sum exceeds 180 degrees");
  }
  return sum;
}

RationalAngle multiply_angle(const RationalAngle& a, int k) {
  if (k < 0) throw std::invalid_argument("multiply_angle: negative factor");
  RationalAngle result{Rational(1), Rational(0)};
  for (int i = 0; i < k; ++i) result = add_angles(result, a);
  return result;
}

RationalAngle angle_between(const Point2& u, const Point2& v) {
  if ((u.x.is_zero() && u.y.is_zero()) || (v.x.is_zero() && v.y.is_zero())) {
    throw std::invalid_argument("angle_between: zero vector");
  }
  // Scaling u and v by the square of their coordinates' common denominator keeps the
  // direction and makes dot and cross integers: no gcd, in two limbs when they fit.
  const std::array<const Rational*, 4> coords{&u.x, &u.y, &v.x, &v.y};
  std::array<FixedInt<2>, 4> w;
  if (int bits = 0; align_to_fixed(coords, fixed_tier_max_bits<2>, w, bits)) {
    using namespace integer_predicates_detail;
    const SignedMagnitude<2> ux = magnitude(w[0]), uy = magnitude(w[1]), vx = magnitude(w[2]), vy = magnitude(w[3]);
    return {Rational(to_integer(dot(ux, uy, vx, vy))), Rational(to_integer(abs_of(cross(ux, uy, vx, vy))))};
  }
  const CommonDenominator cd = common_denominator_of({coords.begin(), coords.end()});
  const auto& n = cd.num;
  return {Rational(n[0] * n[2] + n[1] * n[3]), Rational(abs(n[0] * n[3] - n[1] * n[2]))};
}

namespace {

bool is_integer(const Rational& r) { return mpz_cmp_ui(mpq_denref(r.backend().data()), 1) == 0; }

}  // namespace

int compare_angles(const RationalAngle& a, const RationalAngle& b) {
  // Both directions lie in the closed upper half plane, so b is further
  // counter-clockwise than a exactly when cross(a, b) > 0 — except for the pair
  // 0° / 180°, where the cross product vanishes too.
  const bool integers = is_integer(a.c) && is_integer(a.s) && is_integer(b.c) && is_integer(b.s);
  const int side = integers ? integer_product_difference(a.c, b.s, a.s, b.c).sign() : sign_of(a.c * b.s - a.s * b.c);
  if (side != 0) return -side;
  if (sign_of(a.c * b.c + a.s * b.s) > 0) return 0;
  return a.c.sign() > 0 ? -1 : 1;
}

bool angle_at_least(const Point2& u, const Point2& v, const RationalAngle& a) {
  return compare_angles(angle_between(u, v), a) >= 0;
}

bool angle_at_most(const Point2& u, const Point2& v, const RationalAngle& a) {
  return compare_angles(angle_between(u, v), a) <= 0;
}

int compare_ccw_angle(const Point2& u, const Point2& v, const RationalAngle& a) {
  // Counter-clockwise angles in (180°, 360°) are larger than any a in [0°, 180°];
  // otherwise the ccw angle is the unsigned one.
  if (sign_of(cross(u, v)) < 0) {
    if ((u.x.is_zero() && u.y.is_zero()) || (v.x.is_zero() && v.y.is_zero())) {
      throw std::invalid_argument("compare_ccw_angle: zero vector");
    }
    return 1;
  }
  return compare_angles(angle_between(u, v), a);
}

namespace {

// Doubled signed area D and the largest dot product of the two edge vectors at a vertex.
std::pair<Rational, Rational> area_and_largest_dot(const Point2& a, const Point2& b, const Point2& c) {
  const Point2 ab = b - a, bc = c - b, ca = a - c;
  const Rational da = -dot(ab, ca), db = -dot(bc, ab), dc = -dot(ca, bc);
  return {cross(ab, -ca), std::max(da, std::max(db, dc))};
}

}  // namespace

bool triangle_all_angles_at_least(const Point2& a, const Point2& b, const Point2& c,
                                  const Rational& tan_phi) {
  if (tan_phi.sign() <= 0) throw std::invalid_argument("triangle_all_angles_at_least: tan(phi) must be > 0");
  const auto [area2, worst] = area_and_largest_dot(a, b, c);
  if (area2.sign() <= 0) return false;
  return tan_phi * worst <= area2;
}

std::optional<Rational> tan_of_smallest_angle(const Point2& a, const Point2& b, const Point2& c) {
  const auto [area2, worst] = area_and_largest_dot(a, b, c);
  if (area2.sign() <= 0) return std::nullopt;
  return area2 / worst;  // worst > 0: a non-degenerate triangle has at least two acute angles
}

}  // namespace certmesh
