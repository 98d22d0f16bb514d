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
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/bezier/triangle.hpp"
#include "certmesh/envelope/apex.hpp"
#include "certmesh/envelope/params.hpp"

#include <array>

namespace certmesh::envelope {

struct EnvelopeTriangle {
  std::array<Point2, 3> domain;  // straight triangle, CCW
  BezierTriangle warp;           // g: domain -> curved triangle, degree n
  Side side = Side::Left;
};

// Envelope triangle of curve c (already of the mesh order n >= 1) on `side` with apex o
// (from apex()). InputError when (p0, pn, o) is not strictly on `side`.
EnvelopeTriangle curve_envelope(const BezierCurve& c, Side side, const Point2& apex);

struct WarpCheck {
  enum Reason { None, ScaledJacobian, Mips };
  bool ok = false;
  Reason reason = None;  // which check failed first (None when ok)
};

// (2d) scaled Jacobian >= rho certified (quality/), then (2c) MIPS relative to the domain
// <= mu_g certified (warp_quality.hpp); Undecided counts as failure. Depth quality_depth.
WarpCheck check_warp(const EnvelopeTriangle& t, const QualityParams& params, const Rational& mu_g);

}  // namespace certmesh::envelope
