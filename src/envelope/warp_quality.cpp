#include "certmesh/envelope/warp_quality.hpp"

#include "certmesh/bezier/jacobian.hpp"
#include "certmesh/bezier/rational_jacobian.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/bezier/triangle_product.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/quality/certified_tests.hpp"
#include "certmesh/quality/enclosures.hpp"

#include <boost/multiprecision/integer.hpp>

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

namespace certmesh::envelope {

namespace {

// The domain metric times a positive integer (MIPS relative to the domain does not change
// when the domain is scaled): integer Gram entries and det E.
struct IntegerMetric {
  Integer e1e1, e1e2, e2e2, det_e;
  Integer k;  // the factor: e1e1 = k |e1|^2, ..., det_e = k det E
};

Integer lcm_of_denominators(const std::vector<const Rational*>& values) {
  Integer l = 1;
  for (const Rational* v : values) l = boost::multiprecision::lcm(l, denominator_of(*v));
  return l;
}

IntegerMetric integer_metric(const DomainMetric& m, const Rational& det_e) {
  const Integer k = lcm_of_denominators({&m.e1e1, &m.e1e2, &m.e2e2, &det_e});
  const auto as_int = [&](const Rational& r) { return numerator_of(r) * (k / denominator_of(r)); };
  return {as_int(m.e1e1), as_int(m.e1e2), as_int(m.e2e2), as_int(det_e), k};
}

struct IntVec {
  Integer x, y;
};

// N and det X as Integer nets with quality/'s scale convention (exact = entry / scale, the
// same scale for both), so that quality/'s subdivision code handles them: the map is
// scaled to integer control points first (an exact similarity, as in bezier/jacobian).
IntegerJacobianNets integer_mips_nets(const BezierTriangle& g, const IntegerMetric& m) {
  require_triangle_net(g, "warp MIPS");
  if (g.degree < 1) throw InputError("warp MIPS: a degree-0 map has no Jacobian");
  std::vector<const Rational*> coords;
  for (const Point2& p : g.net) {
    coords.push_back(&p.x);
    coords.push_back(&p.y);
  }
  const Integer common = lcm_of_denominators(coords);
  BernsteinTriangle<IntVec> ip{g.degree, {}};
  for (const Point2& p : g.net)
    ip.net.push_back({numerator_of(p.x) * (common / denominator_of(p.x)),
                      numerator_of(p.y) * (common / denominator_of(p.y))});
  // Derivative nets without the factor n (it goes into the scale): (x_u, x_v) per index.
  struct Pair {
    IntVec u, v;
  };
  const int d1 = g.degree - 1;
  BernsteinTriangle<Pair> uv{d1, {}};
  for (int i = d1; i >= 0; --i)
    for (int j = d1 - i; j >= 0; --j) {
      const int k = d1 - i - j;
      const IntVec& base = ip.at(i, j, k + 1);
      const IntVec& pu = ip.at(i + 1, j, k);
      const IntVec& pv = ip.at(i, j + 1, k);
      uv.net.push_back({{pu.x - base.x, pu.y - base.y}, {pv.x - base.x, pv.y - base.y}});
    }
  // The scaled Bernstein form (entry r times C(d1; r)) makes both products plain
  // convolutions over the product table's index pairs (mpz_addmul). The MIPS numerator is
  // sum over c in {x, y} of (u_c, v_c)_r M (u_c, v_c)_s with the symmetric
  // M = [[e2e2, -e1e2], [-e1e2, e1e1]]: M is applied once per entry, and each unordered
  // pair {r, s} is taken once (its two ordered terms are equal).
  const std::vector<Integer>& mult = product_table(d1, 0).result_multinomial;
  const std::size_t size = uv.net.size();
  std::vector<std::array<Integer, 4>> pv(size), mv(size);  // (u_x, u_y, v_x, v_y), M applied
  for (std::size_t r = 0; r < size; ++r) {
    const Pair& e = uv.net[r];
    pv[r] = {mult[r] * e.u.x, mult[r] * e.u.y, mult[r] * e.v.x, mult[r] * e.v.y};
    for (std::size_t c = 0; c < 2; ++c) {
      mv[r][c] = m.e2e2 * pv[r][c] - m.e1e2 * pv[r][c + 2];
      mv[r][c + 2] = m.e1e1 * pv[r][c + 2] - m.e1e2 * pv[r][c];
    }
  }
  const ProductTable& square = product_table(d1, d1);
  std::vector<Integer> num(triangle_net_size(2 * d1)), det(num.size());
  add_symmetric_products(square, num, [&](Integer& g, std::size_t r, std::size_t s) {
    for (std::size_t k = 0; k < 4; ++k) mpz_addmul(g.backend().data(), mv[r][k].backend().data(), pv[s][k].backend().data());
  });
  for (const ProductTerm& t : square.terms) {  // det is not symmetric in (r, s): every ordered pair
    mpz_addmul(det[t.g].backend().data(), pv[t.r][0].backend().data(), pv[t.s][3].backend().data());
    mpz_submul(det[t.g].backend().data(), pv[t.r][1].backend().data(), pv[t.s][2].backend().data());
  }
  for (std::size_t k = 0; k < det.size(); ++k) {
    num[k] *= square.cofactor[k];
    det[k] *= square.cofactor[k];
  }
  const Integer n2 = Integer(g.degree) * g.degree;
  return {{2 * d1, std::move(det)}, {2 * d1, std::move(num)},
          Rational(square.common_multiple * common * common, n2)};
}

Rational domain_det(const std::array<Point2, 3>& domain) {
  const Rational det_e = cross(domain[0] - domain[2], domain[1] - domain[2]);
  if (det_e.sign() <= 0) throw InputError("warp MIPS: the domain triangle is not counter-clockwise");
  return det_e;
}

}  // namespace

DomainMetric domain_metric(const std::array<Point2, 3>& domain) {
  const Point2 e1 = domain[0] - domain[2];
  const Point2 e2 = domain[1] - domain[2];
  return {dot(e1, e1), dot(e1, e2), dot(e2, e2)};
}

BernsteinTriangle<Rational> mips_numerator_net(const BezierTriangle& g, const DomainMetric& metric) {
  const IntegerMetric m = integer_metric(metric, Rational(1));
  const IntegerJacobianNets nets = integer_mips_nets(g, m);
  BernsteinTriangle<Rational> out{nets.q.degree, {}};
  for (const Integer& c : nets.q.net) out.net.push_back(Rational(c) / (nets.scale * Rational(m.k)));
  return out;
}

WarpMipsNets warp_mips_nets(const BezierTriangle& g, const std::array<Point2, 3>& domain) {
  const Rational det_e = domain_det(domain);
  const IntegerMetric m = integer_metric(domain_metric(domain), det_e);
  const IntegerJacobianNets nets = integer_mips_nets(g, m);
  const Rational k(m.k);
  WarpMipsNets out{{nets.q.degree, {}}, {nets.det.degree, {}}, det_e};
  for (const Integer& c : nets.q.net) out.numerator.net.push_back(Rational(c) / (nets.scale * k));
  for (const Integer& c : nets.det.net) out.det_x.net.push_back(Rational(c) / nets.scale);
  return out;
}

std::optional<Rational> warp_mips_at(const BezierTriangle& g, const std::array<Point2, 3>& domain,
                                     const Bary& u) {
  const WarpMipsNets nets = warp_mips_nets(g, domain);
  const Rational d = evaluate(nets.det_x, u);
  if (d.sign() <= 0) return std::nullopt;
  return evaluate(nets.numerator, u) / (nets.det_e * d);
}

// MIPS <= mu  <=>  N <= mu det_e det X; with mu = a / b that is b N <= a det_e D termwise
// (the entries share one positive scale, so it cancels). Only the depth limits the search.
Certainty warp_mips_at_most(const BezierTriangle& g, const std::array<Point2, 3>& domain,
                            const Rational& mu, int depth) {
  const IntegerMetric m = integer_metric(domain_metric(domain), domain_det(domain));
  const Integer a_det_e = numerator_of(mu) * m.det_e;
  const Integer b = denominator_of(mu);
  const SubdivisionLimits limits{depth, std::numeric_limits<std::size_t>::max()};
  return quotient_at_most(integer_mips_nets(g, m), [&](const Integer& q, const Integer& det) {
    return b * q <= a_det_e * det;
  }, limits).answer;
}

namespace {

// The worst piece is refined until its bound is within 2^-12 of the largest exact corner
// value, at the depth limit, or after 16 * depth splits (keeps the statistics cheap); the
// bound (of q / det, divided by det_scale) rounded up to the 2^-40 grid.
std::optional<Rational> quotient_upper(const IntegerJacobianNets& nets, const Rational& det_scale, int depth) {
  const std::size_t splits = 16 * static_cast<std::size_t>(std::max(depth, 1));
  const QuotientEnclosure e = max_quotient_enclosure(
      nets, [](const Rational& lower, const Rational& upper) { return upper <= lower * Rational(4097, 4096); },
      SubdivisionLimits{depth, 1 + 4 * splits});
  if (!e.valid_corners || !e.upper) return std::nullopt;
  const Rational bound = *e.upper / det_scale;
  const long grid = 40;  // round up: short numbers in the statistics
  return ceil_to_dyadic(bound, grid);
}

// Numerator and det E * w D of the rational MIPS relative to the domain (header).
IntegerJacobianNets rational_mips_nets(const RationalJacobianFactors& f, const DomainMetric& m, const Rational& det_e) {
  return rational_metric_quotient_nets(f, m.e2e2, m.e1e2, m.e1e1, det_e);
}

// An exact MIPS above mu (or D <= 0) at a corner of the triangle refutes MIPS <= mu before
// any quotient net is built: where bisection is still needed, a corner usually shows it.
bool corner_refutes_rational_mips(const RationalJacobianFactors& f, const DomainMetric& m, const Rational& det_e,
                                  const Rational& mu) {
  for (int l = 0; l < 3; ++l) {
    const RationalJacobianAt v = rational_jacobian_at_corner(f, l);
    if (v.det.sign() <= 0) return true;
    if (metric_at(v, m.e2e2, m.e1e2, m.e1e1) > mu * det_e * Rational(v.weight * v.det)) return true;
  }
  return false;
}

}  // namespace

std::optional<Rational> warp_mips_upper(const BezierTriangle& g, const std::array<Point2, 3>& domain,
                                        int depth) {
  const IntegerMetric m = integer_metric(domain_metric(domain), domain_det(domain));
  return quotient_upper(integer_mips_nets(g, m), Rational(m.det_e), depth);
}

Certainty rational_warp_mips_at_most(const RationalJacobianFactors& f, const std::array<Point2, 3>& domain,
                                     const Rational& mu, int depth) {
  const DomainMetric m = domain_metric(domain);
  const Rational det_e = domain_det(domain);
  if (corner_refutes_rational_mips(f, m, det_e, mu)) return Certainty::Fails;
  const Integer a = numerator_of(mu), b = denominator_of(mu);
  const SubdivisionLimits limits{depth, std::numeric_limits<std::size_t>::max()};
  return quotient_at_most(rational_mips_nets(f, m, det_e), [&](const Integer& q, const Integer& det) {
    return b * q <= a * det;
  }, limits).answer;
}

Certainty rational_warp_mips_at_most(const RationalBezierTriangle& g, const std::array<Point2, 3>& domain,
                                     const Rational& mu, int depth) {
  return rational_warp_mips_at_most(rational_jacobian_factors(g), domain, mu, depth);
}

std::optional<Rational> rational_warp_mips_upper(const RationalBezierTriangle& g, const std::array<Point2, 3>& domain,
                                                 int depth) {
  return quotient_upper(rational_mips_nets(rational_jacobian_factors(g), domain_metric(domain), domain_det(domain)),
                        Rational(1), depth);
}

}  // namespace certmesh::envelope
