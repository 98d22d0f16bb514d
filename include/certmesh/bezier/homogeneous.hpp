// certmesh/bezier/homogeneous.hpp — points of the homogeneous plane (w x, w y, w), the
// control values of rational Bézier curves and triangles.
//
// A rational Bézier curve or triangle with poles p_i and positive weights w_i is the central
// projection (X, Y, W) -> (X / W, Y / W) of the polynomial Bézier curve or triangle whose
// control points are the homogeneous points (w_i p_i.x, w_i p_i.y, w_i) (Farin, "Curves and
// Surfaces for CAGD", Ch. 13; Piegl and Tiller, "The NURBS Book", Sec. 1.4). So every
// polynomial operation of bernstein.hpp and triangle_ops.hpp (de Casteljau, subdivision,
// elevation) applies to them unchanged: HomogeneousPoint has the T + T and Rational * T the
// Bernstein templates need.
//
//        W
//        |   (w x, w y, w)        the projection of a homogeneous point with w > 0
//        |  /                      is the plane point (x, y)
//   W=1 -+-*---- (x, y, 1)
//        |/
//        +-------------- X, Y
#pragma once

#include "certmesh/geom/point.hpp"

namespace certmesh {

struct HomogeneousPoint {
  Rational x, y, w;  // (w p.x, w p.y, w) for a pole p of weight w

  HomogeneousPoint() = default;
  HomogeneousPoint(Rational x_, Rational y_, Rational w_) : x(std::move(x_)), y(std::move(y_)), w(std::move(w_)) {}
  // The homogeneous point of pole p with weight w.
  static HomogeneousPoint of(const Point2& p, const Rational& weight) { return {weight * p.x, weight * p.y, weight}; }

  // The plane point (x / w, y / w); the caller ensures w != 0.
  Point2 projected() const { return {x / w, y / w}; }

  friend bool operator==(const HomogeneousPoint& a, const HomogeneousPoint& b) {
    return a.x == b.x && a.y == b.y && a.w == b.w;
  }
  friend HomogeneousPoint operator+(const HomogeneousPoint& a, const HomogeneousPoint& b) {
    return {a.x + b.x, a.y + b.y, a.w + b.w};
  }
  friend HomogeneousPoint operator-(const HomogeneousPoint& a, const HomogeneousPoint& b) {
    return {a.x - b.x, a.y - b.y, a.w - b.w};
  }
  friend HomogeneousPoint operator*(const Rational& s, const HomogeneousPoint& a) { return {s * a.x, s * a.y, s * a.w}; }
};

// The 3x3 determinant with rows a, b, c: a . (b x c).
inline Rational determinant(const HomogeneousPoint& a, const HomogeneousPoint& b, const HomogeneousPoint& c) {
  return a.x * (b.y * c.w - b.w * c.y) - a.y * (b.x * c.w - b.w * c.x) + a.w * (b.x * c.y - b.y * c.x);
}

}  // namespace certmesh
