// certmesh/envelope/warp.hpp — an envelope triangle and its warp map (paper Def. 4.1,
// Construction 3.1), and the certified checks (2c), (2d) of Sec. 5.2 on one triangle.
//
// Vertex order is CCW; edge l runs v_l -> v_(l+1) (bezier/triangle.hpp, FORMATS.md):
//
//   Side::Left                 Side::Right (apex right of p0 -> pn)
//          v2 = o                  v1 = p0 ~~~~~~~~~ v0 = pn      edge 0 = reversed(c)
//         /      \                      \           /
//   v0 = p0 ~~~~~ v1 = pn                  v2 = o
//   edge 0 = c (from p0 to pn)
//
// Edges 1 and 2 are straight (elevated uniformly to degree n). The warp map g is the
// barycentric extension (bezier/barycentric_extension.hpp from_edges) of the three edges;
// it maps the straight domain triangle onto the curved one and is the identity when c is
// a uniformly parameterised straight segment (linear reproduction). Corner envelope
// triangles (corner.hpp) use the same struct with side = Left and their own edge layout.
//
// Rational curves (README "Rational curves"): the curve edge comes as the piece's
// normalised net (bezier/weighted_curve.hpp, end weights 1) and the extension is taken in
// homogeneous space: edge 0 the homogeneous net, edges 1 and 2 straight with weight 1, the
// same linear extension applied to (w x, w y) and to w. The warp is then the rational
// triangle (warp poles, `weights`); every point on the straight edges has weight 1. The
// checks certify that rational map: (2d) by quality/rational_certificate, (2c) by the
// quotient of warp_quality.hpp's rational_warp_mips_at_most. An interior weight <= 0
// (possible: the cotan weights of the extension are not all positive) fails (2d).
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/bezier/rational_triangle.hpp"
#include "certmesh/bezier/triangle.hpp"
#include "certmesh/bezier/weighted_curve.hpp"
#include "certmesh/envelope/apex.hpp"
#include "certmesh/envelope/params.hpp"

#include <array>
#include <optional>
#include <vector>

namespace certmesh::envelope {

struct EnvelopeTriangle {
  std::array<Point2, 3> domain;  // straight triangle, CCW
  BezierTriangle warp;           // g: domain -> curved triangle, degree n (rational: its poles)
  Side side = Side::Left;
  BernsteinTriangle<Rational> weights{0, {}};  // rational warps: one per pole; empty net: polynomial

  bool is_rational() const { return !weights.net.empty(); }
  // Every weight > 0 (always for polynomial warps).
  bool has_positive_weights() const;
  RationalBezierTriangle rational() const { return {warp, weights}; }
};

// The warp of edges e0, e1, e2 (barycentric_extension.hpp from_edges), homogeneous when
// some edge has weights. A polynomial edge has weight 1, except a straight one (degree 1)
// between corners where a rational edge has weights != 1 (pieces near unit ends,
// bezier/weighted_curve.hpp): it is the rational segment of those corner weights, so that
// the boundary is one homogeneous curve and two triangles sharing that side agree on it.
void set_warp(EnvelopeTriangle& t, const WeightedCurve& e0, const WeightedCurve& e1, const WeightedCurve& e2);

// Envelope triangle of curve c (already of the mesh order n >= 1; rational: its normalised
// net with `weights`) on `side` with apex o (from apex()), the apex of weight the mean of the
// curve's end weights (1 for end weights 1). InputError when (p0, pn, o) is not strictly on
// `side`.
EnvelopeTriangle curve_envelope(const BezierCurve& c, Side side, const Point2& apex,
                                const std::vector<Rational>& weights = {});

struct WarpCheck {
  enum Reason { None, ScaledJacobian, Mips };
  bool ok = false;
  Reason reason = None;  // which check failed first (None when ok)
};

// (2d) scaled Jacobian >= rho certified (quality/), then, when a limit is given, (2c) MIPS
// relative to the domain <= it certified (warp_quality.hpp); Undecided counts as failure.
// Depth quality_depth.
WarpCheck check_warp(const EnvelopeTriangle& t, const QualityParams& params, const std::optional<Rational>& mips_limit);

// Certified upper bound of the warp's MIPS relative to its domain (warp_quality.hpp),
// polynomial or rational; nullopt when none was found.
std::optional<Rational> warp_mips_bound(const EnvelopeTriangle& t, int depth);

}  // namespace certmesh::envelope
