// Tests of geom: orientation/in-circle, segment relations, rational angles, linear
// MIPS, exact and grid-rounded circumcenters. Seeded random exact data; expected values
// come from independent formulas or from constructions with known angles.
#include <doctest/doctest.h>

#include "certmesh/geom/angle_degrees.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/geom/bounding_box.hpp"
#include "certmesh/geom/circumcenter.hpp"
#include "certmesh/geom/integer_predicates.hpp"
#include "certmesh/geom/mips.hpp"
#include "certmesh/geom/predicates.hpp"
#include "certmesh/geom/segment.hpp"

#include <random>
#include <vector>

using namespace certmesh;

namespace {

Integer random_integer(std::mt19937& rng, int bits) {
  Integer z = 0;
  for (int i = 0; i < bits; i += 16) z = z * 65536 + Integer(rng() & 0xffffu);
  z = z % (Integer(1) << bits);
  return (rng() & 1u) ? Integer(-z) : z;
}

Rational random_coordinate(std::mt19937& rng, int bits) {
  const Integer q = abs(random_integer(rng, 1 + bits / 4)) + 1;
  return Rational(random_integer(rng, bits), q);
}

Point2 random_point(std::mt19937& rng, int bits) {
  const Rational x = random_coordinate(rng, bits);
  return {x, random_coordinate(rng, bits)};
}

Point2 small_point(std::mt19937& rng, int range) {
  std::uniform_int_distribution<int> d(-range, range);
  const int x = d(rng);
  return {Rational(x), Rational(d(rng))};
}

Point2 P(long x, long y) { return {Rational(x), Rational(y)}; }

// 3x3 determinant |a 1; b 1; c 1| expanded along the last column.
Rational det3(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x * c.y - b.y * c.x) - (a.x * c.y - a.y * c.x) + (a.x * b.y - a.y * b.x);
}

// Independent cosine comparison: -1/0/+1 as angle(u1, v1) < = > angle(u2, v2), from
// cos = dot / (|u||v|) compared by signs and squares.
int compare_by_cosine(const Point2& u1, const Point2& v1, const Point2& u2, const Point2& v2) {
  const Rational d1 = dot(u1, v1), d2 = dot(u2, v2);
  const Rational n1 = squared_length(u1) * squared_length(v1);
  const Rational n2 = squared_length(u2) * squared_length(v2);
  // cos1 > cos2 <=> angle1 < angle2. Compare d1/sqrt(n1) with d2/sqrt(n2).
  const int s1 = sign_of(d1), s2 = sign_of(d2);
  int cos_cmp;  // sign of cos1 - cos2
  if (s1 != s2) {
    cos_cmp = s1 > s2 ? 1 : -1;
  } else {
    const int mag = sign_of(d1 * d1 * n2 - d2 * d2 * n1);  // |cos1| vs |cos2|
    cos_cmp = s1 >= 0 ? mag : -mag;
  }
  return -cos_cmp;
}

const RationalAngle kStraight{Rational(-1), Rational(0)};
const RationalAngle kZero{Rational(1), Rational(0)};

}  // namespace

TEST_CASE("orient2d agrees with the determinant and its symmetries") {
  std::mt19937 rng(21);
  for (int i = 0; i < 2000; ++i) {
    const int bits = i % 2 ? 30 : 200;
    const Point2 a = random_point(rng, bits), b = random_point(rng, bits), c = random_point(rng, bits);
    const int o = orient2d(a, b, c);
    CHECK(o == sign_of(det3(a, b, c)));
    CHECK(orient2d(b, a, c) == -o);
    CHECK(orient2d(b, c, a) == o);
    CHECK(orient2d(a, c, b) == -o);
    // Points on the line a + t (b - a) are collinear with a and b.
    const Point2 on_line = a + (b - a) * random_coordinate(rng, 40);
    CHECK(orient2d(a, b, on_line) == 0);
  }
  CHECK(orient2d(P(0, 0), P(1, 0), P(0, 1)) == 1);
  CHECK(orient2d(P(0, 0), P(0, 1), P(1, 0)) == -1);
}

TEST_CASE("incircle agrees with the circumcircle and its symmetries") {
  std::mt19937 rng(22);
  for (int i = 0; i < 1000; ++i) {
    const int bits = i % 2 ? 30 : 120;
    Point2 a = random_point(rng, bits), b = random_point(rng, bits), c = random_point(rng, bits);
    const Point2 d = random_point(rng, bits);
    if (orient2d(a, b, c) == 0) continue;
    if (orient2d(a, b, c) < 0) std::swap(b, c);
    const Point2 z = circumcenter(a, b, c);
    const int expected = sign_of(squared_distance(z, a) - squared_distance(z, d));
    CHECK(incircle(a, b, c, d) == expected);
    CHECK(incircle(b, a, c, d) == -expected);
    CHECK(incircle(b, c, a, d) == expected);
    CHECK(incircle(a, b, c, a) == 0);
  }
  // Lattice points on x^2 + y^2 = 25, moved and scaled: all cocircular.
  const std::vector<Point2> circle = {P(5, 0), P(3, 4), P(0, 5), P(-4, 3), P(-3, -4), P(4, -3), P(-5, 0)};
  const Point2 shift{Rational(7, 3), Rational(-11, 5)};
  const Rational scale(13, 7);
  for (std::size_t i = 0; i + 3 < circle.size(); ++i) {
    auto m = [&](std::size_t k) { return circle[k] * scale + shift; };
    CHECK(incircle(m(i), m(i + 1), m(i + 2), m(i + 3)) == 0);
  }
  CHECK(incircle(P(0, 0), P(2, 0), P(0, 2), P(1, 1)) == 1);
  CHECK(incircle(P(0, 0), P(2, 0), P(0, 2), P(3, 3)) == -1);
}

TEST_CASE("point_on_segment") {
  CHECK(point_on_segment(P(1, 1), P(0, 0), P(2, 2)));
  CHECK(point_on_segment(P(0, 0), P(0, 0), P(2, 2)));
  CHECK(point_on_segment(P(2, 2), P(0, 0), P(2, 2)));
  CHECK_FALSE(point_on_segment(P(3, 3), P(0, 0), P(2, 2)));
  CHECK_FALSE(point_on_segment(P(1, 0), P(0, 0), P(2, 2)));
  CHECK(point_on_segment(P(1, 1), P(1, 1), P(1, 1)));
  CHECK_FALSE(point_on_segment(P(1, 2), P(1, 1), P(1, 1)));
  const Point2 third{Rational(2, 3), Rational(1, 3)};
  CHECK(point_on_segment(third, P(0, 0), P(2, 1)));
  CHECK_FALSE(point_on_segment(third + Point2{Rational(0), Rational(1, 1000000)}, P(0, 0), P(2, 1)));
}

TEST_CASE("segment_relation: every case, including collinear and degenerate") {
  using R = SegmentRelation;
  // Crossing.
  CHECK(segment_relation(P(0, 0), P(2, 2), P(0, 2), P(2, 0)) == R::Crossing);
  // Disjoint: parallel, separated, and lines crossing outside the segments.
  CHECK(segment_relation(P(0, 0), P(2, 0), P(0, 1), P(2, 1)) == R::Disjoint);
  CHECK(segment_relation(P(0, 0), P(1, 1), P(3, 0), P(2, 1)) == R::Disjoint);
  CHECK(segment_relation(P(0, 0), P(2, 0), P(1, 1), P(1, 3)) == R::Disjoint);
  // Collinear: disjoint, touching end to end, overlapping, containment, identical.
  CHECK(segment_relation(P(0, 0), P(1, 0), P(2, 0), P(3, 0)) == R::Disjoint);
  CHECK(segment_relation(P(0, 0), P(1, 0), P(1, 0), P(3, 0)) == R::TouchAtEndpoint);
  CHECK(segment_relation(P(0, 0), P(1, 0), P(3, 0), P(1, 0)) == R::TouchAtEndpoint);
  CHECK(segment_relation(P(0, 0), P(2, 0), P(1, 0), P(3, 0)) == R::Overlapping);
  CHECK(segment_relation(P(0, 0), P(3, 0), P(2, 0), P(1, 0)) == R::Overlapping);
  CHECK(segment_relation(P(0, 0), P(1, 1), P(1, 1), P(0, 0)) == R::Overlapping);
  // Shared end point, T-junctions.
  CHECK(segment_relation(P(0, 0), P(1, 0), P(1, 0), P(1, 1)) == R::TouchAtEndpoint);
  CHECK(segment_relation(P(0, 0), P(2, 0), P(1, 0), P(1, 1)) == R::TouchAtEndpoint);
  CHECK(segment_relation(P(1, 0), P(1, 1), P(0, 0), P(2, 0)) == R::TouchAtEndpoint);
  // Degenerate segments are points.
  CHECK(segment_relation(P(1, 0), P(1, 0), P(0, 0), P(2, 0)) == R::TouchAtEndpoint);
  CHECK(segment_relation(P(0, 0), P(2, 0), P(2, 0), P(2, 0)) == R::TouchAtEndpoint);
  CHECK(segment_relation(P(1, 1), P(1, 1), P(0, 0), P(2, 0)) == R::Disjoint);
  CHECK(segment_relation(P(1, 1), P(1, 1), P(1, 1), P(1, 1)) == R::TouchAtEndpoint);
  CHECK(segment_relation(P(1, 1), P(1, 1), P(1, 2), P(1, 2)) == R::Disjoint);
}

TEST_CASE("segment relations on random small-grid segments are consistent") {
  std::mt19937 rng(23);
  using R = SegmentRelation;
  for (int i = 0; i < 5000; ++i) {
    const Point2 a = small_point(rng, 3), b = small_point(rng, 3), c = small_point(rng, 3),
                 d = small_point(rng, 3);
    const R rel = segment_relation(a, b, c, d);
    CAPTURE(a);
    CAPTURE(b);
    CAPTURE(c);
    CAPTURE(d);
    // Symmetric under swapping the segments and reversing either one.
    CHECK(segment_relation(c, d, a, b) == rel);
    CHECK(segment_relation(b, a, d, c) == rel);
    const auto p = segment_intersection_point(a, b, c, d);
    if (rel == R::Crossing || rel == R::TouchAtEndpoint) {
      REQUIRE(p.has_value());
      CHECK(point_on_segment(*p, a, b));
      CHECK(point_on_segment(*p, c, d));
      const bool at_end = *p == a || *p == b || *p == c || *p == d;
      CHECK(at_end == (rel == R::TouchAtEndpoint));
      CHECK(closed_segments_squared_distance(a, b, c, d) == 0);
    } else {
      CHECK_FALSE(p.has_value());
    }
    if (rel == R::Overlapping) {
      CHECK(orient2d(a, b, c) == 0);
      CHECK(orient2d(a, b, d) == 0);
      CHECK(a != b);
      CHECK(c != d);
    }
    // Sampled points at parameters k/8 never beat the exact distance; Disjoint
    // segments have positive distance.
    const Rational dist = closed_segments_squared_distance(a, b, c, d);
    CHECK((rel == R::Disjoint) == (dist > 0));
    for (int s = 0; s <= 8; s += 2) {
      for (int t = 0; t <= 8; t += 2) {
        const Point2 x = a + (b - a) * Rational(s, 8), y = c + (d - c) * Rational(t, 8);
        CHECK(dist <= squared_distance(x, y));
      }
    }
  }
}

TEST_CASE("segment distances: known values") {
  CHECK(closed_segments_squared_distance(P(0, 0), P(2, 0), P(1, 1), P(1, 3)) == 1);
  CHECK(closed_segments_squared_distance(P(0, 0), P(1, 0), P(3, 0), P(4, 0)) == 4);
  CHECK(closed_segments_squared_distance(P(0, 0), P(1, 1), P(2, 0), P(3, 0)) == 2);
  CHECK(closed_segments_squared_distance(P(0, 0), P(0, 0), P(3, 4), P(3, 4)) == 25);
  CHECK(point_segment_squared_distance(P(1, 1), P(0, 0), P(2, 0)) == 1);
  CHECK(point_segment_squared_distance(P(0, 1), P(0, 0), P(2, 2)) == Rational(1, 2));
  CHECK(point_segment_squared_distance(P(5, 0), P(0, 0), P(2, 0)) == 9);
  CHECK(segment_intersection_point(P(0, 0), P(2, 2), P(0, 2), P(2, 0)) == P(1, 1));
  CHECK(segment_intersection_point(P(0, 0), P(1, 0), P(1, 0), P(3, 0)) == P(1, 0));
  CHECK(segment_intersection_point(P(0, 0), P(3, 1), P(0, 1), P(1, 0)) ==
        Point2{Rational(3, 4), Rational(1, 4)});
}

TEST_CASE("rational angles: known constructions") {
  CHECK(compare_angles(angle_between(P(1, 0), P(0, 1)), right_angle()) == 0);
  CHECK(compare_angles(angle_between(P(1, 0), P(1, 1)), angle_from_tan(Rational(1))) == 0);
  CHECK(compare_angles(angle_between(P(3, 0), P(-2, 0)), kStraight) == 0);
  CHECK(compare_angles(angle_between(P(3, 0), P(2, 0)), kZero) == 0);
  CHECK(compare_angles(kZero, kStraight) == -1);
  CHECK(compare_angles(kStraight, kZero) == 1);
  CHECK(compare_angles(right_angle(), supplement(right_angle())) == 0);
  // 4 * 45° = 180°, 5 * 45° is too much.
  CHECK(compare_angles(multiply_angle(angle_from_tan(Rational(1)), 4), kStraight) == 0);
  CHECK_THROWS_AS(multiply_angle(angle_from_tan(Rational(1)), 5), std::logic_error);
  CHECK_THROWS_AS(add_angles(kStraight, kStraight), std::logic_error);
  CHECK(compare_angles(add_angles(kStraight, kZero), kStraight) == 0);
  // 60° lies strictly between atan(1.732) and atan(1.733): three of the first stay
  // below 180°, three of the second exceed it (sqrt 3 = 1.7320508...).
  const RationalAngle below60 = angle_from_tan(Rational(1732, 1000));
  const RationalAngle above60 = angle_from_tan(Rational(1733, 1000));
  CHECK(compare_angles(multiply_angle(below60, 3), kStraight) == -1);
  CHECK_THROWS_AS(multiply_angle(above60, 3), std::logic_error);
  // 30° from the supplement: 180° - 2 * 60°-ish brackets 60° itself.
  CHECK(compare_angles(supplement(multiply_angle(below60, 2)), below60) == 1);
  CHECK_THROWS_AS(angle_from_tan(Rational(-1)), std::invalid_argument);
  CHECK_THROWS_AS(angle_between(P(0, 0), P(1, 0)), std::invalid_argument);
}

TEST_CASE("2 phi and 3 phi by products equal the angles of constructed vectors") {
  std::mt19937 rng(24);
  for (int i = 0; i < 500; ++i) {
    const Rational t(static_cast<long>(rng() % 2000) + 1, static_cast<long>(rng() % 2000) + 1);
    const RationalAngle phi = angle_from_tan(t);
    // tan 2 phi = 2t / (1 - t^2): the vector (1 - t^2, 2t) (valid for every t > 0).
    const Point2 twice{1 - t * t, 2 * t};
    CHECK(compare_angles(add_angles(phi, phi), angle_between(P(1, 0), twice)) == 0);
    // cos 3phi ~ 1 - 3t^2, sin 3phi ~ 3t - t^3 (both times cos^3 phi).
    const Point2 thrice{1 - 3 * t * t, 3 * t - t * t * t};
    if (thrice.y > 0) {
      CHECK(compare_angles(multiply_angle(phi, 3), angle_between(P(1, 0), thrice)) == 0);
      CHECK(compare_angles(supplement(multiply_angle(phi, 3)), angle_between(-thrice, P(1, 0))) == 0);
    } else if (thrice.y < 0) {
      CHECK_THROWS_AS(multiply_angle(phi, 3), std::logic_error);
    }
  }
}

TEST_CASE("compare_angles agrees with an independent cosine comparison") {
  std::mt19937 rng(25);
  for (int i = 0; i < 3000; ++i) {
    const Point2 u1 = small_point(rng, 6), v1 = small_point(rng, 6);
    const Point2 u2 = small_point(rng, 6), v2 = small_point(rng, 6);
    if (squared_length(u1) == 0 || squared_length(v1) == 0 || squared_length(u2) == 0 ||
        squared_length(v2) == 0) {
      continue;
    }
    const RationalAngle a = angle_between(u1, v1), b = angle_between(u2, v2);
    const int expected = compare_by_cosine(u1, v1, u2, v2);
    CHECK(compare_angles(a, b) == expected);
    CHECK(compare_angles(b, a) == -expected);
    const Rational scale(static_cast<long>(rng() % 100) + 1, 7);
    CHECK(compare_angles(a, {a.c * scale, a.s * scale}) == 0);
    CHECK(angle_at_least(u1, v1, b) == (expected >= 0));
    CHECK(angle_at_most(u1, v1, b) == (expected <= 0));
    // Positive scalings of u and v keep the angle, in every integer tier of angle_between:
    // two limbs, past them (2^200), and odd denominators past 62 bits (3^41).
    const Rational tiny(1, boost::multiprecision::pow(Integer(3), 41));
    const Rational huge = Rational(Integer(1) << 200);
    for (const auto& [k1, k2] : {std::pair{scale, Rational(3, 5)}, std::pair{huge, scale}, std::pair{tiny, huge}}) {
      CHECK(compare_angles(angle_between(u1 * k1, v1 * k2), a) == 0);
      CHECK(compare_angles(angle_between(u1 * k1, v1 * k2), b) == expected);
    }
  }
}

TEST_CASE("compare_ccw_angle covers reflex angles") {
  const RationalAngle right = right_angle();
  CHECK(compare_ccw_angle(P(1, 0), P(0, 1), right) == 0);
  CHECK(compare_ccw_angle(P(1, 0), P(1, 1), right) == -1);
  CHECK(compare_ccw_angle(P(1, 0), P(-1, 1), right) == 1);
  CHECK(compare_ccw_angle(P(1, 0), P(-1, 0), kStraight) == 0);
  CHECK(compare_ccw_angle(P(1, 0), P(-1, -1), kStraight) == 1);   // 225°
  CHECK(compare_ccw_angle(P(1, 0), P(1, -1), kStraight) == 1);    // 315°
  CHECK(compare_ccw_angle(P(0, 1), P(1, 0), right) == 1);         // 270°
  CHECK(compare_ccw_angle(P(1, 0), P(2, 0), kZero) == 0);
  CHECK_THROWS_AS(compare_ccw_angle(P(0, 0), P(1, 0), right), std::invalid_argument);
}

TEST_CASE("triangle_all_angles_at_least on triangles with known angles") {
  const Rational t = kDefaultTanPhi;
  // Isosceles with base 2 and height t: base angles exactly atan(t), apex larger.
  const Point2 a = P(0, 0), b = P(2, 0), c{Rational(1), t};
  CHECK(triangle_all_angles_at_least(a, b, c, t));
  CHECK_FALSE(triangle_all_angles_at_least(a, b, c, t + Rational(1, 1000000)));
  CHECK_FALSE(triangle_all_angles_at_least(a, c, b, t));  // clockwise
  CHECK_FALSE(triangle_all_angles_at_least(a, b, P(4, 0), t));  // degenerate
  // Right isosceles: 45°, 45°, 90°.
  CHECK(triangle_all_angles_at_least(P(0, 0), P(1, 0), P(0, 1), Rational(1)));
  CHECK_FALSE(triangle_all_angles_at_least(P(0, 0), P(1, 0), P(0, 1), Rational(1001, 1000)));
  // Near 30-60-90 (legs 1 and 1.732): smallest angle just above 30° (tan 30° = 0.57735..).
  const Point2 r{Rational(0), Rational(1732, 1000)};
  CHECK(triangle_all_angles_at_least(P(0, 0), P(1, 0), r, Rational(57735, 100000)));
  CHECK_FALSE(triangle_all_angles_at_least(P(0, 0), P(1, 0), r, Rational(57738, 100000)));
  CHECK_THROWS_AS(triangle_all_angles_at_least(a, b, c, Rational(0)), std::invalid_argument);
  // Random triangles: the same answer as three angle comparisons at the vertices.
  std::mt19937 rng(26);
  const RationalAngle phi = angle_from_tan(t);
  int accepted = 0;
  for (int i = 0; i < 3000; ++i) {
    const Point2 p = small_point(rng, 20), q = small_point(rng, 20), s = small_point(rng, 20);
    const bool ccw = orient2d(p, q, s) > 0;
    const bool expected = ccw && angle_at_least(q - p, s - p, phi) && angle_at_least(p - q, s - q, phi) &&
                          angle_at_least(p - s, q - s, phi);
    CHECK(triangle_all_angles_at_least(p, q, s, t) == expected);
    accepted += expected ? 1 : 0;
  }
  CHECK(accepted > 50);  // the random sample exercises the accepting branch
}

// (sum of the three cotangents)^2 of CCW (a, b, c), each cot = (edge dot product) / D.
Rational square_of_cot_sum(const Point2& a, const Point2& b, const Point2& c) {
  const Rational cot_sum = (dot(b - a, c - a) + dot(a - b, c - b) + dot(a - c, b - c)) / cross(b - a, c - a);
  return cot_sum * cot_sum;
}

TEST_CASE("linear MIPS") {
  // Right isosceles: S = 4, D = 1: MIPS^2 = 16/3 (MIPS = 4/sqrt 3).
  CHECK(linear_mips_squared(P(0, 0), P(1, 0), P(0, 1)) == Rational(16, 3));
  CHECK_FALSE(linear_mips_squared(P(0, 0), P(0, 1), P(1, 0)).has_value());
  CHECK_FALSE(linear_mips_squared(P(0, 0), P(1, 1), P(2, 2)).has_value());
  // Near-equilateral (height 1.732 on base 2): MIPS^2 just above the equilateral 4.
  const auto near_eq = linear_mips_squared(P(0, 0), P(2, 0), Point2{Rational(1), Rational(1732, 1000)});
  REQUIRE(near_eq.has_value());
  CHECK(*near_eq > 4);
  CHECK(*near_eq < Rational(4000001, 1000000));
  CHECK(linear_mips_at_most(P(0, 0), P(1, 0), P(0, 1), Rational(2310, 1000)));   // 2.3094..
  CHECK_FALSE(linear_mips_at_most(P(0, 0), P(1, 0), P(0, 1), Rational(2309, 1000)));
  CHECK_FALSE(linear_mips_at_most(P(0, 0), P(0, 1), P(1, 0), Rational(1000)));
  std::mt19937 rng(27);
  for (int i = 0; i < 2000; ++i) {
    Point2 a = random_point(rng, 40), b = random_point(rng, 40), c = random_point(rng, 40);
    if (orient2d(a, b, c) == 0) continue;
    if (orient2d(a, b, c) < 0) std::swap(b, c);
    const auto m2 = linear_mips_squared(a, b, c);
    REQUIRE(m2.has_value());
    CHECK(*m2 > 4);  // 2 is reached only by equilateral triangles (never rational)
    // Appendix B: MIPS = (2/sqrt 3)(sin t2 csc t1 csc t3 + cot t2) = (2/sqrt 3) * the sum
    // of the three cotangents, each cot = (edge dot product) / D.
    CHECK(*m2 == Rational(4, 3) * square_of_cot_sum(a, b, c));
    // Similarity invariance, also across the integer tiers: a factor 2^90 or 2^200 takes the
    // aligned numerators past two limbs, an odd denominator 3^41 past a 62-bit common one.
    const Rational k(static_cast<long>(rng() % 50) + 1, 3);
    CHECK(linear_mips_squared(a * k, b * k, c * k) == m2);
    const Rational big = Rational(Integer(1) << (i % 2 == 0 ? 90 : 200));
    CHECK(linear_mips_squared(a * big, b * big, c * big) == m2);
    const Rational odd(1, boost::multiprecision::pow(Integer(3), 41));
    CHECK(linear_mips_squared(a * odd, b * odd, c * odd) == m2);
    // The unreduced parts order triangles as the quotients do, also across scales.
    const auto parts = linear_mips_parts(a, b, c), scaled = linear_mips_parts(a * big, b * big, c * big);
    REQUIRE((parts && scaled));
    CHECK(mips_squared_of(*parts) == *m2);
    CHECK(compare_mips(*parts, *scaled) == 0);
    Point2 d = random_point(rng, 40), e = random_point(rng, 40), f = random_point(rng, 40);
    if (orient2d(d, e, f) < 0) std::swap(e, f);
    if (const auto other = linear_mips_parts(d, e, f)) {
      const Rational m2_other = mips_squared_of(*other);
      CHECK(compare_mips(*parts, *other) == (*m2 < m2_other ? -1 : (m2_other < *m2 ? 1 : 0)));
      CHECK(mips_squared_at_most(*parts, m2_other) == (*m2 <= m2_other));
      CHECK(mips_squared_at_most(*parts, *m2));
    }
  }
}

TEST_CASE("worst MIPS at the minimum angle (Appendix B)") {
  const Rational t = kDefaultTanPhi;
  const Rational w = worst_mips_squared_for_min_angle(t);
  // Attained by the isosceles triangle with two angles phi.
  CHECK(linear_mips_squared(P(0, 0), P(2, 0), Point2{Rational(1), t}) == w);
  CHECK(linear_mips_squared(Point2{Rational(1), t}, P(0, 0), P(2, 0)) == w);
  // 3.4927^2 < mu_phi^2 < 3.4928^2 for t = 109/200.
  CHECK(Rational(34927, 10000) * Rational(34927, 10000) < w);
  CHECK(w < Rational(34928, 10000) * Rational(34928, 10000));
  // The paper's 3.49159 for phi = 28.6 deg, tan in (0.54521, 0.54522); mu_phi decreases in t.
  CHECK(worst_mips_squared_for_min_angle(Rational(54522, 100000)) < Rational(349160, 100000) * Rational(349160, 100000));
  CHECK(worst_mips_squared_for_min_angle(Rational(54521, 100000)) > Rational(349158, 100000) * Rational(349158, 100000));
  CHECK(w < Rational(35, 10) * Rational(35, 10));
  CHECK_THROWS_AS(worst_mips_squared_for_min_angle(Rational(0)), std::invalid_argument);
  // Every triangle whose angles are all >= phi respects the bound (Appendix B claim).
  std::mt19937 rng(28);
  int tested = 0;
  for (int i = 0; i < 4000; ++i) {
    const Point2 a = small_point(rng, 30), b = small_point(rng, 30), c = small_point(rng, 30);
    if (!triangle_all_angles_at_least(a, b, c, t)) continue;
    ++tested;
    CHECK(*linear_mips_squared(a, b, c) <= w);
    CHECK(linear_mips_at_most(a, b, c, Rational(35, 10)));
  }
  CHECK(tested > 50);
}

TEST_CASE("circumcenters: exact, and rounded within 2^-k r") {
  CHECK(circumcenter(P(0, 0), P(2, 0), P(0, 2)) == P(1, 1));
  CHECK(circumradius_squared(P(0, 0), P(2, 0), P(0, 2)) == 2);
  CHECK_THROWS_AS(circumcenter(P(0, 0), P(1, 1), P(2, 2)), std::invalid_argument);
  CHECK_THROWS_AS(grid_exponent_for(Rational(0), 20), std::invalid_argument);
  std::mt19937 rng(29);
  for (int i = 0; i < 2000; ++i) {
    const int bits = i % 2 ? 30 : 200;
    const Point2 a = random_point(rng, bits), b = random_point(rng, bits), c = random_point(rng, bits);
    if (orient2d(a, b, c) == 0) continue;
    const Point2 z = circumcenter(a, b, c);
    const Rational r2 = squared_distance(z, a);
    CHECK(squared_distance(z, b) == r2);
    CHECK(squared_distance(z, c) == r2);
    CHECK(circumradius_squared(a, b, c) == r2);
    const int k = 1 + static_cast<int>(rng() % 40);
    const RoundedPoint rp = rounded_circumcenter(a, b, c, k);
    const long m = rp.grid_exponent_m;
    CHECK(m == grid_exponent_for(r2, k));
    CHECK(denominator_of(rp.p.x * power_of_two(m)) == 1);
    CHECK(denominator_of(rp.p.y * power_of_two(m)) == 1);
    CHECK(squared_distance(rp.p, z) <= power_of_two(-2L * k) * r2);
    // m is the smallest exponent the rule's sufficient bound 2^-(2m+1) <= 2^(e-2k) allows.
    const long e = floor_log2(r2);
    CHECK(power_of_two(-(2 * m + 1)) <= power_of_two(e - 2L * k));
    CHECK(power_of_two(-(2 * (m - 1) + 1)) > power_of_two(e - 2L * k));
    CHECK(rp.p == round_to_dyadic_grid(z, m));
  }
}

// ---- integer predicates (geom/integer_predicates.hpp): every tier, at and across the tier
// boundaries, on random and on exactly degenerate data (collinear, cocircular), against the
// Rational predicates.
namespace {

Integer integer_of_bits(std::mt19937& rng, int bits) {
  // |z| < 2^bits with the top bit set half of the time (the boundary values).
  Integer z = random_integer(rng, bits);
  if (rng() & 1u) z = (z.sign() < 0 ? -1 : 1) * ((Integer(1) << (bits - 1)) + abs(z) / 2);
  return z;
}

}  // namespace

TEST_CASE("orient2d_integer and incircle_integer agree with the Rational predicates in every tier") {
  std::mt19937 rng(909);
  for (int bits : {3, 30, 61, 62, 63, 100, 125, 126, 127, 200, 253, 254, 255, 400, 509, 510, 511, 600}) {
    CAPTURE(bits);
    for (int iter = 0; iter < 60; ++iter) {
      std::array<Integer, 4> x, y;
      for (int i = 0; i < 4; ++i) {
        x[i] = integer_of_bits(rng, bits);
        y[i] = integer_of_bits(rng, bits);
      }
      const auto P = [&](int i) { return Point2(Rational(x[i]), Rational(y[i])); };
      CHECK(orient2d_integer({x[0], x[1], x[2]}, {y[0], y[1], y[2]}) == orient2d(P(0), P(1), P(2)));
      CHECK(incircle_integer(x, y) == incircle(P(0), P(1), P(2), P(3)));
      // Collinear: c = a + 2 (b - a) when it stays in range; cocircular: the four points
      // (+-r, 0), (0, +-r) around a centre, scaled into the tier.
      const Integer h = Integer(1) << (bits - 3);
      const std::array<Integer, 3> cx{h, -h, 3 * h}, cy{-h, h, -3 * h};
      CHECK(orient2d_integer(cx, cy) == 0);
      const Integer r = Integer(1) << (bits - 2);
      CHECK(incircle_integer({r, 0, -r, 0}, {0, r, 0, -r}) == 0);
      CHECK(incircle_integer({r, 0, -r, 0}, {0, r, 0, -r + 1}) == 1);
      CHECK(incircle_integer({r, 0, -r, 0}, {0, r, 0, -r - 1}) == -1);
    }
  }
  CHECK(fixed_tier_for_bits(61) == 1);
  CHECK(fixed_tier_for_bits(62) == 2);
  CHECK(fixed_tier_for_bits(125) == 2);
  CHECK(fixed_tier_for_bits(126) == 4);
  CHECK(fixed_tier_for_bits(253) == 4);
  CHECK(fixed_tier_for_bits(254) == 0);
}

TEST_CASE("certified degrees of an angle given by its cotangent") {
  // Exact answers where tan is rational: 45, 90, 135 degrees print exactly.
  CHECK(cot_angle_degrees_below(Rational(1)) == 45);
  CHECK(cot_angle_degrees_below(Rational(0)) == 90);
  CHECK(cot_angle_degrees_below(Rational(-1)) == 135);
  // atan(4) = 75.9637...: 75.9 at tenths, 75.96 at hundredths; 180 - atan(4) = 104.036...
  CHECK(cot_angle_degrees_below(Rational(1, 4)) == Rational(759, 10));
  CHECK(cot_angle_degrees_below(Rational(1, 4), 100) == Rational(7596, 100));
  CHECK(cot_angle_degrees_below(Rational(-1, 4), 100) == Rational(10403, 100));
  // cot 30 = sqrt 3 = 1.7320508...: just above it the angle is below 30, just below above.
  CHECK(cot_angle_degrees_below(Rational(17320509, 10000000)) == Rational(299, 10));
  CHECK(cot_angle_degrees_below(Rational(17320508, 10000000)) == 30);
  CHECK(cot_angle_at_least(Rational(17320508, 10000000), Rational(30)));
  CHECK_FALSE(cot_angle_at_least(Rational(17320509, 10000000), Rational(30)));
  CHECK_THROWS_AS(cot_angle_at_least(Rational(0), Rational(180)), std::invalid_argument);
  // Bins of 5 degrees: 45 exactly is in [45, 50), 44.99 in [40, 45), obtuse ones above 90.
  const CertifiedDegreeBins bins(5);
  CHECK(bins.size() == 36);
  CHECK(bins.bin(Rational(1)) == 9);
  CHECK(bins.bin(Rational(10004, 10000)) == 8);
  CHECK(bins.bin(Rational(0)) == 18);
  CHECK(bins.bin(Rational(-1, 4)) == 20);  // 104.04 degrees
  CHECK(bins.bin(Rational(1000)) == 0);
  CHECK(bins.bin(Rational(-1000)) == 35);
  // Every bin is a proof: its lower edge is certified for a sample of cotangents.
  for (int k = -40; k <= 40; ++k) {
    const Rational cot(k, 7);
    CHECK(cot_angle_at_least(cot, Rational(static_cast<long>(bins.bin(cot)) * 5)));
    CHECK(cot_angle_at_least(cot, cot_angle_degrees_below(cot)));
  }
}

TEST_CASE("bounding boxes: squared_distance exact, overlapping_pairs equals the brute force") {
  const BoundingBox a{Point2(0, 0), Point2(2, 1)};
  CHECK(squared_distance(a, BoundingBox{Point2(5, 5), Point2(6, 6)}) == Rational(9 + 16));    // corner to corner
  CHECK(squared_distance(a, BoundingBox{Point2(1, 3), Point2(4, 4)}) == Rational(4));         // above
  CHECK(squared_distance(a, BoundingBox{Point2(2, 1), Point2(3, 3)}) == Rational(0));         // touching
  CHECK(squared_distance(BoundingBox{Point2(Rational(-7, 3), 0), Point2(Rational(-1, 3), 1)}, a) == Rational(1, 9));
  // random boxes of very different sizes and odd denominators, some marked old: the grid's
  // integer cells must neither lose a meeting pair nor report a pair among old ones
  std::mt19937 gen(7);
  auto coord = [&](int range) { return Rational(static_cast<int>(gen() % static_cast<unsigned>(range)), 3 + static_cast<int>(gen() % 5)); };
  std::vector<BoundingBox> boxes;
  std::vector<bool> old;
  for (int k = 0; k < 200; ++k) {
    const Point2 lo(coord(400), coord(400));
    const int size = k % 10 == 0 ? 300 : k % 3 == 0 ? 1 : 20;
    boxes.push_back({lo, Point2(lo.x + coord(size), lo.y + coord(size))});
    old.push_back(gen() % 2 == 0);
  }
  std::vector<std::pair<std::size_t, std::size_t>> brute;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      if (!(old[i] && old[j]) && !boxes_disjoint(boxes[i], boxes[j])) brute.push_back({i, j});
  CHECK(brute.size() > 50);
  CHECK(overlapping_pairs(boxes, old) == brute);
}
