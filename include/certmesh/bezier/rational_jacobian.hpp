// certmesh/bezier/rational_jacobian.hpp — det J, Q and the quality quotients of a rational
// Bézier triangle F = X / w (rational_triangle.hpp) as Bernstein polynomials, exact.
//
// Reference map and measures as in bezier/jacobian.hpp (derivatives on the unit right
// triangle R, MIPS relative to the equilateral triangle). With P = (X, Y, w) the homogeneous
// map (degree n) and F_u = (X_u w - X w_u) / w^2:
//
//   det J = det[[X, Y, w], [X_u, Y_u, w_u], [X_v, Y_v, w_v]] / w^3 = D / w^3.
//
// Degree of D. Before cancellation the rows have degrees n, n-1, n-1: 3n - 2. Euler's
// identity for the homogeneous form in the barycentrics (u0, u1, u2) gives
// n P = u0 P_0 + u1 P_1 + u2 P_2 with P_l = dP/du_l (degree n-1, coefficients
// n p_(ijk + e_l)); with P_u = P_0 - P_2, P_v = P_1 - P_2 and u0 + u1 + u2 = 1 the first row
// becomes (1/n) (P_2 + u0 P_u + u1 P_v), the last two terms are combinations of the other
// rows, so
//
//   D = (1/n) det[P_0, P_1, P_2] = n^2 det[H_0, H_1, H_2],  H_l(ijk) = h_(ijk + e_l),
//
// a triple product of three degree-(n-1) nets: degree 3n - 3 (n = 1: the constant
// det[h_0, h_1, h_2], a projective map). Polynomial maps (w = 1) give D = cross(x_u, x_v).
//
//   Q_F = |F_u|^2 - F_u . F_v + |F_v|^2 = Qn / w^4,  N_u = X_u w - X w_u (degree 2n - 1),
//   Qn = |N_u|^2 - N_u . N_v + |N_v|^2 (degree 4n - 2), and
//   MIPS = (2/sqrt3) Q_F / det J = (2/sqrt3) Qn / (w D)     (w D: degree 4n - 3),
//   scaled Jacobian = min (D / w^3) / max (D / w^3).
//
// A quotient a / b of Bernstein polynomials of one degree with every b_g > 0 is a convex
// combination of the a_g / b_g (weights b_g B_g / b), so the termwise tests and sub-net
// bounds of quality/ certify quotients exactly as they certify polynomials; the lower-degree
// side is elevated to the common degree first (`integer_quotient_nets`).
#pragma once

#include "certmesh/bezier/jacobian.hpp"
#include "certmesh/bezier/rational_triangle.hpp"

#include <array>

namespace certmesh {

struct RationalJacobianPolynomials {
  BernsteinTriangle<Rational> det;          // D, degree 3n - 3: det J = D / w^3
  BernsteinTriangle<Rational> weight_cube;  // w^3, degree 3n
  BernsteinTriangle<Rational> q;            // Qn, degree 4n - 2: Q_F = Qn / w^4
  BernsteinTriangle<Rational> weight_det;   // w D, degree 4n - 3
};

// InputError for degree < 1 or a bad triangle (require_rational_triangle). Without
// `with_mips`, q and weight_det are left empty (validity and the scaled Jacobian need D and
// w^3 only; Qn, of the highest degree, is most of the cost).
RationalJacobianPolynomials rational_jacobian_polynomials(const RationalBezierTriangle& t, bool with_mips = true);

// The quotients as the integer nets quality/ reads, built on integers from the homogeneous
// net to the end: net for net and scale for scale those integer_polynomial_net /
// integer_quotient_nets make of rational_jacobian_polynomials(with_integer_homogeneous_net(t)),
// without a Rational net in between.
struct RationalQuotientNets {
  IntegerJacobianNets det;            // D alone
  IntegerJacobianNets mips;           // q = Qn, det = w D (empty without `with_mips`)
  IntegerJacobianNets det_over_cube;  // q = D, det = w^3
  IntegerJacobianNets cube_over_det;  // q = w^3, det = D
};

// What every quotient of one triangle is built from, computed once (one warp check's
// scaled Jacobian and MIPS tests share it): the integer homogeneous net of
// rational_triangle.hpp (t's net times its scale; the quotients have homogeneous degree 0:
// same answers, short integers), and D and w in the scaled Bernstein form c_g = C(d; g) b_g
// (bezier/triangle_product.hpp).
struct RationalJacobianFactors {
  HomogeneousIntegers homogeneous;           // integer_homogeneous_net(t).components
  BernsteinTriangle<Integer> det_scaled;     // degree 3n - 3
  BernsteinTriangle<Integer> weight_scaled;  // degree n
};
// InputError as rational_jacobian_polynomials.
RationalJacobianFactors rational_jacobian_factors(const RationalBezierTriangle& t);

RationalQuotientNets rational_quotient_nets(const RationalJacobianFactors& f, bool with_mips = true);

// The least and largest Bernstein coefficient of D and of w (of the factors' homogeneous
// net): by the convex hull property each function lies within its range on the whole
// triangle, so cheap sufficient tests can be tried before any quotient net is built
// (quality/rational_certificate.hpp's scaled Jacobian).
struct CoefficientRange {
  Rational low, high;
};
struct RationalFactorRanges {
  CoefficientRange det, weight;
};
RationalFactorRanges rational_factor_ranges(const RationalJacobianFactors& f);

// Exact values at corner l (0, 1, 2) of the triangle, read off the entries next to it: w,
// D = det[[X, Y, w], [X_u, Y_u, w_u], [X_v, Y_v, w_v]], N_u and N_v (x, y) of the factors'
// homogeneous net, so D / w^3 and Qn / (w D) there are exact (a refutation costs no net).
struct RationalJacobianAt {
  Integer weight, det;
  std::array<Integer, 2> normal_u, normal_v;
};
RationalJacobianAt rational_jacobian_at_corner(const RationalJacobianFactors& f, int l);
// a |N_u|^2 - 2 b N_u . N_v + c |N_v|^2 there: the numerator that
// rational_metric_quotient_nets(f, a, b, c, 1) divides by w D.
Rational metric_at(const RationalJacobianAt& v, const Rational& a, const Rational& b, const Rational& c);

// D alone (validity).
IntegerJacobianNets rational_det_net(const RationalJacobianFactors& f);

// D over w^3 alone (the scaled Jacobian's quotient), as in rational_quotient_nets.
IntegerJacobianNets rational_det_over_cube_nets(const RationalJacobianFactors& f);

// a |N_u|^2 - 2 b N_u . N_v + c |N_v|^2 (degree 4n - 2) over det_factor * w D (4n - 3): Qn
// for the metric (1, 1/2, 1) and factor 1; the MIPS numerator relative to a domain triangle
// with Gram entries |e1|^2, e1.e2, |e2|^2 for (|e2|^2, e1.e2, |e1|^2) and factor det E
// (envelope/warp_quality.hpp: MIPS = that / (det E w D), the polynomial formula with x_u,
// x_v replaced by N_u / w^2, N_v / w^2).
IntegerJacobianNets rational_metric_quotient_nets(const RationalJacobianFactors& f, const Rational& a,
                                                  const Rational& b, const Rational& c, const Rational& det_factor);

// The quotient numerator / denominator as IntegerJacobianNets (numerator in the q slot,
// denominator in the det slot), the lower degree elevated to the higher, one common scale:
// the form quality/'s quotient tests and enclosures take.
IntegerJacobianNets integer_quotient_nets(const BernsteinTriangle<Rational>& numerator,
                                          const BernsteinTriangle<Rational>& denominator);

// A Rational net as an Integer net with a positive scale (exact value = entry / scale).
IntegerJacobianNets integer_polynomial_net(const BernsteinTriangle<Rational>& det);

}  // namespace certmesh
