// certmesh/bezier/rational_curve.hpp — planar rational Bézier curves of any degree, exact:
// conics (circles, ellipses and their arcs) and everything else with rational weights.
//
//   c(t) = sum_i w_i p_i B^n_i(t) / sum_i w_i B^n_i(t),   t in [0, 1], c(0) = p_0, c(1) = p_n,
//
// stored as poles p_0..p_n plus weights w_0..w_n, every weight > 0 (the input form of curve
// JSON "RationalBezier"; `require_rational_curve` checks it). Every operation works on the
// homogeneous control points (w_i p_i, w_i) of bezier/homogeneous.hpp, a polynomial curve one
// dimension up, and projects back; inside [0, 1] all weights stay positive, so the curve lies
// in the convex hull of its poles (a convex combination with weights w_i B_i / sum w_j B_j).
//
// Derivative (quotient rule, X = sum w_i p_i B_i, w = sum w_i B_i):
//     c'(t) = (X' w - X w') / w^2.
// The numerator N = X' w - X w' has degree 2n - 2, not 2n - 1: in homogeneous form
// (X, w) = (1/n) ((1-t) A + t B) by Euler's identity, with A, B the degree-(n-1) nets of the
// partial derivatives in the barycentrics (1-t, t), A_j = n h_j, B_j = n h_(j+1), h_j the
// homogeneous control points; (X', w') = B - A, so each 2x2 minor [(X, w), (X', w')] is
// (1/n) [A, B] and
//     N_k = n / C(2n-2, k) sum_{i+j=k} C(n-1, i) C(n-1, j) w_i w_(j+1) (p_(j+1) - p_i),
// k = 0..2n-2 (Floater 1992; Farin Ch. 13). n = 1: N_0 = w_0 w_1 (p_1 - p_0).
//
// Möbius reparameterisation: the weights w_i rho^i (rho > 0) give the same point set with the
// same end points (`reweighted`); the new curve at s is the old one at
//     t = rho s / ((1 - s) + rho s),
// and the conic invariant w_1^2 / (w_0 w_2) of a quadratic is unchanged by it.
//
// Paper Sec. 3.1 assumes polynomial curves; rational ones are this project's extension
// (README "Rational curves").
#pragma once

#include "certmesh/bezier/curve_regularity.hpp"
#include "certmesh/bezier/homogeneous.hpp"

#include <utility>
#include <vector>

namespace certmesh {

struct RationalBezierCurve {
  std::vector<Point2> poles;      // p_0 .. p_n, at least 2
  std::vector<Rational> weights;  // w_0 .. w_n, one per pole, each > 0

  RationalBezierCurve() = default;
  RationalBezierCurve(std::vector<Point2> p, std::vector<Rational> w) : poles(std::move(p)), weights(std::move(w)) {}

  int degree() const { return static_cast<int>(poles.size()) - 1; }
  friend bool operator==(const RationalBezierCurve& a, const RationalBezierCurve& b) {
    return a.poles == b.poles && a.weights == b.weights;
  }
};

// InputError naming `what` unless c has >= 2 poles, one weight per pole and every weight > 0.
void require_rational_curve(const RationalBezierCurve& c, const std::string& what);

// The homogeneous control points (w_i p_i, w_i), and back (every w must be > 0).
std::vector<HomogeneousPoint> homogeneous_poles(const RationalBezierCurve& c);
RationalBezierCurve from_homogeneous(const std::vector<HomogeneousPoint>& h);

// The weight polynomial w(t) = sum w_i B_i(t) in Bernstein form (its coefficients are the weights).
inline const std::vector<Rational>& weight_polynomial(const RationalBezierCurve& c) { return c.weights; }

// c(t) exactly, any rational t where w(t) != 0 (InputError otherwise); t in [0, 1] always works.
Point2 evaluate(const RationalBezierCurve& c, const Rational& t);

// The pieces over [0, t] and [t, 1], each over [0, 1] (homogeneous de Casteljau); 0 < t < 1.
std::pair<RationalBezierCurve, RationalBezierCurve> split(const RationalBezierCurve& c, const Rational& t);

// The same curve with degree n >= c.degree() (homogeneous elevation; InputError otherwise).
RationalBezierCurve elevate(const RationalBezierCurve& c, int n);

// The same point set, parameter changed by the Möbius map of weights w_i rho^i; rho > 0.
RationalBezierCurve reweighted(const RationalBezierCurve& c, const Rational& rho);
// That map: the parameter rho s / ((1 - s) + rho s) of c where reweighted(c, rho) is at s.
Rational moebius_parameter(const Rational& rho, const Rational& s);

// N = X' w - X w' in Bernstein form of degree 2n - 2 (formula above); needs degree >= 1.
std::vector<Point2> derivative_numerator(const RationalBezierCurve& c);

// c'(t) = N(t) / w(t)^2 exactly; needs degree >= 1 and w(t) != 0.
Point2 derivative_at(const RationalBezierCurve& c, const Rational& t);

// Regular: N(t) != 0 on [0, 1] (w > 0 there), decided as in curve_regularity.hpp; a
// constant curve (all poles equal) Fails at t = 0.
RegularityResult regularity(const RationalBezierCurve& c, int max_depth = 16);

// InputError unless c is regular, in the words of curve_regularity.hpp's require_regular.
void require_regular(const RationalBezierCurve& c, const std::string& what, ErrorSite site = {}, int max_depth = 20);

// The piece from c(t0) to c(t1) over [0, 1] (homogeneous de Casteljau); t0, t1 in [0, 1],
// t0 != t1 (t0 > t1: the reversed piece, poles and weights in reverse order).
RationalBezierCurve restrict_to(const RationalBezierCurve& c, const Rational& t0, const Rational& t1);

// Whether a and b are one curve up to the freedom of its rational representation: b(t) =
// a(phi(t)) for the Möbius map phi(t) = rho t / ((1 - t) + rho t) of some rho > 0, any
// degrees (an elevated or a reparametrised net, a common scale of the homogeneous points).
// Exact and root-free: the end points must agree, rho is forced by b'(0) = rho a'(0) (first
// control legs, nonzero for both), and a's net with homogeneous points rho^i h_i must be
// parallel to b's at every t: the two 2x2 minors with w are polynomials of degree <= deg a +
// deg b, checked zero at that many + 1 parameters. This compares standard forms without the
// n-th root that normalising w_n = w_0 would need; it also holds for a straight segment
// with different end weights against its linear parametrisation (rho = the weight ratio).
bool same_rational_curve(const RationalBezierCurve& a, const RationalBezierCurve& b);

// A polynomial curve as the rational curve with all weights 1.
RationalBezierCurve with_unit_weights(const BezierCurve& c);

}  // namespace certmesh
