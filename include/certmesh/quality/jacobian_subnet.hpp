// certmesh/quality/jacobian_subnet.hpp — det J and Q restricted to the sub-triangles of
// repeated 1-to-4 midpoint subdivision of the domain ("virtual subdivision", paper Sec.
// 5.2.1 after [Leroy 2008]).
//
// The coefficient nets are subdivided directly (never the geometry): a child's nets come
// from bezier/triangle_subdivision.hpp's midpoint_split_scaled, integer additions and
// shifts only. Scale bookkeeping: a sub-net at level L of a degree-d polynomial holds
//     entry = exact coefficient * root_scale * 2^(d L),
// the same factor for det and Q and for every entry of one sub-net, so sign tests and
// termwise det/Q comparisons never need the scale.
//
// Convex hull property: over its sub-triangle a polynomial lies between the smallest and
// the largest coefficient of its sub-net, and the three corner coefficients are exact
// values (used as counterexamples). Child numbering and corners: triangle_subdivision.hpp;
// `path` lists the child index taken at each level, from which the sub-triangle's corners
// are rebuilt exactly (dyadic barycentrics) only when a witness is reported.
#pragma once

#include "certmesh/bezier/jacobian.hpp"
#include "certmesh/bezier/triangle_subdivision.hpp"

#include <cstdint>

namespace certmesh {

struct JacobianSubnet {
  BernsteinTriangle<Integer> det;
  BernsteinTriangle<Integer> q;  // empty net when only det is followed
  int level = 0;
  std::vector<std::uint8_t> path;
};

// The root sub-net (the whole domain); with_q = false drops Q (validity, det bounds).
JacobianSubnet root_subnet(const IntegerJacobianNets& nets, bool with_q);

// The four children (order C0..C3 of triangle_subdivision.hpp).
std::array<JacobianSubnet, 4> split_subnet(const JacobianSubnet& s);

// The exact value represented by an entry of a sub-net at `level`.
Rational subnet_value(const Integer& entry, const IntegerJacobianNets& nets, int level);

// Barycentric corners (in the original domain) of the sub-triangle reached by `path`.
std::array<Bary, 3> subnet_corners(const std::vector<std::uint8_t>& path);

// Smallest and largest entry of a net (by value; the net is non-empty).
std::pair<std::size_t, std::size_t> min_max_index(const std::vector<Integer>& net);

}  // namespace certmesh
