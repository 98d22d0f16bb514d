// bezier/weighted_curve.hpp: polynomial curves by curve_ops.hpp, rational ones by
// rational_curve.hpp (homogeneous de Casteljau), chosen by whether weights are given.
#include "certmesh/bezier/weighted_curve.hpp"

#include "certmesh/bezier/bernstein.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/simplest_rational.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"

#include <algorithm>
#include <optional>

namespace certmesh {

RationalBezierCurve as_rational(const BezierCurve& c, const std::vector<Rational>& weights) {
  if (weights.empty()) return with_unit_weights(c);
  return RationalBezierCurve(c.poles, weights);
}

WeightedCurve as_weighted(const RationalBezierCurve& c) { return {BezierCurve(c.poles), c.weights}; }

Point2 evaluate(const BezierCurve& c, const std::vector<Rational>& weights, const Rational& t) {
  if (weights.empty()) return evaluate(c, t);
  return evaluate(as_rational(c, weights), t);
}

Point2 derivative_at(const BezierCurve& c, const std::vector<Rational>& weights, const Rational& t) {
  if (weights.empty()) return derivative_at(c, t);
  return derivative_at(as_rational(c, weights), t);
}

WeightedCurve restrict_to(const BezierCurve& c, const std::vector<Rational>& weights, const Rational& t0,
                          const Rational& t1) {
  if (weights.empty()) return {restrict_to(c, t0, t1), {}};
  return as_weighted(restrict_to(as_rational(c, weights), t0, t1));
}

std::pair<WeightedCurve, WeightedCurve> split(const BezierCurve& c, const std::vector<Rational>& weights,
                                              const Rational& t) {
  if (weights.empty()) {
    auto halves = split(c, t);
    return {{std::move(halves.first), {}}, {std::move(halves.second), {}}};
  }
  auto halves = split(as_rational(c, weights), t);
  return {as_weighted(halves.first), as_weighted(halves.second)};
}

WeightedCurve elevate(const BezierCurve& c, const std::vector<Rational>& weights, int degree) {
  if (weights.empty()) return {elevate(c, degree), {}};
  return as_weighted(elevate(as_rational(c, weights), degree));
}

WeightedCurve reversed(const BezierCurve& c, const std::vector<Rational>& weights) {
  return {reversed(c), std::vector<Rational>(weights.rbegin(), weights.rend())};
}

WeightedCurve with_end_weights(const RationalBezierCurve& c, const Rational& w_start, const Rational& w_end) {
  require_rational_curve(c, "with_end_weights");
  if (sign_of(w_start) <= 0 || sign_of(w_end) <= 0)
    throw InputError("with_end_weights: end weights " + w_start.str() + ", " + w_end.str() + " must be positive");
  const std::size_t m = c.poles.size() - 1;
  const Rational fa = w_start / c.weights.front(), fb = w_end / c.weights.back();
  // The Bernstein product with the degree-1 f: homogeneous c_k = a_k h_k + b_k h_(k-1) with
  // a_k = (m+1-k) f_0 w_k / (m+1) and b_k = k f_1 w_(k-1) / (m+1) the weights' parts, so
  // the weight is a_k + b_k and the pole p_(k-1) + (a_k / (a_k + b_k)) (p_k - p_(k-1)).
  WeightedCurve out;
  out.curve.poles.reserve(m + 2);
  out.weights.reserve(m + 2);
  out.curve.poles.push_back(c.poles.front());
  out.weights.push_back(w_start);
  const Rational step_a = fa / Rational(static_cast<long>(m + 1)), step_b = fb / Rational(static_cast<long>(m + 1));
  for (std::size_t k = 1; k <= m; ++k) {
    const Rational a = (Rational(static_cast<long>(m + 1 - k)) * step_a) * c.weights[k];
    const Rational b = (Rational(static_cast<long>(k)) * step_b) * c.weights[k - 1];
    out.weights.push_back(a + b);
    const Point2& p0 = c.poles[k - 1];
    const Point2& p1 = c.poles[k];
    out.curve.poles.push_back(p0 + (a / out.weights.back()) * (p1 - p0));
  }
  out.curve.poles.push_back(c.poles.back());
  out.weights.push_back(w_end);
  return out;
}

WeightedCurve with_unit_end_weights(const RationalBezierCurve& c) { return with_end_weights(c, Rational(1), Rational(1)); }

std::optional<RationalBezierCurve> degree_reduced(const RationalBezierCurve& c) {
  const std::vector<HomogeneousPoint> h = homogeneous_poles(c);
  const int m = c.degree();
  if (m < 2) return std::nullopt;
  // elevation h_i = (i/m) r_(i-1) + (1 - i/m) r_i, solved forwards; it holds for i < m by
  // construction, so h_m = r_(m-1) decides
  std::vector<HomogeneousPoint> r{h.front()};
  for (int i = 1; i < m; ++i) {
    const HomogeneousPoint prev = r.back();
    r.push_back(Rational(1, m - i) * (Rational(m) * h[static_cast<std::size_t>(i)] + Rational(-i) * prev));
  }
  const HomogeneousPoint& last = r.back();
  if (last.x != h.back().x || last.y != h.back().y || last.w != h.back().w) return std::nullopt;
  for (const HomogeneousPoint& p : r)
    if (sign_of(p.w) <= 0) return std::nullopt;
  return from_homogeneous(r);
}

Rational weight_at(const std::vector<Rational>& weights, const Rational& t) {
  if (weights.empty()) return Rational(1);
  return bernstein_evaluate(weights, t);
}

Rational near_unit_factor(const Rational& w, int m) {
  static const Rational tolerance = power_of_two(-8);
  if (w >= 1 - tolerance && w <= 1 + tolerance) return Rational(1);
  // w = 2^(m e) v with v in [2^-m, 2^m], so that the root brackets below are relative
  const long e = (static_cast<long>(bit_length(numerator_of(w))) - static_cast<long>(bit_length(denominator_of(w)))) / m;
  const Rational v = w * power_of_two(-m * e);
  // q^m v in [1 - tol, 1 + tol]: an inner bracket of the two m-th roots
  const Rational lo = root_bounds((1 - tolerance) / v, m, 16).upper, hi = root_bounds((1 + tolerance) / v, m, 16).lower;
  return simplest_rational_in(lo, hi) * power_of_two(-e);
}

Rational near_unit_weight(const Rational& w, int m) {
  const Rational q = near_unit_factor(w, m);
  Rational out = w;
  for (int i = 0; i < m; ++i) out *= q;
  return out;
}

namespace {

// q_h of the header: one per curve, so taken once for both ends of a piece.
Rational middle_point_factor(const std::vector<Rational>& weights) {
  return near_unit_factor(weight_at(weights, Rational(1, 2)), static_cast<int>(weights.size()) - 1);
}

Rational point_weight_factor(const std::vector<Rational>& weights, const Rational& qh, const Rational& t) {
  if (t.sign() == 0 || t == 1) return Rational(1);
  const int m = static_cast<int>(weights.size()) - 1;
  const Rational u = 1 - t;
  const Rational s = u * u + 2 * t * u * (2 * qh - 1) + t * t;
  Rational v = weight_at(weights, t);
  for (int i = 0; i < m; ++i) v *= s;
  static const Rational loose(1, 16);
  if (v >= 1 - loose && v <= 1 + loose) return s;
  return s * near_unit_factor(v, m);
}

}  // namespace

Rational point_weight_factor(const std::vector<Rational>& weights, const Rational& t) {
  return point_weight_factor(weights, middle_point_factor(weights), t);
}

Rational point_weight_ratio(const std::vector<Rational>& weights, const Rational& t0, const Rational& t1) {
  const Rational qh = middle_point_factor(weights);
  return point_weight_factor(weights, qh, t1) / point_weight_factor(weights, qh, t0);
}

WeightedCurve piece_with_point_weights(const RationalBezierCurve& c, const Rational& t0, const Rational& t1) {
  const Rational qh = middle_point_factor(c.weights);
  const Rational q0 = point_weight_factor(c.weights, qh, t0), q1 = point_weight_factor(c.weights, qh, t1);
  RationalBezierCurve r = reweighted(restrict_to(c, t0, t1), q1 / q0);
  Rational scale(1);
  for (int i = 0; i < c.degree(); ++i) scale *= q0;
  for (Rational& w : r.weights) w *= scale;
  return as_weighted(r);
}

WeightedCurve normalised_piece(const RationalBezierCurve& c, const Rational& t0, const Rational& t1, PieceWeights mode) {
  if (mode == PieceWeights::UnitEnds) return with_unit_end_weights(restrict_to(c, t0, t1));
  return piece_with_point_weights(c, t0, t1);
}

BezierCurve seen_from(const BezierCurve& c, const std::vector<Rational>& weights, const Point2& p) {
  if (weights.empty()) return c;
  std::vector<Point2> poles;
  poles.reserve(c.poles.size());
  for (std::size_t i = 0; i < c.poles.size(); ++i) poles.push_back(p + weights[i] * (c.poles[i] - p));
  return BezierCurve(std::move(poles));
}

namespace {

Rational absolute(const Rational& r) { return r.sign() < 0 ? -r : r; }

void add_piece_bounds(const RationalBezierCurve& piece, XdyBounds& b) {
  const Point2& a = piece.poles.front();
  const Point2& e = piece.poles.back();
  const Rational chord = (a.x + e.x) * (e.y - a.y) / 2;
  Rational lo_x = a.x, hi_x = a.x, variation = absolute(e.y - a.y);
  for (std::size_t i = 0; i < piece.poles.size(); ++i) {
    lo_x = std::min(lo_x, piece.poles[i].x);
    hi_x = std::max(hi_x, piece.poles[i].x);
    if (i > 0) variation += absolute(piece.poles[i].y - piece.poles[i - 1].y);
  }
  const Rational slack = (hi_x - lo_x) * variation / 2;
  b.lo += chord - slack;
  b.hi += chord + slack;
}

}  // namespace

XdyBounds x_dy_bounds(const BezierCurve& c, const std::vector<Rational>& weights, int halvings) {
  if (weights.empty()) {
    const Rational v = x_dy_integral(c);
    return {v, v};
  }
  // 2^halvings pieces by halving every piece of the level before: one split per new piece
  std::vector<RationalBezierCurve> pieces{as_rational(c, weights)};
  const Rational half(1, 2);
  for (int level = 0; level < halvings; ++level) {
    std::vector<RationalBezierCurve> next;
    next.reserve(2 * pieces.size());
    for (const RationalBezierCurve& p : pieces) {
      auto [left, right] = split(p, half);
      next.push_back(std::move(left));
      next.push_back(std::move(right));
    }
    pieces = std::move(next);
  }
  XdyBounds b{Rational(0), Rational(0)};
  for (const RationalBezierCurve& p : pieces) add_piece_bounds(p, b);
  return b;
}

}  // namespace certmesh
