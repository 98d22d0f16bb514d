// certmesh/bezier/weighted_curve.hpp — a curve stored as BezierCurve poles plus a parallel
// weight list, the form the pipeline's network curves and envelope pieces carry (README
// "Rational curves"): empty weights are the polynomial curve (the fast path: the polynomial
// operations of curve_ops.hpp, unchanged), otherwise one weight > 0 per pole and the curve
// is the rational one of rational_curve.hpp.
//
// Only the operations whose result depends on the weights dispatch here: points and
// derivatives at t, restriction, splitting, elevation, and the tests below. Everything that
// needs only the convex hull of the poles, the cone of the control legs p_(i+1) - p_i or
// the end tangents p_1 - p_0 and p_n - p_(n-1) uses the poles alone, for either kind:
// positive weights keep the curve in the hull of its poles (a convex combination with
// weights w_i B_i / sum w_j B_j) and its tangents in the cone of the legs (the derivative
// numerator of rational_curve.hpp is a positive combination of them).
//
// Piece normalisation (`with_unit_end_weights`): a piece with homogeneous net h of degree m
// and end weights a = w_0, b = w_m times the positive linear polynomial
//     f(t) = (1 - t) / a + t / b          (Bernstein coefficients 1/a, 1/b)
// is a net of degree m + 1 with the same projected curve at the same parameter (X f / (w f)
// = X / w), end weights exactly 1 and every weight > 0 (a product of positive Bernstein
// coefficients). It does not depend on a common scale of h (f scales inversely), and it
// commutes with reversal, so two envelopes made from the same piece get the same net.
//
// When the curve is already of the mesh order (a rational quadratic at order 2) there is no
// degree to spare, and the end weights of a piece of degree m can change only by a common
// scale and a Möbius factor (w_i lambda rho^i): their ratio is fixed up to a rational m-th
// power. The piece then keeps its degree, and each point of the curve gets a weight near 1
// instead (`piece_with_point_weights`): at parameter t, W(t) = w(t) q(t)^m. The curve's ends
// already carry their joints' weights (domain/network.hpp), so q(0) = q(1) = 1; inside,
//     q(t) = s(t) c(t),   s = the quadratic (1, 2 q_h - 1, 1) in Bernstein form,
// q_h = near_unit_factor(w(1/2)) (the simplest rational with w q_h^m within 2^-8 of 1), and
// c(t) = 1 while w s^m lies within 1/16 of 1, else near_unit_factor(w s^m). For a circle c
// is 1 everywhere: q is then one smooth polynomial, so a piece [t0, t1] (Möbius factor
// q(t1) / q(t0)) tends to its plain restriction as it shrinks, and bisection converges for
// any mu the curve allows (a factor jumping from point to point gives small pieces a fixed
// speed ratio that no bisection removes). s stays > 0 (its minimum is q_h at t = 1/2), W
// depends on the weights and t alone and is the same read from either end, so the pieces,
// envelopes and corner triangles meeting at a point all give it one weight (the mesh
// point's, model/mesh.hpp). lambda = q(t0)^m and rho = q(t1) / q(t0) give a piece those ends.
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/bezier/rational_curve.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace certmesh {

struct WeightedCurve {
  BezierCurve curve;
  std::vector<Rational> weights;  // empty: polynomial

  bool is_rational() const { return !weights.empty(); }
};

// The rational curve of poles and weights (all 1 when weights is empty).
RationalBezierCurve as_rational(const BezierCurve& c, const std::vector<Rational>& weights);
// Back to the stored form, weights kept (even when all equal).
WeightedCurve as_weighted(const RationalBezierCurve& c);

Point2 evaluate(const BezierCurve& c, const std::vector<Rational>& weights, const Rational& t);
Point2 derivative_at(const BezierCurve& c, const std::vector<Rational>& weights, const Rational& t);
// The piece from c(t0) to c(t1) over [0, 1] (t0 > t1: reversed), as curve_ops.hpp restrict_to.
WeightedCurve restrict_to(const BezierCurve& c, const std::vector<Rational>& weights, const Rational& t0,
                          const Rational& t1);
std::pair<WeightedCurve, WeightedCurve> split(const BezierCurve& c, const std::vector<Rational>& weights,
                                              const Rational& t);
WeightedCurve elevate(const BezierCurve& c, const std::vector<Rational>& weights, int degree);
WeightedCurve reversed(const BezierCurve& c, const std::vector<Rational>& weights);

// The normalised net of the header (degree + 1, end weights 1); c must be rational.
WeightedCurve with_unit_end_weights(const RationalBezierCurve& c);
// The same product with end weights w_start, w_end > 0 (f = (1 - t) w_start / w_0 + t w_end / w_m).
WeightedCurve with_end_weights(const RationalBezierCurve& c, const Rational& w_start, const Rational& w_end);
// The curve of degree - 1 whose elevation is c (homogeneous net, weights > 0), if there is one.
std::optional<RationalBezierCurve> degree_reduced(const RationalBezierCurve& c);

// The weight function sum w_i B_i(t) at t (1 for empty weights).
Rational weight_at(const std::vector<Rational>& weights, const Rational& t);

// The simplest rational q with w q^m within 2^-8 of 1 (1 when w already is), and w q^m;
// for w > 0 and degree m >= 1.
Rational near_unit_factor(const Rational& w, int m);
Rational near_unit_weight(const Rational& w, int m);
// q(t) of the header for the curve of these weights (degree weights.size() - 1), and
// q(t1) / q(t0): the Möbius factor of the piece from t0 to t1.
Rational point_weight_factor(const std::vector<Rational>& weights, const Rational& t);
Rational point_weight_ratio(const std::vector<Rational>& weights, const Rational& t0, const Rational& t1);
// c over [t0, t1] (t0 > t1: reversed), same degree, end weights W(t0) and W(t1).
WeightedCurve piece_with_point_weights(const RationalBezierCurve& c, const Rational& t0, const Rational& t1);

// How the network's rational curves become envelope pieces (domain/network.hpp): one degree
// up with end weights 1 when the mesh order exceeds their degree, else the same degree with
// the point weights of the header.
enum class PieceWeights { UnitEnds, NearUnitEnds };
// c over [t0, t1] normalised by `mode`.
WeightedCurve normalised_piece(const RationalBezierCurve& c, const Rational& t0, const Rational& t1, PieceWeights mode);

// The polynomial curve p + w(t) (c(t) - p), poles p + w_i (p_i - p): it passes through p
// exactly where c does, and at every t it lies on the ray from p through c(t) at w(t) > 0
// times the distance, so ray crossings from p and incidences with p (bezier/curve_ray.hpp)
// of c are those of this curve. Polynomial c: c itself.
BezierCurve seen_from(const BezierCurve& c, const std::vector<Rational>& weights, const Point2& p);

// Bounds of the integral of x dy along c (curve_shape.hpp x_dy_integral): exact (lo == hi)
// for a polynomial curve; for a rational one (the integral of a circular arc is not
// rational) c is cut into 2^halvings pieces at dyadic parameters, each contributing its
// chord's exact integral plus or minus (W / 2) (V + |y_m - y_0|): W the width in x of the
// piece's poles, V the total variation of y along its control polygon. Why: along the
// closed path L = piece, then its chord back, the integral of x dy equals that of
// (x - x_mid) dy, |x - x_mid| <= W / 2 on L (L lies in the poles' hull), and the variation
// of y along the piece is at most V (positive weights: variation diminishing).
struct XdyBounds {
  Rational lo, hi;
};
XdyBounds x_dy_bounds(const BezierCurve& c, const std::vector<Rational>& weights, int halvings);

}  // namespace certmesh
