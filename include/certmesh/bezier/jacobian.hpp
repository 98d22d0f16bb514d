// certmesh/bezier/jacobian.hpp — Bernstein coefficients of det J and of the Jacobian norm
// form Q of a Bézier triangle map (degree n >= 1; both polynomials have degree 2(n-1)).
//
// Reference map. Derivatives are taken on the unit right triangle R with
//     v0 = (1, 0),  v1 = (0, 1),  v2 = (0, 0),    u = u0, v = u1, u2 = 1 - u - v,
// (counter-clockwise, like the net's corners), exactly the derivatives of paper Appendix D:
//     x_u = n sum (p_(i+1)jk - p_ij(k+1)) B^(n-1)_ijk,  x_v = n sum (p_i(j+1)k - p_ij(k+1)) B^(n-1)_ijk.
// det J = cross(x_u, x_v) > 0 where the map keeps the counter-clockwise orientation.
//
// Why Q. Quality is measured against the equilateral triangle E (DESIGN.md): the affine
// map A from E = ((1,0), (1/2, sqrt3/2), (0,0)) onto R has det A = 2/sqrt3 and turns
// ||J||_F^2 into (4/3) Q with
//     Q = |x_u|^2 - x_u . x_v + |x_v|^2,
// hence MIPS = ||J A||^2 / det(J A) = (2/sqrt3) Q / det J; the scaled Jacobian
// min det / max det does not depend on the reference. sqrt3 never appears: quality/ tests
// MIPS <= mu as 4 Q^2 <= 3 mu^2 det^2. For a linear triangle, 2 Q is the sum S of the
// squared edge lengths and det J the doubled area D (geom/mips.hpp: S / (sqrt3 D)).
//
// The products of the two degree-(n-1) derivative nets use bezier/triangle_product.hpp.
// Paper Sec. 5.2.1, Appendix D.
#pragma once

#include "certmesh/bezier/triangle_product.hpp"

namespace certmesh {

// The derivative nets x_u and x_v (degree n-1, factor n included); InputError for n < 1.
BezierTriangle derivative_u(const BezierTriangle& p);
BezierTriangle derivative_v(const BezierTriangle& p);

struct JacobianPolynomials {
  BernsteinTriangle<Rational> det;  // det J, degree 2(n-1)
  BernsteinTriangle<Rational> q;    // Q,     degree 2(n-1)
};

JacobianPolynomials jacobian_polynomials(const BezierTriangle& p);

// The same two polynomials as Integer nets with one common positive scale: the exact
// coefficient is entry / scale. This is the form quality/ subdivides (integer additions
// and shifts only, DESIGN.md "Bit growth"/"Cost").
struct IntegerJacobianNets {
  BernsteinTriangle<Integer> det;
  BernsteinTriangle<Integer> q;
  Rational scale;  // > 0
};

// Without `with_q` the q net is left empty (validity and the scaled Jacobian read det only).
IntegerJacobianNets integer_jacobian_nets(const BezierTriangle& p, bool with_q = true);

// The exact signed area of the map's image, the integral of det J over R: every Bernstein
// basis polynomial of one degree integrates to the same value, so it is the mean of the
// det J coefficients times area(R) = 1/2. Positive for a valid counter-clockwise element.
Rational signed_area(const BezierTriangle& p);

}  // namespace certmesh
