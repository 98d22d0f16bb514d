// Certified quality of Bézier triangles: validity, scaled Jacobian, MIPS; their enclosures
// and the element certificate, checked against exact point values on seeded random data.
#include <doctest/doctest.h>

#include "certmesh/bezier/barycentric_extension.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/geom/mips.hpp"
#include "certmesh/quality/element_certificate.hpp"
#include "certmesh/quality/jacobian_subnet.hpp"

#include "triangle_test_random.hpp"

using namespace certmesh;

namespace {

using Rng = testing::TriangleRng;

// Sample points: a barycentric grid of step 1/m over the domain.
std::vector<Bary> grid(int m) {
  std::vector<Bary> pts;
  for (int a = 0; a <= m; ++a)
    for (int b = 0; a + b <= m; ++b) pts.push_back({Rational(a, m), Rational(b, m), Rational(m - a - b, m)});
  return pts;
}

Rational mips_squared_at(const JacobianPolynomials& jp, const Bary& u) {
  const Rational q = evaluate(jp.q, u), d = evaluate(jp.det, u);
  return Rational(4, 3) * q * q / (d * d);
}

bool inside(const Bary& u) { return u[0] >= 0 && u[1] >= 0 && u[2] >= 0 && u[0] + u[1] + u[2] == 1; }

}  // namespace

TEST_CASE("sub-nets hold the det and Q polynomials restricted to their sub-triangles") {
  Rng rng(11);
  for (int n = 1; n <= 5; ++n) {
    const BezierTriangle p = rng.perturbed(n, Rational(1));
    const IntegerJacobianNets nets = integer_jacobian_nets(p);
    const JacobianPolynomials jp = jacobian_polynomials(p);
    JacobianSubnet s = root_subnet(nets, true);
    for (int level = 1; level <= 3; ++level) {
      s = split_subnet(s)[static_cast<std::size_t>(rng.integer(0, 3))];
      const auto corners = subnet_corners(s.path);
      CHECK(bary_area_ratio(corners) * (1 << (2 * level)) == 1);
      BernsteinTriangle<Rational> det{s.det.degree, {}}, q{s.q.degree, {}};
      for (std::size_t g = 0; g < s.det.net.size(); ++g) {
        det.net.push_back(subnet_value(s.det.net[g], nets, s.level));
        q.net.push_back(subnet_value(s.q.net[g], nets, s.level));
      }
      for (const Bary& u : grid(3)) {
        CHECK(evaluate(det, u) == evaluate(jp.det, bary_compose(corners, u)));
        CHECK(evaluate(q, u) == evaluate(jp.q, bary_compose(corners, u)));
      }
    }
  }
}

TEST_CASE("linear maps: scaled Jacobian exactly 1, MIPS the linear value, no subdivision") {
  Rng rng(22);
  for (int n = 1; n <= 6; ++n) {
    const auto t = rng.ccw_triangle();
    const BezierTriangle p = linear_triangle(t[0], t[1], t[2], n);
    const IntegerJacobianNets nets = integer_jacobian_nets(p);
    const CertifiedAnswer sj = scaled_jacobian_at_least(nets, Rational(1));
    CHECK(sj.answer == Certainty::Holds);
    CHECK(sj.subnets == 1);
    const Enclosure e = scaled_jacobian_enclosure(nets);
    CHECK(e.lower == 1);
    CHECK(e.upper == 1);
    CHECK(e.subnets == 2);  // one root net for min det, one for max det
    const auto linear = linear_mips_squared(t[0], t[1], t[2]);
    REQUIRE(linear.has_value());
    const MipsSquaredEnclosure m = max_mips_squared_enclosure(nets);
    REQUIRE(m.upper.has_value());
    CHECK(m.lower == *linear);
    CHECK(*m.upper == *linear);
    CHECK(m.subnets == 1);
    // mu just above / just below the exact linear MIPS
    const SqrtBounds root = sqrt_bounds(*linear, 40);
    const CertifiedAnswer above = mips_at_most(nets, root.upper);
    CHECK(above.answer == Certainty::Holds);
    CHECK(above.subnets == 1);
    if (root.lower * root.lower < *linear) {
      const CertifiedAnswer below = mips_at_most(nets, root.lower);
      CHECK(below.answer == Certainty::Fails);
      CHECK(linear_mips_at_most(t[0], t[1], t[2], root.lower) == false);
    }
    CHECK(validity(nets).answer == Certainty::Holds);
    CHECK(scaled_jacobian_at_least(nets, Rational(11, 10)).answer == Certainty::Fails);
    CHECK(mips_at_most(nets, Rational(199, 100)).answer == Certainty::Fails);
  }
  // the equilateral-like and right isosceles references of DESIGN.md
  const BezierTriangle right = linear_triangle(Point2(0, 0), Point2(1, 0), Point2(0, 1), 2);
  const MipsSquaredEnclosure m = max_mips_squared_enclosure(integer_jacobian_nets(right));
  CHECK(m.lower == Rational(16, 3));  // (4/sqrt3)^2
  CHECK(*m.upper == Rational(16, 3));
}

TEST_CASE("a folded cubic is invalid with an exact witness where det J <= 0") {
  const BezierTriangle lin = linear_triangle(Point2(0, 0), Point2(3, 0), Point2(0, 3), 3);
  for (int pull = 3; pull <= 6; ++pull) {
    BezierTriangle p = lin;
    p.at(1, 1, 1) = Point2(1, -pull);  // the centre control point dragged across edge 0
    const JacobianPolynomials jp = jacobian_polynomials(p);
    const CertifiedAnswer v = validity(p);
    REQUIRE(v.answer == Certainty::Fails);
    REQUIRE(v.witness.has_value());
    CHECK(inside(*v.witness));
    CHECK(evaluate(jp.det, *v.witness) <= 0);
    const CertifiedAnswer sj = scaled_jacobian_at_least(p, Rational(1, 100));
    REQUIRE(sj.answer == Certainty::Fails);
    CHECK(evaluate(jp.det, *sj.witness) < Rational(1, 100) * evaluate(jp.det, *sj.witness_other));
    const CertifiedAnswer mips = mips_at_most(p, Rational(1000));
    REQUIRE(mips.answer == Certainty::Fails);
    const Rational d = evaluate(jp.det, *mips.witness), q = evaluate(jp.q, *mips.witness);
    CHECK((d <= 0 || 4 * q * q > 3 * Rational(1000 * 1000) * d * d));
    const Enclosure e = scaled_jacobian_enclosure(integer_jacobian_nets(p));
    CHECK(e.lower == 0);
    CHECK(e.upper == 0);
    const ElementCertificate c = certify_element(p);
    CHECK(c.valid == Certainty::Fails);
    CHECK(!c.sj_lower.has_value());
    CHECK(!c.mips_upper.has_value());
  }
}

TEST_CASE("certified answers agree with exact values on a sample grid (random curved maps)") {
  Rng rng(33);
  const std::vector<Bary> samples = grid(8);
  int holds = 0, fails = 0;
  for (int n = 2; n <= 6; ++n)
    for (int trial = 0; trial < 6; ++trial) {
      const BezierTriangle p = rng.perturbed(n, Rational(trial + 1, 4));
      const IntegerJacobianNets nets = integer_jacobian_nets(p);
      const JacobianPolynomials jp = jacobian_polynomials(p);
      Rational min_det = evaluate(jp.det, samples[0]), max_det = min_det;
      for (const Bary& u : samples) {
        const Rational d = evaluate(jp.det, u);
        if (d < min_det) min_det = d;
        if (d > max_det) max_det = d;
      }
      const Enclosure mn = min_det_enclosure(nets), mx = max_det_enclosure(nets);
      CHECK(mn.lower <= min_det);
      CHECK(mn.lower <= mn.upper);
      CHECK(mx.upper >= max_det);
      CHECK(mx.lower <= mx.upper);
      CHECK((mn.converged || mn.depth == 10 || mn.subnets + 4 > 20000));
      const Rational rho(trial + 2, 10);
      const CertifiedAnswer sj = scaled_jacobian_at_least(nets, rho);
      if (sj.answer == Certainty::Holds) {
        ++holds;
        CHECK(min_det > 0);
        CHECK(min_det >= rho * max_det);
      } else if (sj.answer == Certainty::Fails) {
        ++fails;
        REQUIRE(sj.witness.has_value());
        CHECK(inside(*sj.witness));
        const Rational dw = evaluate(jp.det, *sj.witness), dv = evaluate(jp.det, *sj.witness_other);
        CHECK((dw <= 0 || dw < rho * dv));
      }
      const Rational mu(5 + trial);
      const CertifiedAnswer mips = mips_at_most(nets, mu);
      if (mips.answer == Certainty::Holds) {
        ++holds;
        for (const Bary& u : samples) {
          const Rational d = evaluate(jp.det, u), q = evaluate(jp.q, u);
          CHECK(d > 0);
          CHECK(4 * q * q <= 3 * mu * mu * d * d);
        }
      } else if (mips.answer == Certainty::Fails) {
        ++fails;
        const Rational d = evaluate(jp.det, *mips.witness), q = evaluate(jp.q, *mips.witness);
        CHECK((d <= 0 || 4 * q * q > 3 * mu * mu * d * d));
      }
      if (min_det > 0) {
        const MipsSquaredEnclosure m = max_mips_squared_enclosure(nets);
        if (m.valid_corners && m.upper) {
          CHECK(m.lower <= *m.upper);
          for (const Bary& u : samples) CHECK(mips_squared_at(jp, u) <= *m.upper);
          const ElementCertificate c = certify_element(nets);
          REQUIRE(c.mips_upper.has_value());
          CHECK(*c.mips_upper * *c.mips_upper >= *m.upper);
          if (c.sj_lower) CHECK(*c.sj_lower * max_det <= min_det);
        }
      }
    }
  // the data must exercise both outcomes, else this test proves little
  CHECK(holds > 5);
  CHECK(fails > 5);
}

TEST_CASE("subdivision decides what level 0 cannot, and limits give Undecided") {
  // The first seeded cubic whose scaled Jacobian and MIPS extremes are not both at corners.
  Rng rng(44);
  const EnclosureOptions tight{{10, 20000}, Rational(1, 100000), Rational(0)};
  for (int attempt = 0;; ++attempt) {
    REQUIRE(attempt < 200);
    const IntegerJacobianNets nets = integer_jacobian_nets(rng.perturbed(3, Rational(1, 2)));
    const Enclosure sj = scaled_jacobian_enclosure(nets, tight);
    const MipsSquaredEnclosure m = max_mips_squared_enclosure(nets, tight);
    if (!(sj.lower > 0 && sj.lower < sj.upper && m.upper && m.lower < *m.upper)) continue;
    CHECK(sj.converged);
    CHECK(sj.subnets > 2);
    CHECK(m.converged);
    CHECK(m.subnets > 1);
    // a bound just below the certified interval holds, just above it fails
    CHECK(scaled_jacobian_at_least(nets, sj.lower * Rational(999, 1000)).answer == Certainty::Holds);
    CHECK(scaled_jacobian_at_least(nets, sj.upper * Rational(1001, 1000)).answer == Certainty::Fails);
    // inside the interval and without subdivision: not decidable
    const Rational mid = (sj.lower + sj.upper) / 2;
    CHECK(scaled_jacobian_at_least(nets, mid, {0, 50000}).answer == Certainty::Undecided);
    const Rational mu_hi = sqrt_upper(*m.upper * Rational(1001, 1000), 30);
    CHECK(mips_at_most(nets, mu_hi).answer == Certainty::Holds);
    CHECK(mips_at_most(nets, sqrt_lower(m.lower * Rational(999, 1000), 30)).answer == Certainty::Fails);
    const Rational mu_mid = sqrt_upper((m.lower + *m.upper) / 2, 30);
    const CertifiedAnswer shallow = mips_at_most(nets, mu_mid, {0, 50000});
    CHECK(shallow.answer != Certainty::Fails);  // level 0 proves no failure below the exact value
    break;
  }
}

TEST_CASE("Fig. 7: cotan barycentric extension beats the corner average rule") {
  // An envelope-like triangle over a strongly curved cubic base (v0 -> v1) and two
  // straight sides meeting at the apex v2.
  const Point2 v0(0, 0), v1(4, 0);
  const int cases[4][2] = {{3, 1}, {4, 1}, {5, 1}, {5, 2}};  // apex height and bulge, in halves
  for (const auto& hb : cases) {
    const Point2 apex(2, Rational(hb[0], 2));
    const BezierCurve base({v0, Point2(1, Rational(hb[1], 2)), Point2(3, Rational(hb[1], 2)), v1});
    const BezierTriangle cot = from_edges(base, BezierCurve({v1, apex}), BezierCurve({apex, v0}));
    const BezierTriangle avg = corner_average_extension(3, outer_control_points(cot));
    const ElementCertificate cc = certify_element(cot);
    const ElementCertificate ca = certify_element(avg);
    REQUIRE(cc.valid == Certainty::Holds);
    REQUIRE(cc.mips_squared.upper.has_value());
    // cotan's certified upper bound is below what the corner-average map provably attains
    REQUIRE(ca.valid == Certainty::Holds);
    CHECK(*cc.mips_squared.upper < ca.mips_squared.lower);
    REQUIRE(cc.sj_lower.has_value());
    CHECK(*cc.sj_lower >= ca.scaled_jacobian.upper * Rational(999, 1000));
  }
}
