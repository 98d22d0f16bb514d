#include "certmesh/geom/mips.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/fixed_int.hpp"
#include "certmesh/geom/integer_predicates.hpp"

#include <array>

#include <stdexcept>

namespace certmesh {

namespace {

struct SumAndArea {
  Rational s;  // sum of squared edge lengths
  Rational d;  // doubled signed area
};

SumAndArea sum_and_area(const Point2& a, const Point2& b, const Point2& c) {
  return {squared_distance(a, b) + squared_distance(b, c) + squared_distance(c, a),
          cross(b - a, c - a)};
}

// S and A of the triangle with integer coordinates v = (ax, ay, bx, by, cx, cy), each below
// 2^b with b <= fixed_tier_max_bits<2> = 125: differences are below 2^(b+1), their squares
// and the cross product below 2^(2b+3), the sum of six squares below 2^(2b+5) <= 2^255: both
// fit 4 limbs (the bounds of geom/integer_predicates.hpp), their squares 8.
struct FixedMipsParts {
  FixedInt<4> sum, area;
};

FixedMipsParts fixed_mips_parts(const std::array<FixedInt<2>, 6>& v) {
  using namespace integer_predicates_detail;
  const SignedMagnitude<2> abx = diff(v[2], v[0]), aby = diff(v[3], v[1]);
  const SignedMagnitude<2> bcx = diff(v[4], v[2]), bcy = diff(v[5], v[3]);
  const SignedMagnitude<2> acx = diff(v[4], v[0]), acy = diff(v[5], v[1]);
  return {dot(abx, aby, abx, aby) + dot(bcx, bcy, bcx, bcy) + dot(acx, acy, acx, acy), cross(abx, aby, acx, acy)};
}

}  // namespace

std::optional<LinearMipsParts> linear_mips_parts_of_integers(const std::array<FixedInt<2>, 6>& v) {
  const FixedMipsParts p = fixed_mips_parts(v);
  if (sign_of(p.area) <= 0) return std::nullopt;
  return LinearMipsParts{to_integer(p.sum), to_integer(p.area)};
}

std::optional<LinearMipsParts> linear_mips_parts(const Point2& a, const Point2& b, const Point2& c) {
  // Over the common denominator D of the coordinates s = S / D^2 and d = A / D^2 with integers
  // S, A, so s^2 / (3 d^2) = S^2 / (3 A^2). The numerators usually fit two limbs (coarsening
  // and step 4 call this thousands of times on dyadic mesh points): then S and A are formed
  // without allocation.
  std::array<FixedInt<2>, 6> v2;
  if (int bits = 0; align_to_fixed({&a.x, &a.y, &b.x, &b.y, &c.x, &c.y}, fixed_tier_max_bits<2>, v2, bits))
    return linear_mips_parts_of_integers(v2);
  const CommonDenominator cd = common_denominator_of({&a.x, &a.y, &b.x, &b.y, &c.x, &c.y});
  const auto& v = cd.num;
  const Integer abx = v[2] - v[0], aby = v[3] - v[1], bcx = v[4] - v[2], bcy = v[5] - v[3];
  const Integer cax = v[0] - v[4], cay = v[1] - v[5];
  Integer area = abx * (-cay) - aby * (-cax);  // cross(b - a, c - a)
  if (area.sign() <= 0) return std::nullopt;
  return LinearMipsParts{abx * abx + aby * aby + bcx * bcx + bcy * bcy + cax * cax + cay * cay, std::move(area)};
}

Rational mips_squared_of(const LinearMipsParts& p) {
  // One gcd of s and a rather than of the squares: with s = g s', a = g a' coprime, the only
  // common factor of s'^2 and 3 a'^2 is 3, present exactly when 3 divides s'.
  const Integer g = gcd(p.s, p.a);
  const Integer s = p.s / g, a = p.a / g;
  Integer num = s * s, den = a * a;
  if (mpz_divisible_ui_p(num.backend().data(), 3) != 0) num /= 3;
  else den *= 3;
  Rational r;
  mpz_swap(mpq_numref(r.backend().data()), num.backend().data());
  mpz_swap(mpq_denref(r.backend().data()), den.backend().data());
  return r;
}

int compare_mips(const LinearMipsParts& x, const LinearMipsParts& y) {
  // s_x^2 / (3 a_x^2) against s_y^2 / (3 a_y^2), all four positive (s = 0 only for the
  // zero of best-triangulation costs): the order of s_x a_y and s_y a_x.
  thread_local Integer l, r;  // scratch, as in mips_squared_at_most
  mpz_mul(l.backend().data(), x.s.backend().data(), y.a.backend().data());
  mpz_mul(r.backend().data(), y.s.backend().data(), x.a.backend().data());
  const int c = mpz_cmp(l.backend().data(), r.backend().data());
  return c < 0 ? -1 : (c > 0 ? 1 : 0);
}

bool mips_squared_at_most(const LinearMipsParts& x, const Rational& mu2) {
  // s^2 q <= 3 p a^2 for mu2 = p / q, on scratch integers: no copies of p and q and, once
  // the scratch has grown, no allocation (coarsening asks this of every candidate).
  thread_local Integer l, r;
  mpz_mul(l.backend().data(), x.s.backend().data(), x.s.backend().data());
  mpz_mul(l.backend().data(), l.backend().data(), mpq_denref(mu2.backend().data()));
  mpz_mul(r.backend().data(), x.a.backend().data(), x.a.backend().data());
  mpz_mul(r.backend().data(), r.backend().data(), mpq_numref(mu2.backend().data()));
  mpz_mul_ui(r.backend().data(), r.backend().data(), 3);
  return mpz_cmp(l.backend().data(), r.backend().data()) <= 0;
}

std::optional<Rational> linear_mips_squared(const Point2& a, const Point2& b, const Point2& c) {
  const std::optional<LinearMipsParts> p = linear_mips_parts(a, b, c);
  if (!p) return std::nullopt;
  return mips_squared_of(*p);
}

bool linear_mips_at_most(const Point2& a, const Point2& b, const Point2& c, const Rational& mu) {
  if (mu.sign() < 0) return false;
  const SumAndArea t = sum_and_area(a, b, c);
  if (t.d.sign() <= 0) return false;
  return t.s * t.s <= 3 * mu * mu * t.d * t.d;
}

Rational worst_mips_squared_for_min_angle(const Rational& tan_phi) {
  if (tan_phi.sign() <= 0) throw std::invalid_argument("worst_mips_squared_for_min_angle: tan(phi) must be > 0");
  const Rational num = 3 + tan_phi * tan_phi;
  return num * num / (3 * tan_phi * tan_phi);
}

}  // namespace certmesh
