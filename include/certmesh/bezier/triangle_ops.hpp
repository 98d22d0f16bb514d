// certmesh/bezier/triangle_ops.hpp — evaluation, degree elevation and edge extraction of
// Bernstein triangles of any degree (exact; T = Point2 for maps, Rational for scalars).
//
// Conventions: net order and corners as in bezier/triangle.hpp; barycentrics as in
// bezier/barycentric.hpp. One de Casteljau step at u maps a degree-d net p to the
// degree-(d-1) net
//     q_ijk = u0 p_(i+1)jk + u1 p_i(j+1)k + u2 p_ij(k+1),
// so d steps give the value (any rational u, also outside the domain: extrapolation).
//
// Local edge l runs v_l -> v_(l+1 mod 3); its n+1 control points in that direction are
//   edge 0: (n-t, t, 0)   edge 1: (0, n-t, t)   edge 2: (t, 0, n-t),   t = 0..n.
//
// Paper Sec. 3.2 (Bézier triangles), Appendix C (de Casteljau).
#pragma once

#include "certmesh/bezier/barycentric.hpp"
#include "certmesh/bezier/curve.hpp"
#include "certmesh/bezier/triangle.hpp"
#include "certmesh/exact/error.hpp"

#include <string>
#include <utility>
#include <vector>

namespace certmesh {

// InputError naming `operation` unless t has degree >= 0 and a net of matching size.
template <class T>
void require_triangle_net(const BernsteinTriangle<T>& t, const char* operation) {
  if (t.degree < 0 || t.net.size() != triangle_net_size(t.degree))
    throw InputError(std::string(operation) + ": a Bézier triangle of degree " +
                     std::to_string(t.degree) + " needs " +
                     std::to_string(t.degree < 0 ? 0 : triangle_net_size(t.degree)) +
                     " control points, got " + std::to_string(t.net.size()));
}

// The three storage indices of the corners v0, v1, v2 of a degree-d net.
constexpr std::size_t triangle_corner_index(int d, int l) {
  return l == 0 ? 0 : triangle_net_index(d, 0, l == 1 ? d : 0);
}

// One de Casteljau step (see header comment); needs degree >= 1.
template <class T>
BernsteinTriangle<T> de_casteljau_step(const BernsteinTriangle<T>& p, const Bary& u) {
  const int d = p.degree - 1;
  BernsteinTriangle<T> q{d, {}};
  q.net.reserve(triangle_net_size(d));
  for (int i = d; i >= 0; --i)
    for (int j = d - i; j >= 0; --j)
      q.net.push_back(u[0] * p.at(i + 1, j, d - i - j) + u[1] * p.at(i, j + 1, d - i - j) +
                      u[2] * p.at(i, j, d - i - j + 1));
  return q;
}

// Value at barycentrics u (de Casteljau).
template <class T>
T evaluate(BernsteinTriangle<T> p, const Bary& u) {
  require_triangle_net(p, "evaluate (Bézier triangle)");
  while (p.degree > 0) p = de_casteljau_step(p, u);
  return p.net[0];
}

// The same polynomial over the degree n+1 basis:
//   p'_ijk = (i p_(i-1)jk + j p_i(j-1)k + k p_ij(k-1)) / (n+1).
template <class T>
BernsteinTriangle<T> elevate(const BernsteinTriangle<T>& p) {
  require_triangle_net(p, "elevate (Bézier triangle)");
  const int m = p.degree + 1;
  const Rational inv(1, m);
  BernsteinTriangle<T> e{m, {}};
  e.net.reserve(triangle_net_size(m));
  for (int i = m; i >= 0; --i)
    for (int j = m - i; j >= 0; --j) {
      const int k = m - i - j;
      T sum{};
      if (i > 0) sum = sum + Rational(i) * inv * p.at(i - 1, j, k);
      if (j > 0) sum = sum + Rational(j) * inv * p.at(i, j - 1, k);
      if (k > 0) sum = sum + Rational(k) * inv * p.at(i, j, k - 1);
      e.net.push_back(std::move(sum));
    }
  return e;
}

// The same polynomial over the degree-`degree` basis (InputError if below the current one).
template <class T>
BernsteinTriangle<T> elevate_to(BernsteinTriangle<T> p, int degree) {
  require_triangle_net(p, "elevate_to (Bézier triangle)");
  if (degree < p.degree)
    throw InputError("elevate_to (Bézier triangle): target degree " + std::to_string(degree) +
                     " is below the current degree " + std::to_string(p.degree));
  while (p.degree < degree) p = elevate(p);
  return p;
}

// The n+1 control values of local edge l (0, 1, 2), from v_l to v_(l+1).
template <class T>
std::vector<T> edge_net(const BernsteinTriangle<T>& p, int l) {
  require_triangle_net(p, "edge_net");
  if (l < 0 || l > 2) throw InputError("edge_net: local edge " + std::to_string(l) + " is not 0, 1 or 2");
  const int n = p.degree;
  std::vector<T> e;
  e.reserve(static_cast<std::size_t>(n) + 1);
  for (int t = 0; t <= n; ++t) {
    if (l == 0) e.push_back(p.at(n - t, t, 0));
    else if (l == 1) e.push_back(p.at(0, n - t, t));
    else e.push_back(p.at(t, 0, n - t));
  }
  return e;
}

// Local edge l of a map as a Bézier curve (degree n; a degree-0 triangle gives no curve).
BezierCurve edge_curve(const BezierTriangle& p, int l);

// The linear map onto (a, b, c) elevated to degree n >= 1: control point (i,j,k) is
// (i a + j b + k c) / n (uniform points along every edge).
BezierTriangle linear_triangle(const Point2& a, const Point2& b, const Point2& c, int n);

// Whether t is the identity on the straight triangle `domain`: its corners are domain's and
// every control point is (i a + j b + k c) / n (the net linear_triangle gives). A straight,
// uniformly parameterised curve edge makes an envelope's warp this (linear reproduction).
bool is_identity_on(const BezierTriangle& t, const std::array<Point2, 3>& domain);

}  // namespace certmesh
