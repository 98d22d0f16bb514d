// certmesh/bezier/curve_ops.hpp — evaluation, subdivision, restriction, reversal, degree
// elevation and derivatives of planar Bézier curves (any degree, exact).
//
// Parameter convention (paper Sec. 3.1): every curve, and every piece produced here, is
// parameterised over [0, 1] with c(0) = p_0, c(1) = p_n.
//
//   restrict_to(c, t0, t1):  c(t0) ----------> c(t1)     (piece of c, new parameter s:
//                            s = 0              s = 1     c(t0 + s (t1 - t0)))
//   t0 > t1 gives the same piece run backwards (its p_0 is c(t0)), the convention of the
//   curve_edges of FORMATS.md.
//
// The hodograph c' of a degree-n curve is the degree-(n-1) "curve" of the vectors
// n (p_{i+1} - p_i); for n = 1 it has a single pole (a constant derivative).
#pragma once

#include "certmesh/bezier/curve.hpp"

#include <utility>

namespace certmesh {

// InputError naming `operation` unless c has at least `min_poles` poles.
void require_poles(const BezierCurve& c, std::size_t min_poles, const char* operation);
// InputError naming `operation` unless c has >= 2 poles and not all poles are equal.
void require_nondegenerate(const BezierCurve& c, const char* operation);
// All poles equal (a single point); false for an empty pole list.
bool is_constant(const BezierCurve& c);

// c(t) by de Casteljau; any rational t (outside [0, 1] extrapolates). Needs >= 1 pole.
Point2 evaluate(const BezierCurve& c, const Rational& t);

// The pieces over [0, t] and [t, 1], each over [0, 1]; requires 0 < t < 1.
std::pair<BezierCurve, BezierCurve> split(const BezierCurve& c, const Rational& t);

// The piece from c(t0) to c(t1); t0, t1 in [0, 1], t0 != t1 (t0 > t1: reversed piece).
BezierCurve restrict_to(const BezierCurve& c, const Rational& t0, const Rational& t1);

// The same point set run from p_n to p_0.
BezierCurve reversed(const BezierCurve& c);

// The same curve with degree n >= c.degree() (InputError otherwise).
BezierCurve elevate(const BezierCurve& c, int n);

// Derivative curve (degree n-1, vectors n (p_{i+1} - p_i)); needs degree >= 1.
BezierCurve hodograph(const BezierCurve& c);

// c'(t) exactly; needs degree >= 1.
Point2 derivative_at(const BezierCurve& c, const Rational& t);

}  // namespace certmesh
