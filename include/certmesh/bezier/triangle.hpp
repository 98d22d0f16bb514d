// certmesh/bezier/triangle.hpp — Bézier triangles of any degree, exact.
//
// A Bézier triangle of degree n has (n+1)(n+2)/2 control points p_ijk, i+j+k = n,
// stored in the order of FORMATS.md: for i = n down to 0, for j = n-i down to 0,
// k = n-i-j. Barycentric coordinates (u0, u1, u2) weight the corners
// v0 = (n,0,0), v1 = (0,n,0), v2 = (0,0,n), which are counter-clockwise.
//
//  degree 2:              v2 = (0,0,2)           storage order (index):
//                          /    `.              (2,0,0)=0 (1,1,0)=1 (1,0,1)=2
//                   (1,0,1)      (0,1,1)        (0,2,0)=3 (0,1,1)=4 (0,0,2)=5
//                      /            `.
//        v0 = (2,0,0) -- (1,1,0) -- v1 = (0,2,0)
//
// Local edge l runs from v_l to v_{(l+1) mod 3}.
//
// Operations: triangle_ops.hpp (evaluate, elevate, edges), triangle_subdivision.hpp (1-to-3,
// 1-to-4, sub-triangles), triangle_product.hpp, jacobian.hpp (det J, Q), and
// barycentric_extension.hpp (Construction 3.1).
#pragma once

#include "certmesh/geom/point.hpp"

#include <cstddef>
#include <vector>

namespace certmesh {

// Number of control points of a degree-n triangle.
constexpr std::size_t triangle_net_size(int n) {
  return static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(n + 2) / 2;
}

// Storage index of multi-index (i, j, k) with i + j + k = n (k is implied).
// Entries with first index i' > i come first: sum_{i'=i+1..n} (n - i' + 1) of them.
constexpr std::size_t triangle_net_index(int n, int i, int j) {
  const int before = (n - i) * (n - i + 1) / 2;  // rows i' = n .. i+1
  return static_cast<std::size_t>(before + (n - i - j));
}

template <class T>
struct BernsteinTriangle {
  int degree = 0;
  std::vector<T> net;  // FORMATS.md order, size triangle_net_size(degree)

  const T& at(int i, int j, int k) const { (void)k; return net[triangle_net_index(degree, i, j)]; }
  T& at(int i, int j, int k) { (void)k; return net[triangle_net_index(degree, i, j)]; }
};

// A point-valued Bézier triangle (a geometric map); scalar Bernstein polynomials over a
// triangle (det J, Q of quality/) use BernsteinTriangle<Rational>.
using BezierTriangle = BernsteinTriangle<Point2>;

}  // namespace certmesh
