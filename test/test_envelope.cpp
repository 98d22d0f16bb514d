// Tests of the envelope module: rational bounds of Sec. 5.4.1, the apex of Construction
// 4.1 (all cases of Fig. 6), warp maps and their MIPS relative to a domain triangle,
// convergence under bisection (Props. 4.2, 4.3), corner envelopes (Algorithm 1), virtual
// bisectors (Fig. 10) and the exact overlap/margin tests of step (2e).
#include <doctest/doctest.h>

#include "certmesh/exact/tan_bounds.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/bezier/barycentric_extension.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/bezier/jacobian.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/envelope/apex.hpp"
#include "certmesh/envelope/corner.hpp"
#include "certmesh/envelope/overlap.hpp"
#include "certmesh/envelope/params.hpp"
#include "certmesh/envelope/virtual_bisector.hpp"
#include "certmesh/envelope/warp.hpp"
#include "certmesh/envelope/warp_quality.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/geom/mips.hpp"
#include "certmesh/geom/predicates.hpp"
#include "certmesh/geom/segment.hpp"
#include "certmesh/quality/certified_tests.hpp"

#include <random>
#include <vector>

using namespace certmesh;
using namespace certmesh::envelope;

namespace {

Rational rnd(std::mt19937& g, int lo, int hi, int den) {
  std::uniform_int_distribution<int> d(lo, hi);
  return Rational(d(g), den);
}

Point2 rnd_point(std::mt19937& g, int range, int den) {
  return {rnd(g, -range, range, den), rnd(g, -range, range, den)};
}

// Independent rational bracket of sqrt(x) by bisection (test oracle, not sqrt_bounds).
std::pair<Rational, Rational> bisect_sqrt(const Rational& x, int iterations) {
  Rational lo(0), hi = x > 1 ? x : Rational(1);
  for (int i = 0; i < iterations; ++i) {
    const Rational mid = (lo + hi) / 2;
    (mid * mid <= x ? lo : hi) = mid;
  }
  return {lo, hi};
}

Rational plus_inverse(const Rational& x) { return x + 1 / x; }

const QualityParams kParams{};
const RationalAngle kPhi = angle_from_tan(kParams.tan_phi);

// Exact MIPS |M|_F^2 / det M of a 2x2 matrix (columns a, b).
Rational matrix_mips(const Point2& a, const Point2& b) {
  return (squared_length(a) + squared_length(b)) / cross(a, b);
}

BezierCurve curve_of(std::vector<Point2> poles) { return BezierCurve(std::move(poles)); }

Point2 P(long x, long y) { return {Rational(x), Rational(y)}; }
Point2 P(const Rational& x, const Rational& y) { return {x, y}; }

}  // namespace

// ---------------------------------------------------------------- params (Sec. 5.4.1)

TEST_CASE("mu_phi_upper is an upper bound of (3 + t^2) / (sqrt3 t) and close") {
  std::mt19937 gen(11);
  for (int trial = 0; trial < 30; ++trial) {
    const Rational t = trial == 0 ? kParams.tan_phi : rnd(gen, 1, 400, 400);
    const Rational u = mu_phi_upper(t);
    const Rational sq = worst_mips_squared_for_min_angle(t);
    CHECK(u * u >= sq);
    CHECK((u - Rational(1, 1000000000)) * (u - Rational(1, 1000000000)) < sq);
  }
  // Appendix B / DESIGN.md: 3.4927... for t = 109/200.
  const Rational u = mu_phi_upper(kParams.tan_phi);
  CHECK(u > Rational(34927, 10000));
  CHECK(u < Rational(34928, 10000));
}

TEST_CASE("mu_g_lower brackets the paper's mu_g from below, tightly; nullopt below mu_phi") {
  const Rational t = kParams.tan_phi;
  const auto [phi_lo, phi_hi] = bisect_sqrt(worst_mips_squared_for_min_angle(t), 90);
  std::mt19937 gen(12);
  std::vector<Rational> mus = {Rational(4), Rational(5), Rational(10), Rational(50), Rational(7, 2),
                               Rational(3493, 1000)};
  for (int i = 0; i < 10; ++i) mus.push_back(rnd(gen, 3500, 100000, 1000));
  for (const Rational& mu : mus) {
    const auto low = mu_g_lower(mu, t);
    REQUIRE(low.has_value());
    const auto [r_mu_lo, r_mu_hi] = bisect_sqrt(mu * mu - 4, 90);
    const auto [r_phi_lo, r_phi_hi_unused] = bisect_sqrt(phi_lo * phi_lo - 4, 90);
    const auto [r_phi_lo_unused, r_phi_hi] = bisect_sqrt(phi_hi * phi_hi - 4, 90);
    (void)r_phi_hi_unused;
    (void)r_phi_lo_unused;
    // x = S(mu) / S(mu_phi) in [x_lo, x_hi]; x + 1/x increasing for x >= 1.
    const Rational x_lo = (mu + r_mu_lo) / (phi_hi + r_phi_hi);
    const Rational x_hi = (mu + r_mu_hi) / (phi_lo + r_phi_lo);
    REQUIRE(x_lo > 1);
    CHECK(*low <= plus_inverse(x_lo));                             // a lower bound ...
    CHECK(plus_inverse(x_hi) - *low < Rational(1, 1000000));       // ... and a close one
    CHECK(*low > 2);
    // The pipeline's per-element certificate with the worst linear triangle stays <= mu.
    CHECK(composed_mips_upper(*low, worst_mips_squared_for_min_angle(t)) < mu);
  }
  CHECK_FALSE(mu_g_lower(Rational(34, 10), t).has_value());  // below mu_phi: termination guard
  CHECK_FALSE(mu_g_lower(Rational(2), t).has_value());
  CHECK_FALSE(mu_g_lower(phi_lo, t).has_value());
}

TEST_CASE("composed_mips_upper bounds the MIPS of products of random matrices") {
  std::mt19937 gen(13);
  int tested = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Point2 a1 = rnd_point(gen, 20, 7), a2 = rnd_point(gen, 20, 7);
    const Point2 b1 = rnd_point(gen, 20, 5), b2 = rnd_point(gen, 20, 5);
    if (cross(a1, a2).sign() <= 0 || cross(b1, b2).sign() <= 0) continue;
    // Columns of A B: A b1, A b2 with A = [a1 a2].
    const Point2 c1 = b1.x * a1 + b1.y * a2, c2 = b2.x * a1 + b2.y * a2;
    const Rational ma = matrix_mips(a1, a2), mb = matrix_mips(b1, b2);
    const Rational bound = composed_mips_upper(ma, mb * mb);
    CHECK(matrix_mips(c1, c2) <= bound);
    // Tight for the worst rotation: the bound is s_a s_b + 1 / (s_a s_b) rounded up.
    const auto [ra_lo, ra_hi] = bisect_sqrt(ma * ma - 4, 80);
    const auto [rb_lo, rb_hi] = bisect_sqrt(mb * mb - 4, 80);
    (void)ra_lo;
    (void)rb_lo;
    const Rational s = (ma + ra_hi) * (mb + rb_hi) / 4;
    CHECK(bound - plus_inverse(s) < Rational(1, 100000));
    ++tested;
  }
  CHECK(tested > 50);
  CHECK(composed_mips_upper(Rational(2), Rational(4)) == 2);  // conformal o conformal
}

// ---------------------------------------------------------------- apex (Construction 4.1)

TEST_CASE("apex of a straight segment: isosceles, base angles exactly phi before rounding") {
  std::mt19937 gen(21);
  for (int trial = 0; trial < 20; ++trial) {
    const Point2 p0 = rnd_point(gen, 100, 3);
    Point2 pn = rnd_point(gen, 100, 3);
    if (pn == p0) continue;
    for (const int degree : {1, 3}) {
      const BezierCurve c = elevate(curve_of({p0, pn}), degree);
      for (const Side side : {Side::Left, Side::Right}) {
        const auto o = apex_candidate(c, side, kParams.tan_phi);
        REQUIRE(o.has_value());
        CHECK(squared_distance(*o, p0) == squared_distance(*o, pn));
        CHECK(compare_angles(angle_between(pn - p0, *o - p0), kPhi) == 0);
        CHECK(compare_angles(angle_between(p0 - pn, *o - pn), kPhi) == 0);
        CHECK(orient2d(p0, pn, *o) == (side == Side::Left ? 1 : -1));
        const auto rounded = apex(c, side, kParams);
        REQUIRE(rounded.has_value());
        CHECK(apex_is_valid(c, side, *rounded, kParams.tan_phi));
        // Rounding moves the slack candidate by at most 2^-k |pn - p0|.
        const auto slack = apex_candidate(c, side, kParams.tan_phi * Rational(257, 256));
        CHECK(squared_distance(*rounded, *slack) <= power_of_two(-2 * kParams.rounding_k) * width_squared(c));
      }
    }
  }
}

TEST_CASE("apex on cubic arcs: every case of Fig. 6") {
  // Arc bulging left: both tangents inside for Left, both outside for Right.
  const BezierCurve arc = curve_of({P(0, 0), P(1, 1), P(2, 1), P(3, 0)});
  // S-curve: start tangent inside, end tangent outside for Left (mixed).
  const BezierCurve s_curve = curve_of({P(0, 0), P(1, 1), P(2, -1), P(3, 0)});
  const Point2 base = arc.back() - arc.front();
  struct Case {
    const BezierCurve* c;
    Side side;
    bool start_inside, end_inside;
  };
  const Case cases[] = {{&arc, Side::Left, true, true},
                        {&arc, Side::Right, false, false},
                        {&s_curve, Side::Left, true, false},
                        {&s_curve, Side::Right, false, true}};
  for (const Case& k : cases) {
    const BezierCurve& c = *k.c;
    const auto o = apex_candidate(c, k.side, kParams.tan_phi);
    REQUIRE(o.has_value());
    const Point2 p0 = c.front(), pn = c.back();
    // The rotated line is phi away from the tangent (inside) or from the base (outside).
    const Point2 ref0 = k.start_inside ? start_tangent(c) : base;
    const Point2 refn = k.end_inside ? end_tangent(c) : Point2(-base);
    CHECK(compare_angles(angle_between(ref0, *o - p0), kPhi) == 0);
    CHECK(compare_angles(angle_between(refn, *o - pn), kPhi) == 0);
    const auto rounded = apex(c, k.side, kParams);
    REQUIRE(rounded.has_value());
    CHECK(apex_is_valid(c, k.side, *rounded, kParams.tan_phi));
    // Independent check of the three angles of Construction 4.1 on the rounded apex.
    const RationalAngle hi = supplement(multiply_angle(kPhi, 2));
    for (const auto& [u, v] : {std::pair{pn - *rounded, p0 - *rounded},
                               std::pair{*rounded - p0, c.poles[1] - p0},
                               std::pair{c.poles[2] - pn, *rounded - pn}}) {
      CHECK(angle_at_least(u, v, kPhi));
      CHECK(angle_at_most(u, v, hi));
    }
  }
}

TEST_CASE("apex validity rejects curves with too large control angles") {
  // Both tangents inside at 60.3 degrees: apex angle 180 - 2 phi - 120.5 < phi.
  const BezierCurve steep = curve_of({P(0, 0), P(4, 7), P(12, 7), P(16, 0)});
  CHECK_FALSE(apex(steep, Side::Left, kParams).has_value());
  CHECK(apex(steep, Side::Right, kParams).has_value());  // outside: phi + 60.3 <= 180 - 2 phi
  // Tangent outside at 99.5 degrees: inner angle phi + 99.5 > 180 - 2 phi.
  const BezierCurve hook = curve_of({P(0, 0), P(-1, 6), P(6, 1), P(7, 0)});
  CHECK_FALSE(apex(hook, Side::Right, kParams).has_value());
  // A degenerate first control vector uses the next one (p1 == p0).
  const BezierCurve repeated = curve_of({P(0, 0), P(0, 0), P(2, 1), P(3, 0)});
  const auto o = apex(repeated, Side::Left, kParams);
  REQUIRE(o.has_value());
  CHECK(angle_at_least(*o - P(0, 0), P(2, 1), kPhi));
  // Closed curves have no base line.
  CHECK_FALSE(apex(curve_of({P(0, 0), P(1, 1), P(2, 0), P(0, 0)}), Side::Left, kParams).has_value());
}

// ---------------------------------------------------------------- warp maps (Def. 4.1)

TEST_CASE("warp map of a straight curve is the identity: MIPS exactly 2, det constant") {
  std::mt19937 gen(31);
  for (int trial = 0; trial < 8; ++trial) {
    const Point2 p0 = rnd_point(gen, 50, 2), pn = rnd_point(gen, 50, 2);
    if (p0 == pn) continue;
    const BezierCurve c = elevate(curve_of({p0, pn}), 2 + trial % 3);
    for (const Side side : {Side::Left, Side::Right}) {
      const auto o = apex(c, side, kParams);
      REQUIRE(o.has_value());
      const EnvelopeTriangle t = curve_envelope(c, side, *o);
      CHECK(orient2d(t.domain[0], t.domain[1], t.domain[2]) == 1);
      const BezierTriangle id = linear_triangle(t.domain[0], t.domain[1], t.domain[2], c.degree());
      CHECK(t.warp.net == id.net);
      const auto nets = warp_mips_nets(t.warp, t.domain);
      for (std::size_t k = 0; k < nets.det_x.net.size(); ++k) {
        CHECK(nets.det_x.net[k] == nets.det_x.net[0]);  // constant det: scaled Jacobian 1
        CHECK(nets.numerator.net[k] == 2 * nets.det_e * nets.det_x.net[k]);  // MIPS 2
      }
      CHECK(warp_mips_at_most(t.warp, t.domain, Rational(2), 4) == Certainty::Holds);
      CHECK(warp_mips_at_most(t.warp, t.domain, Rational(1999, 1000), 4) == Certainty::Fails);
      CHECK(warp_mips_upper(t.warp, t.domain, 4) == Rational(2));
      CHECK(scaled_jacobian_at_least(t.warp, Rational(1)).answer == Certainty::Holds);
      const WarpCheck w = check_warp(t, kParams, *mu_g_lower(kParams.mu, kParams.tan_phi));
      CHECK(w.ok);
      // check_warp answers the identity without subdividing, with the full test's answers
      CHECK(is_identity_on(t.warp, t.domain));
      QualityParams exact_one = kParams;
      exact_one.rho = 1;
      CHECK(check_warp(t, exact_one, Rational(2)).ok);
      const WarpCheck below_two = check_warp(t, kParams, Rational(1999, 1000));
      CHECK_FALSE(below_two.ok);
      CHECK(below_two.reason == WarpCheck::Mips);
    }
  }
  // Not the identity: a curved edge; collinear poles spaced unevenly (t not linear); a
  // domain other than the map's corners.
  const BezierCurve arc = curve_of({P(0, 0), P(2, 1), P(5, 1), P(7, 0)});
  const EnvelopeTriangle curved = curve_envelope(arc, Side::Right, *apex(arc, Side::Right, kParams));
  CHECK_FALSE(is_identity_on(curved.warp, curved.domain));
  const BezierCurve uneven = curve_of({P(0, 0), P(1, 0), P(3, 0), P(6, 0)});
  const EnvelopeTriangle slow = curve_envelope(uneven, Side::Left, P(3, 1));
  CHECK_FALSE(is_identity_on(slow.warp, slow.domain));
  const BezierTriangle id = linear_triangle(P(0, 0), P(4, 0), P(0, 4), 3);
  CHECK(is_identity_on(id, {P(0, 0), P(4, 0), P(0, 4)}));
  CHECK_FALSE(is_identity_on(id, {P(0, 0), P(4, 0), P(0, 5)}));
}

TEST_CASE("warp MIPS relative to a domain triangle equals pointwise exact evaluation") {
  std::mt19937 gen(32);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 1 + trial % 4;
    std::array<Point2, 3> dom{rnd_point(gen, 30, 3), rnd_point(gen, 30, 3), rnd_point(gen, 30, 3)};
    if (orient2d(dom[0], dom[1], dom[2]) <= 0) std::swap(dom[1], dom[2]);
    if (orient2d(dom[0], dom[1], dom[2]) <= 0) continue;
    BezierTriangle g = linear_triangle(rnd_point(gen, 30, 1), rnd_point(gen, 30, 1), rnd_point(gen, 30, 1), n);
    for (Point2& p : g.net) p += rnd_point(gen, 3, 4);
    const Point2 e1 = dom[0] - dom[2], e2 = dom[1] - dom[2];
    const Rational det_e = cross(e1, e2);
    const BezierTriangle xu = derivative_u(g), xv = derivative_v(g);
    for (int s = 0; s < 6; ++s) {
      const Rational a = rnd(gen, 0, 60, 60), b = rnd(gen, 0, 60, 60);
      if (a + b > 1) continue;
      const Bary u{a, b, 1 - a - b};
      const Point2 du = evaluate(xu, u), dv = evaluate(xv, u);
      // J = X E^-1 with E^-1 = [[e2.y, -e2.x], [-e1.y, e1.x]] / det E.
      const Point2 j1 = (e2.y * du - e1.y * dv) / det_e, j2 = (e1.x * dv - e2.x * du) / det_e;
      const auto m = warp_mips_at(g, dom, u);
      if (cross(j1, j2).sign() <= 0) {
        CHECK_FALSE(m.has_value());
        continue;
      }
      REQUIRE(m.has_value());
      CHECK(*m == matrix_mips(j1, j2));
    }
    // Certified answers agree with point values.
    if (const auto upper = warp_mips_upper(g, dom, 6)) {
      CHECK(warp_mips_at_most(g, dom, *upper, 8) != Certainty::Fails);
      for (int s = 0; s < 5; ++s) {
        const Rational a = rnd(gen, 0, 40, 40), b = rnd(gen, 0, 40, 40);
        if (a + b > 1) continue;
        const auto m = warp_mips_at(g, dom, Bary{a, b, 1 - a - b});
        REQUIRE(m.has_value());
        CHECK(*m <= *upper);
      }
    }
  }
}

TEST_CASE("the equilateral metric reproduces quality/'s Q and MIPS test") {
  std::mt19937 gen(33);
  for (int trial = 0; trial < 6; ++trial) {
    const int n = 2 + trial % 3;
    BezierTriangle g = linear_triangle(P(0, 0), P(20, 1), P(9, 17), n);
    for (Point2& p : g.net) p += rnd_point(gen, 2, 3);
    const auto q = jacobian_polynomials(g).q;
    CHECK(mips_numerator_net(g, DomainMetric{Rational(1), Rational(1, 2), Rational(1)}).net == q.net);
    // quality/'s termwise test Q_g <= (sqrt3/2) mu Det_g at level 0 holds exactly when
    // mu >= (2/sqrt3) max Q_g / Det_g: take mu just above from the ratio of our net.
    const auto d = jacobian_polynomials(g).det;
    Rational c(0);
    for (std::size_t k = 0; k < q.net.size(); ++k) {
      REQUIRE(d.net[k].sign() > 0);
      c = std::max(c, q.net[k] / d.net[k]);
    }
    const Rational mu = sqrt_upper(4 * c * c / 3, 30);
    CHECK(mips_at_most(g, mu).answer == Certainty::Holds);
  }
}

// Props. 4.2 and 4.3: under repeated bisection the apexes exist and the warp checks pass.
TEST_CASE("bisection of a cubic arc eventually passes all warp checks") {
  const BezierCurve arc = curve_of({P(0, 0), P(2, 5), P(7, 6), P(9, -1)});
  const Rational mu_g = *mu_g_lower(kParams.mu, kParams.tan_phi);
  std::vector<BezierCurve> pieces{arc};
  int level = 0;
  for (; level <= 8; ++level) {
    bool all_ok = true;
    for (const BezierCurve& p : pieces)
      for (const Side side : {Side::Left, Side::Right}) {
        const auto o = apex(p, side, kParams);
        if (!o) {
          all_ok = false;
          continue;
        }
        if (!check_warp(curve_envelope(p, side, *o), kParams, mu_g).ok) all_ok = false;
      }
    if (all_ok) break;
    std::vector<BezierCurve> next;
    for (const BezierCurve& p : pieces) {
      auto [a, b] = split(p, Rational(1, 2));
      next.push_back(std::move(a));
      next.push_back(std::move(b));
    }
    pieces = std::move(next);
  }
  CHECK(level <= 8);
  CHECK(level >= 1);  // the whole arc (control angle > 60 degrees) has no valid envelope
}

TEST_CASE("random x-monotone cubics: apexes and warp checks after finitely many bisections") {
  // x-monotone control polygons: regular curves without self-intersections (Prop. 4.2, 4.3).
  std::mt19937 gen(35);
  const Rational mu_g = *mu_g_lower(Rational(10), kParams.tan_phi);
  for (int trial = 0; trial < 4; ++trial) {
    const BezierCurve c = curve_of({P(0, 0), P(Rational(1), rnd(gen, -8, 8, 8)), P(Rational(2), rnd(gen, -8, 8, 8)),
                                    P(Rational(3), rnd(gen, -8, 8, 8))});
    std::vector<BezierCurve> todo{c};
    int done = 0, deepest = 0;
    std::vector<int> depth_of{0};
    while (!todo.empty()) {
      const BezierCurve p = todo.back();
      const int d = depth_of.back();
      todo.pop_back();
      depth_of.pop_back();
      bool ok = true;
      for (const Side side : {Side::Left, Side::Right}) {
        const auto o = apex(p, side, kParams);
        ok = ok && o && check_warp(curve_envelope(p, side, *o), kParams, mu_g).ok;
      }
      if (ok) {
        ++done;
        deepest = std::max(deepest, d);
        continue;
      }
      REQUIRE(d < 9);
      auto [a, b] = split(p, Rational(1, 2));
      todo.push_back(a);
      todo.push_back(b);
      depth_of.push_back(d + 1);
      depth_of.push_back(d + 1);
    }
    CHECK(done >= 1);
  }
}

TEST_CASE("check_warp names the failing condition") {
  const BezierCurve arc = curve_of({P(0, 0), P(2, 1), P(5, 1), P(7, 0)});
  const auto pieces = split(arc, Rational(1, 2));
  const BezierCurve& p = pieces.first;
  const auto o = apex(p, Side::Right, kParams);
  REQUIRE(o.has_value());
  const EnvelopeTriangle t = curve_envelope(p, Side::Right, *o);
  REQUIRE(scaled_jacobian_at_least(t.warp, kParams.rho).answer == Certainty::Holds);
  // Just below the exact MIPS at a corner of the domain: a certified failure of (2c).
  const auto at_corner = warp_mips_at(t.warp, t.domain, bary_corner(0));
  REQUIRE(at_corner.has_value());
  CHECK(*at_corner > 2);
  const WarpCheck w = check_warp(t, kParams, *at_corner - Rational(1, 1000));
  CHECK_FALSE(w.ok);
  CHECK(w.reason == WarpCheck::Mips);
  // The certified upper bound passes the certified test.
  const auto upper = warp_mips_upper(t.warp, t.domain, kParams.quality_depth);
  REQUIRE(upper.has_value());
  CHECK(*upper >= *at_corner);
  CHECK(warp_mips_at_most(t.warp, t.domain, *upper * Rational(1001, 1000), kParams.quality_depth) == Certainty::Holds);
  // A scaled Jacobian demand of 1 fails for a curved map (det J not constant).
  QualityParams strict = kParams;
  strict.rho = 1;
  CHECK(check_warp(t, strict, Rational(100)).reason == WarpCheck::ScaledJacobian);
}

// ---------------------------------------------------------------- corner envelopes

namespace {

// A cubic arc leaving p0 in direction d (a rational similarity of a fixed arc).
BezierCurve arc_from(const Point2& p0, const Point2& d, const Rational& bend) {
  // Tangent at p0 exactly along d (p1 - p0 = d), curvature from `bend`.
  const std::vector<Point2> local = {P(0, 0), P(1, 0), P(Rational(2), bend), P(Rational(3), bend / 2)};
  std::vector<Point2> poles;
  for (const Point2& l : local) poles.push_back(p0 + Point2{d.x * l.x - d.y * l.y, d.y * l.x + d.x * l.y});
  return BezierCurve(poles);
}

void check_corner(const Point2& p0, const std::vector<BezierCurve>& curves, const std::vector<int>& sectors) {
  Rational r2 = width_squared(curves[0]);
  for (const BezierCurve& c : curves) r2 = std::min(r2, width_squared(c));
  // The pipeline's rule (step (2)): a corner warp failing the scaled Jacobian bound is
  // recomputed from a halved radius; Prop. 4.5 says this ends.
  CornerResult res = corner_envelopes(p0, curves, sectors, r2, kParams);
  int restarts = 0;
  const auto all_pass = [&] {
    for (const EnvelopeTriangle& t : res.triangles)
      if (scaled_jacobian_at_least(t.warp, kParams.rho).answer != Certainty::Holds) return false;
    return true;
  };
  while (!all_pass() && restarts < 20) {
    res = corner_envelopes(p0, curves, sectors, res.r_squared / 2, kParams);
    ++restarts;
  }
  CHECK(restarts < 20);
  REQUIRE(res.triangles.size() == sectors.size());
  const RationalAngle upper = supplement(kPhi);
  for (std::size_t k = 0; k < sectors.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(sectors[k]), j = (i + 1) % curves.size();
    const EnvelopeTriangle& t = res.triangles[k];
    const Rational ti = res.t_q[i], tj = res.t_q[j];
    CHECK(ti < Rational(1, 2));
    CHECK(tj < Rational(1, 2));
    CHECK(ti.sign() > 0);
    // q_i exactly on the curves, outside (or on) the final circle.
    CHECK(t.domain[0] == p0);
    CHECK(t.domain[1] == evaluate(curves[i], ti));
    CHECK(t.domain[2] == evaluate(curves[j], tj));
    CHECK(squared_distance(p0, t.domain[1]) >= res.r_squared);
    CHECK(squared_distance(p0, t.domain[2]) >= res.r_squared);
    CHECK(orient2d(t.domain[0], t.domain[1], t.domain[2]) == 1);
    // Outer angles alpha in [90, 180 - phi], checked independently.
    const Point2 ai = derivative_at(curves[i], ti), aj = derivative_at(curves[j], tj);
    const Point2 e = t.domain[2] - t.domain[1];
    CHECK(cross(ai, e).sign() > 0);
    CHECK(cross(aj, -e).sign() < 0);
    CHECK(angle_at_least(ai, e, right_angle()));
    CHECK(angle_at_most(ai, e, upper));
    CHECK(angle_at_least(aj, -e, right_angle()));
    CHECK(angle_at_most(aj, -e, upper));
    // The warp conforms to the curves and the straight edge.
    CHECK(edge_curve(t.warp, 0) == restrict_to(curves[i], Rational(0), ti));
    CHECK(edge_curve(t.warp, 2) == restrict_to(curves[j], tj, Rational(0)));
    CHECK(edge_curve(t.warp, 1) == elevate(curve_of({t.domain[1], t.domain[2]}), curves[i].degree()));
    CHECK(scaled_jacobian_at_least(t.warp, kParams.rho).answer == Certainty::Holds);
  }
}

Point2 direction_deg(int deg) {  // rational directions near the named angles
  switch (deg) {
    case 0: return P(1, 0);
    case 10: return P(Rational(1), Rational(1763, 10000));
    case 20: return P(Rational(1), Rational(3640, 10000));
    case 30: return P(Rational(1), Rational(5774, 10000));
    case 40: return P(Rational(1), Rational(8391, 10000));
    case 80: return P(Rational(1763, 10000), Rational(1));
    case 90: return P(0, 1);
  }
  return P(1, 0);
}

}  // namespace

TEST_CASE("corner envelopes at 10, 30, 90 degree corners between cubic arcs") {
  const Point2 p0 = P(Rational(3), Rational(-2));
  // Bending away from each other, and (not at 10 degrees, where they would meet) towards.
  for (const int deg : {10, 30, 90})
    for (const Rational& bend : {Rational(-1, 5), Rational(1, 4)}) {
      if (deg == 10 && bend > 0) continue;
      CAPTURE(deg);
      const std::vector<BezierCurve> curves = {arc_from(p0, direction_deg(0), bend),
                                               arc_from(p0, direction_deg(deg), -bend)};
      check_corner(p0, curves, {0});
    }
}

TEST_CASE("corner envelopes of a 3-curve joint share one radius and the middle point") {
  const Point2 p0 = P(1, 1);
  const std::vector<BezierCurve> curves = {arc_from(p0, direction_deg(0), Rational(1, 4)),
                                           arc_from(p0, direction_deg(40), Rational(-1, 5)),
                                           arc_from(p0, direction_deg(80), Rational(1, 6))};
  check_corner(p0, curves, {0, 1});
  const CornerResult res = corner_envelopes(p0, curves, {0, 1}, Rational(4), kParams);
  CHECK(res.triangles[0].domain[2] == res.triangles[1].domain[1]);
}

TEST_CASE("corner envelopes reject bad input and report limits") {
  const Point2 p0 = P(0, 0);
  const std::vector<BezierCurve> curves = {arc_from(p0, direction_deg(0), Rational(1, 5)),
                                           arc_from(p0, direction_deg(30), Rational(1, 5))};
  CHECK_THROWS_AS(corner_envelopes(p0, curves, {1}, Rational(1), kParams), InputError);  // reflex sector
  CHECK_THROWS_AS(corner_envelopes(P(1, 0), curves, {0}, Rational(1), kParams), InputError);
  // A start radius beyond the curves' reach needs halvings; none allowed: LimitError.
  CHECK_THROWS_AS(corner_envelopes(p0, curves, {0}, Rational(1000), kParams, 0), LimitError);
}

TEST_CASE("sharp corners are recognised; corner warps are checked against their own limit") {
  const Point2 p0 = P(0, 0);
  const Rational mu(5);
  // 10°: mu_phi(10°) = 9.9 > 5, exempt; 20°: mu_phi(20°) = 4.97 < 5, compensated (Sec. 5.4.1);
  // 90°: not sharp.
  for (const int deg : {10, 20, 90}) {
    CAPTURE(deg);
    const std::vector<BezierCurve> curves = {arc_from(p0, direction_deg(0), Rational(-1, 5)),
                                             arc_from(p0, direction_deg(deg), Rational(1, 5))};
    // The pipeline's loop: recompute from a halved radius until the corner warp passes.
    CornerResult res = corner_envelopes(p0, curves, {0}, Rational(9), kParams);
    const bool reachable = corner_mips_limit_at_zero_radius(res.triangles[0], mu, kParams.tan_phi).has_value();
    CHECK(reachable == (deg != 10));
    auto limit = [&] { return reachable ? corner_mips_limit(res.triangles[0], mu, kParams.tan_phi) : std::nullopt; };
    int restarts = 0;
    while ((reachable && !limit()) || !check_corner_warp(res.triangles[0], kParams, limit()).ok) {
      if (++restarts > 30) break;
      res = corner_envelopes(p0, curves, {0}, res.r_squared / 2, kParams);
    }
    CHECK(restarts <= 30);
    const EnvelopeTriangle& t = res.triangles[0];
    CHECK(corner_is_sharp(t, kParams.tan_phi) == (deg < 28));
    CHECK(scaled_jacobian_at_least(t.warp, kParams.rho).answer == Certainty::Holds);
    if (!reachable) continue;
    const Rational mu_g = *limit();
    CHECK(warp_mips_at_most(t.warp, t.domain, mu_g, kParams.quality_depth) == Certainty::Holds);
    // The compensation: the warp limit composed with the worst linear triangle whose angles
    // are at least the domain's smallest (and at least phi's) stays below mu.
    const Rational tan_min = std::min(*tan_of_smallest_angle(t.domain[0], t.domain[1], t.domain[2]), kParams.tan_phi);
    CHECK(composed_mips_upper(mu_g, worst_mips_squared_for_min_angle(tan_min)) < mu);
    if (deg == 90) CHECK(mu_g == *mu_g_lower(mu, kParams.tan_phi));
    if (deg == 20) CHECK(mu_g < *mu_g_lower(mu, kParams.tan_phi));
  }
}

// ---------------------------------------------------------------- virtual bisectors (Fig. 10)

namespace {

// The CCW sector angle theta from u1 to u2 is in [180 - 2 phi, 4 phi).
bool needs_split(const Point2& u1, const Point2& u2, const RationalAngle& phi) {
  const RationalAngle lo = supplement(multiply_angle(phi, 2));
  const bool four_phi_beyond_180 = compare_angles(multiply_angle(phi, 2), right_angle()) > 0;
  if (cross(u1, u2).sign() >= 0) {
    if (cross(u1, u2).sign() == 0 && dot(u1, u2).sign() > 0) return false;
    if (compare_ccw_angle(u1, u2, lo) < 0) return false;
    return four_phi_beyond_180 || compare_ccw_angle(u1, u2, multiply_angle(phi, 4)) < 0;
  }
  if (!four_phi_beyond_180) return false;
  // theta > 180: theta < 4 phi iff 360 - theta > 360 - 4 phi = 2 (180 - 2 phi) (< 180 here).
  return compare_angles(angle_between(u2, u1), multiply_angle(lo, 2)) > 0;
}

}  // namespace

TEST_CASE("virtual bisectors split wide sectors into two good halves near the bisector") {
  std::mt19937 gen(51);
  // The range [180 - 2 phi, 4 phi) is non-empty for phi > 30; the paper allows phi <= 45.
  for (const Rational& t : {Rational(21, 25), Rational(9, 10)}) {  // phi = 40.0, 41.99 degrees
    const RationalAngle phi = angle_from_tan(t);
    const RationalAngle lo = supplement(multiply_angle(phi, 2));
    int tested = 0;
    for (int trial = 0; trial < 400 && tested < 25; ++trial) {
      const Point2 u1 = rnd_point(gen, 50, 1), u2 = rnd_point(gen, 50, 1);
      if (u1 == P(0, 0) || u2 == P(0, 0)) continue;
      if (!needs_split(u1, u2, phi)) continue;
      const auto w = virtual_bisector(u1, u2, t);
      REQUIRE(w.has_value());
      for (const auto& [a, b] : {std::pair{u1, *w}, std::pair{*w, u2}}) {
        CHECK(compare_ccw_angle(a, b, phi) > 0);
        CHECK(compare_ccw_angle(a, b, lo) < 0);
      }
      // Near the bisector: the two halves' squared cosines agree closely.
      const Rational c1 = dot(u1, *w) * dot(u1, *w) / (squared_length(u1) * squared_length(*w));
      const Rational c2 = dot(u2, *w) * dot(u2, *w) / (squared_length(u2) * squared_length(*w));
      CHECK(abs(c1 - c2) < Rational(1, 1000));
      ++tested;
    }
    CHECK(tested >= 10);
  }
  // Nothing to split for a 20-degree sector at phi = 40 degrees.
  CHECK_FALSE(virtual_bisector(P(1, 0), direction_deg(10), Rational(21, 25)).has_value());
}

// ---------------------------------------------------------------- overlap and margins (2e)

namespace {

// Independent oracle: area of a ∩ b by clipping b against a's half-planes.
Rational intersection_area2(const Triangle2& a_in, const Triangle2& b) {
  Triangle2 a = a_in;
  if (triangle_area2(a).sign() < 0) std::swap(a[1], a[2]);
  std::vector<Point2> poly(b.begin(), b.end());
  for (std::size_t k = 0; k < 3 && !poly.empty(); ++k) {
    const Point2 p = a[k], q = a[(k + 1) % 3];
    std::vector<Point2> out;
    for (std::size_t m = 0; m < poly.size(); ++m) {
      const Point2 x = poly[m], y = poly[(m + 1) % poly.size()];
      const Rational sx = cross(q - p, x - p), sy = cross(q - p, y - p);
      if (sx.sign() >= 0) out.push_back(x);
      if ((sx.sign() > 0 && sy.sign() < 0) || (sx.sign() < 0 && sy.sign() > 0))
        out.push_back(x + (sx / (sx - sy)) * (y - x));
    }
    poly = std::move(out);
  }
  Rational area(0);
  for (std::size_t m = 0; m + 2 < poly.size(); ++m)
    area += cross(poly[m + 1] - poly[0], poly[m + 2] - poly[0]);
  return abs(area);
}

}  // namespace

TEST_CASE("interiors_overlap on hand-made configurations") {
  const Triangle2 a{P(0, 0), P(4, 0), P(0, 4)};
  CHECK_FALSE(interiors_overlap(a, {P(0, 0), P(-2, 0), P(0, -3)}));  // shared vertex only
  CHECK_FALSE(interiors_overlap(a, {P(4, 0), P(0, 4), P(4, 4)}));    // shared edge
  CHECK_FALSE(interiors_overlap(a, {P(1, 0), P(3, 0), P(2, -1)}));   // collinear edges, opposite sides
  CHECK(interiors_overlap(a, {P(1, 1), P(2, 1), P(1, 2)}));          // containment
  CHECK(interiors_overlap({P(1, 1), P(2, 1), P(1, 2)}, a));
  CHECK(interiors_overlap(a, a));
  CHECK(interiors_overlap(a, {P(0, 4), P(4, 0), P(0, 0)}));          // same, other orientation
  CHECK(interiors_overlap(a, {P(3, 3), P(-1, 1), P(1, -1)}));        // crossing edges
  CHECK_FALSE(interiors_overlap(a, {P(1, 1), P(2, 2), P(3, 3)}));    // degenerate
}

TEST_CASE("touch_off_vertices: contacts a triangulation cannot have, with disjoint interiors") {
  const Triangle2 a{P(0, 0), P(4, 0), P(0, 4)};
  CHECK_FALSE(touch_off_vertices(a, {P(0, 0), P(-2, 0), P(0, -3)}));  // shared vertex only
  CHECK_FALSE(touch_off_vertices(a, {P(4, 0), P(0, 4), P(4, 4)}));    // shared edge
  CHECK_FALSE(touch_off_vertices(a, {P(5, 5), P(6, 5), P(5, 6)}));    // apart
  CHECK(touch_off_vertices(a, {P(2, 0), P(3, -1), P(1, -1)}));        // a vertex inside an edge
  CHECK(touch_off_vertices({P(2, 0), P(3, -1), P(1, -1)}, a));        // either order
  CHECK(touch_off_vertices(a, {P(1, 0), P(3, 0), P(2, -1)}));         // edges overlapping in part
  CHECK(touch_off_vertices(a, {P(0, 0), P(2, 0), P(1, -1)}));         // shared vertex, half an edge
  // the configuration found on circles tangent from inside (radii 1 : 2): one chord's end
  // is the midpoint of the other chord, both from the tangent point
  CHECK(touch_off_vertices({P(0, 0), P(2, 2), P(3, 0)}, {P(0, 0), P(1, 1), P(-1, 2)}));
  CHECK_FALSE(interiors_overlap({P(0, 0), P(2, 2), P(3, 0)}, {P(0, 0), P(1, 1), P(-1, 2)}));
}

TEST_CASE("interiors_overlap agrees with exact clipping on random triangles") {
  std::mt19937 gen(61);
  for (int trial = 0; trial < 400; ++trial) {
    const Triangle2 a{rnd_point(gen, 4, 1), rnd_point(gen, 4, 1), rnd_point(gen, 4, 1)};
    const Triangle2 b{rnd_point(gen, 4, 1), rnd_point(gen, 4, 1), rnd_point(gen, 4, 1)};
    CHECK(interiors_overlap(a, b) == (intersection_area2(a, b).sign() > 0));
  }
}

namespace {

// Test oracle for closer_than_margin, in Rational arithmetic from geom's segment functions:
// the distance of the closed triangles is 0 when they overlap or two edges cross or overlap,
// and otherwise the smallest vertex-to-edge distance that is not between on-curve points.
bool closer_oracle(const Triangle2& a, const std::array<bool, 3>& a_on, const Triangle2& b,
                   const std::array<bool, 3>& b_on, const Rational& lambda) {
  auto longest = [](const Triangle2& t) {
    return std::max({squared_distance(t[0], t[1]), squared_distance(t[1], t[2]), squared_distance(t[2], t[0])});
  };
  const Rational threshold = lambda * lambda * std::min(longest(a), longest(b));
  if (threshold.sign() <= 0) return false;
  if (interiors_overlap(a, b)) return true;
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t m = 0; m < 3; ++m) {
      const SegmentRelation r = segment_relation(a[k], a[(k + 1) % 3], b[m], b[(m + 1) % 3]);
      if (r == SegmentRelation::Crossing || r == SegmentRelation::Overlapping) return true;
    }
  auto near = [&](const Triangle2& s, const std::array<bool, 3>& s_on, const Triangle2& t,
                  const std::array<bool, 3>& t_on) {
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t m = 0; m < 3; ++m) {
        const Point2 &e0 = t[m], &e1 = t[(m + 1) % 3];
        const Rational d = point_segment_squared_distance(s[k], e0, e1);
        const bool at0 = squared_distance(s[k], e0) == d, at1 = squared_distance(s[k], e1) == d;
        const bool exempt = s_on[k] && ((at0 && t_on[m]) || (at1 && t_on[(m + 1) % 3]));
        if (!exempt && d < threshold) return true;
      }
    return false;
  };
  return near(a, a_on, b, b_on) || near(b, b_on, a, a_on);
}

// A random triangle near (cx, cy) in units of 1 / den, scaled by 2^shift.
Triangle2 rnd_triangle(std::mt19937& g, int den, int shift) {
  const Rational scale(Integer(1) << shift);
  Triangle2 t;
  for (Point2& p : t) p = rnd_point(g, 6, den) * scale;
  return t;
}

}  // namespace

TEST_CASE("closer_than_margin agrees with the Rational oracle in every integer tier") {
  std::mt19937 gen(29);
  // den 4: dyadic, small (FixedInt<2>); 21: odd common denominator; shift 35, 60 and 130:
  // the 256- and 512-bit tiers and GMP integers; den 1000003 and two primes near 2^32: lcm
  // beyond 2^62.
  const int dens[] = {4, 21, 4, 4, 4, 1000003};
  const int shifts[] = {0, 0, 35, 60, 130, 0};
  int close = 0, total = 0;
  for (int c = 0; c < 6; ++c)
    for (int trial = 0; trial < 150; ++trial) {
      Triangle2 a = rnd_triangle(gen, dens[c], shifts[c]), b = rnd_triangle(gen, dens[c], shifts[c]);
      if (c == 5) {  // two more large odd denominators: no common one below 2^62
        b[0].x = b[0].x + Rational(1, 4294967291LL);
        b[1].y = b[1].y + Rational(1, 4294967279LL);
      }
      if (trial % 3 == 0) b[0] = a[1];                     // a shared vertex
      const std::array<bool, 3> a_on{trial % 2 == 0, true, false}, b_on{true, trial % 4 < 2, false};
      const Rational lambda(1 + trial % 5, 7);
      const bool got = closer_than_margin(a, a_on, b, b_on, lambda);
      CHECK(got == closer_oracle(a, a_on, b, b_on, lambda));
      // the combined test: overlap as exact clipping says, too close as the oracle says
      const Relation r = relation(a, a_on, b, b_on, lambda);
      CHECK((r == Relation::Overlap) == (intersection_area2(a, b).sign() > 0));
      CHECK((r != Relation::Apart) == got);
      close += got;
      ++total;
    }
  CHECK(close > total / 10);  // both outcomes are exercised
  CHECK(close < total - total / 10);
}

TEST_CASE("closer_than_margin: near but apart, margin decides; on-curve vertex pairs exempt") {
  const Triangle2 a{P(0, 0), P(4, 0), P(2, 1)};
  const std::array<bool, 3> a_on{true, true, false};
  const auto b_at = [](const Rational& gap) {
    return Triangle2{P(Rational(1), 1 + gap), P(Rational(3), 1 + gap), P(Rational(2), 2 + gap)};
  };
  const std::array<bool, 3> b_off{false, false, false};
  // The margin is relative to the smaller element's longest edge (here b's: 2), so the
  // threshold distance is 2/5.
  const Rational lambda(1, 5);
  CHECK(closer_than_margin(a, a_on, b_at(Rational(3, 10)), b_off, lambda));
  CHECK(closer_than_margin(a, a_on, b_at(Rational(39, 100)), b_off, lambda));
  CHECK_FALSE(closer_than_margin(a, a_on, b_at(Rational(2, 5)), b_off, lambda));
  CHECK_FALSE(closer_than_margin(a, a_on, b_at(Rational(1, 2)), b_off, lambda));
  // A tiny element near a big one: its own size sets the margin.
  const Triangle2 tiny{P(Rational(2), Rational(11, 10)), P(Rational(21, 10), Rational(11, 10)),
                       P(Rational(41, 20), Rational(6, 5))};
  CHECK_FALSE(closer_than_margin(a, a_on, tiny, b_off, lambda));  // gap 1/10 > lambda L (about 0.022)
  CHECK(closer_than_margin(a, a_on, tiny, b_off, Rational(2)));  // gap 1/10 < 2 L (about 0.22)
  CHECK(closer_than_margin(a, a_on, b_at(Rational(0)), b_off, lambda));  // touching
  // Two on-curve vertices close together (adjacent along a curve): exempt.
  const Triangle2 c{P(Rational(4) + Rational(1, 100), Rational(0)), P(8, 0), P(6, -1)};
  CHECK_FALSE(closer_than_margin(a, a_on, c, {true, true, false}, lambda));
  CHECK(closer_than_margin(a, a_on, c, {false, true, false}, lambda));
  // Shared on-curve vertex (a joint), far elsewhere: exempt as well.
  const Triangle2 d{P(4, 0), P(8, 0), P(6, -2)};
  CHECK_FALSE(closer_than_margin(a, a_on, d, {true, true, false}, lambda));
  // Overlap is always too close.
  CHECK(closer_than_margin(a, a_on, {P(1, 0), P(3, 0), P(2, -1)}, {true, true, false}, lambda));
  CHECK(triangle_area2(a) == 4);
}

TEST_CASE("Appendix E: the warp limit that keeps a corner angle") {
  const Rational t = kDefaultTanPhi;  // phi = 28.59 degrees
  const Rational mu_g = *mu_g_lower(Rational(5), t);
  // cot tau' of Appendix E at s(m), with upper bounds of the square roots (tests' own).
  const auto cot_upper = [&](const Rational& m) {
    const Rational r = sqrt_upper(1 + t * t, 60), s = (m + sqrt_upper(m * m - 4, 60)) / 2;
    return (s * (r + 1) - (r - 1) / s) / (2 * t);
  };
  const auto cot_lower = [&](const Rational& m) {
    const Rational r = sqrt_lower(1 + t * t, 60), s = (m + sqrt_lower(m * m - 4, 60)) / 2;
    return (s * (r + 1) - (r - 1) / s) / (2 * t);
  };
  // A target far below phi: the limit of mu 5 is kept as it is.
  const Rational tan10 = tan_degrees_above(Rational(10));
  CHECK(*warp_mips_for_angle(t, tan10, mu_g) == mu_g);
  CHECK(cot_upper(mu_g) <= 1 / tan10);
  // 25 degrees: a tighter limit, proven to keep 25 degrees and nearly the largest that does.
  const Rational tan25 = tan_degrees_above(Rational(25));
  const auto m = warp_mips_for_angle(t, tan25, mu_g);
  REQUIRE(m.has_value());
  CHECK(*m > 2);
  CHECK(*m < mu_g);
  CHECK(cot_upper(*m) <= 1 / tan25);
  CHECK(cot_lower(*m + power_of_two(-30)) > 1 / tan25);
  // s = 1 (m = 2) keeps the angle itself, so no target at or above phi can be kept.
  CHECK_FALSE(warp_mips_for_angle(t, t, mu_g).has_value());
  CHECK_FALSE(warp_mips_for_angle(t, t * 2, mu_g).has_value());
  CHECK_THROWS_AS(warp_mips_for_angle(t, tan25, Rational(2)), std::invalid_argument);
}


// --- rational warps (envelope/warp.hpp, warp_quality.hpp)

TEST_CASE("rational warp: equal weights give the polynomial warp's answers") {
  // a cubic envelope of the kind step 2 builds, then the same map with every weight 3
  const BezierCurve c({{0, 0}, {1, 1}, {2, 1}, {3, 0}});
  const auto o = apex(c, Side::Left, kParams);
  REQUIRE(o.has_value());
  const EnvelopeTriangle t = curve_envelope(c, Side::Left, *o);
  const RationalBezierTriangle same{t.warp, {t.warp.degree, std::vector<Rational>(t.warp.net.size(), Rational(3))}};
  const auto upper = warp_mips_upper(t.warp, t.domain, 8);
  REQUIRE(upper.has_value());
  const auto r_upper = rational_warp_mips_upper(same, t.domain, 8);
  REQUIRE(r_upper.has_value());
  CHECK(rational_warp_mips_at_most(same, t.domain, *upper + Rational(1, 100), 8) == Certainty::Holds);
  // the exact value at the apex corner refutes any smaller limit, for both forms
  const Rational at_corner = *warp_mips_at(t.warp, t.domain, bary_corner(2));
  CHECK(warp_mips_at_most(t.warp, t.domain, at_corner - Rational(1, 100), 8) == Certainty::Fails);
  CHECK(rational_warp_mips_at_most(same, t.domain, at_corner - Rational(1, 100), 8) == Certainty::Fails);
  CHECK(*r_upper >= at_corner);
}

TEST_CASE("rational warp: a quarter-circle piece, weight 1 on the straight edges, the arc on edge 0") {
  const RationalBezierCurve q({{1, 0}, {1, 1}, {0, 1}}, {Rational(1), Rational(1), Rational(2)});
  const WeightedCurve piece = with_unit_end_weights(restrict_to(q, Rational(0), Rational(1, 16)));
  REQUIRE(piece.curve.degree() == 3);
  for (Side side : {Side::Left, Side::Right}) {
    const auto o = apex(piece.curve, side, kParams);
    REQUIRE(o.has_value());
    const EnvelopeTriangle t = curve_envelope(piece.curve, side, *o, piece.weights);
    REQUIRE(t.is_rational());
    REQUIRE(t.has_positive_weights());
    const RationalBezierTriangle r = t.rational();
    for (int l : {1, 2})
      for (const Rational& w : edge_curve(r, l).weights) CHECK(w == 1);
    const RationalBezierCurve e0 = edge_curve(r, 0);
    for (int k = 0; k <= 8; ++k) {
      const Point2 p = evaluate(e0, Rational(k, 8));
      CHECK(p.x * p.x + p.y * p.y == 1);
    }
    // edge 0 is the piece itself (reversed on the Right), point for point
    const WeightedCurve expected = side == Side::Left ? piece : reversed(piece.curve, piece.weights);
    CHECK(e0.poles == expected.curve.poles);
    CHECK(e0.weights == expected.weights);
    CHECK(check_warp(t, kParams, *mu_g_lower(kParams.mu, kParams.tan_phi)).ok);
    // the certified bound is at least the exact MIPS at the corners of the domain
    const auto bound = rational_warp_mips_upper(r, t.domain, kParams.quality_depth);
    REQUIRE(bound.has_value());
    CHECK(rational_warp_mips_at_most(r, t.domain, *bound, kParams.quality_depth) == Certainty::Holds);
  }
}
