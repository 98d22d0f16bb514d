// bezier/rational_curve.hpp: everything in homogeneous coordinates, projected at the end.
#include "certmesh/bezier/rational_curve.hpp"

#include <algorithm>

#include "certmesh/bezier/bernstein.hpp"
#include "certmesh/bezier/curve_ops.hpp"

#include <string>

namespace certmesh {

void require_rational_curve(const RationalBezierCurve& c, const std::string& what) {
  if (c.poles.size() < 2)
    throw InputError(what + ": a rational Bézier curve needs at least 2 poles, got " + std::to_string(c.poles.size()));
  if (c.weights.size() != c.poles.size())
    throw InputError(what + ": " + std::to_string(c.poles.size()) + " poles but " + std::to_string(c.weights.size()) +
                     " weights (one weight per pole)");
  for (std::size_t i = 0; i < c.weights.size(); ++i)
    if (sign_of(c.weights[i]) <= 0)
      throw InputError(what + ": weight " + std::to_string(i) + " is " + c.weights[i].str() +
                       " (weights must be positive)");
}

std::vector<HomogeneousPoint> homogeneous_poles(const RationalBezierCurve& c) {
  require_rational_curve(c, "homogeneous_poles");
  std::vector<HomogeneousPoint> h;
  h.reserve(c.poles.size());
  for (std::size_t i = 0; i < c.poles.size(); ++i) h.push_back(HomogeneousPoint::of(c.poles[i], c.weights[i]));
  return h;
}

RationalBezierCurve from_homogeneous(const std::vector<HomogeneousPoint>& h) {
  RationalBezierCurve c;
  c.poles.reserve(h.size());
  c.weights.reserve(h.size());
  for (const HomogeneousPoint& p : h) {
    if (sign_of(p.w) <= 0)
      throw InputError("from_homogeneous: a homogeneous control point has weight " + p.w.str() + " (must be positive)");
    c.poles.push_back(p.projected());
    c.weights.push_back(p.w);
  }
  require_rational_curve(c, "from_homogeneous");
  return c;
}

Point2 evaluate(const RationalBezierCurve& c, const Rational& t) {
  const HomogeneousPoint h = bernstein_evaluate(homogeneous_poles(c), t);
  if (sign_of(h.w) == 0)
    throw InputError("evaluate (rational Bézier curve): the weight polynomial vanishes at t = " + t.str());
  return h.projected();
}

std::pair<RationalBezierCurve, RationalBezierCurve> split(const RationalBezierCurve& c, const Rational& t) {
  if (sign_of(t) <= 0 || t >= 1) throw InputError("split (rational Bézier curve): needs 0 < t < 1, got " + t.str());
  auto halves = bernstein_split(homogeneous_poles(c), t);
  return {from_homogeneous(halves.first), from_homogeneous(halves.second)};
}

RationalBezierCurve elevate(const RationalBezierCurve& c, int n) {
  return from_homogeneous(bernstein_elevate_to(homogeneous_poles(c), n));
}

RationalBezierCurve reweighted(const RationalBezierCurve& c, const Rational& rho) {
  require_rational_curve(c, "reweighted");
  if (sign_of(rho) <= 0) throw InputError("reweighted: the Möbius factor must be positive, got " + rho.str());
  RationalBezierCurve r = c;
  Rational power(1);
  for (Rational& w : r.weights) {
    w *= power;
    power *= rho;
  }
  return r;
}

Rational moebius_parameter(const Rational& rho, const Rational& s) {
  if (rho == 1) return s;
  return rho * s / ((1 - s) + rho * s);
}

RationalBezierCurve restrict_to(const RationalBezierCurve& c, const Rational& t0, const Rational& t1) {
  require_rational_curve(c, "restrict_to");
  if (t0 == t1 || t0 < 0 || t0 > 1 || t1 < 0 || t1 > 1)
    throw InputError("restrict_to: parameters " + t0.str() + ", " + t1.str() + " are not distinct values in [0, 1]");
  const Rational lo = t0 < t1 ? t0 : t1, hi = t0 < t1 ? t1 : t0;
  RationalBezierCurve r = hi < 1 ? split(c, hi).first : c;  // now over [0, hi] as [0, 1]
  if (lo > 0) r = split(r, lo / hi).second;
  if (t0 > t1) {
    std::reverse(r.poles.begin(), r.poles.end());
    std::reverse(r.weights.begin(), r.weights.end());
  }
  return r;
}

bool same_rational_curve(const RationalBezierCurve& a, const RationalBezierCurve& b) {
  require_rational_curve(a, "same_rational_curve");
  require_rational_curve(b, "same_rational_curve");
  if (a.poles.front() != b.poles.front() || a.poles.back() != b.poles.back()) return false;
  // rho from the start: b'(0) = rho a'(0), with c'(0) = n (w1 / w0) (p1 - p0)
  const Point2 da = (Rational(a.degree()) * a.weights[1] / a.weights[0]) * (a.poles[1] - a.poles[0]);
  const Point2 db = (Rational(b.degree()) * b.weights[1] / b.weights[0]) * (b.poles[1] - b.poles[0]);
  if (cross(da, db) != 0 || (da.x == 0 && da.y == 0) || (db.x == 0 && db.y == 0)) return false;
  const Rational rho = da.x != 0 ? db.x / da.x : db.y / da.y;
  if (rho.sign() <= 0) return false;
  // a reparametrised: homogeneous control points rho^i h_i (header)
  std::vector<HomogeneousPoint> ha = homogeneous_poles(a);
  Rational power = 1;
  for (HomogeneousPoint& h : ha) h = power * h, power *= rho;
  const std::vector<HomogeneousPoint> hb = homogeneous_poles(b);
  // the minors X_b w_a - X_a w_b, Y_b w_a - Y_a w_b have degree <= deg a + deg b: zero at
  // that many + 1 parameters means zero everywhere
  const int samples = a.degree() + b.degree();
  for (int k = 0; k <= samples; ++k) {
    const Rational t(k, samples);
    const HomogeneousPoint pa = bernstein_evaluate(ha, t), pb = bernstein_evaluate(hb, t);
    if (pb.x * pa.w != pa.x * pb.w || pb.y * pa.w != pa.y * pb.w) return false;
  }
  return true;
}

std::vector<Point2> derivative_numerator(const RationalBezierCurve& c) {
  require_rational_curve(c, "derivative_numerator");
  const int n = c.degree();
  const int m = n - 1;  // degree of the partial-derivative nets
  std::vector<Point2> out(static_cast<std::size_t>(2 * m) + 1, Point2(Rational(0), Rational(0)));
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= m; ++j) {
      const std::size_t ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j) + 1;
      const Rational weight(binomial(m, i) * binomial(m, j));
      out[static_cast<std::size_t>(i + j)] += (weight * c.weights[ui] * c.weights[uj]) * (c.poles[uj] - c.poles[ui]);
    }
  for (int k = 0; k <= 2 * m; ++k) out[static_cast<std::size_t>(k)] *= Rational(Integer(n), binomial(2 * m, k));
  return out;
}

Point2 derivative_at(const RationalBezierCurve& c, const Rational& t) {
  const Rational w = bernstein_evaluate(c.weights, t);
  if (sign_of(w) == 0)
    throw InputError("derivative_at (rational Bézier curve): the weight polynomial vanishes at t = " + t.str());
  return bernstein_evaluate(derivative_numerator(c), t) / (w * w);
}

RegularityResult regularity(const RationalBezierCurve& c, int max_depth) {
  return nonvanishing(derivative_numerator(c), max_depth);
}

void require_regular(const RationalBezierCurve& c, const std::string& what, ErrorSite site, int max_depth) {
  const RegularityResult reg = regularity(c, max_depth);
  if (reg.status == Certainty::Holds) return;
  throw_not_regular(reg, evaluate(c, reg.t0), what, std::move(site));
}

RationalBezierCurve with_unit_weights(const BezierCurve& c) {
  return RationalBezierCurve(c.poles, std::vector<Rational>(c.poles.size(), Rational(1)));
}

}  // namespace certmesh
