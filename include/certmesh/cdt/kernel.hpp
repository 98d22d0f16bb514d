// certmesh/cdt/kernel.hpp — exact orientation / in-circle signs for the CDT, with an
// exact integer fast path.
//
// Why: general Rational (mpq) arithmetic spends its time in gcds. Chew's Steiner points are
// dyadic (rounded circumcenters, midpoints), and an input scaled by its common denominator is
// integral, so nearly every coordinate the CDT sees is m / 2^e with a small integer m.
// A KernelPoint keeps that form next to the Rational; the predicates bring the points to a
// common exponent and evaluate the same determinants as geom/predicates.hpp in 64/128-bit
// integers (or in Integer when the aligned numbers are too large). Results are identical
// signs in every case: there is no approximation, only a cheaper exact route. Points that
// are not dyadic use geom's Rational predicates.
//
// Signs (same as geom/predicates.hpp):
//   orient(a, b, c)      > 0  iff a, b, c turn counter-clockwise
//   incircle(a, b, c, d) > 0  iff d is strictly inside the circle through CCW a, b, c
#pragma once

#include "certmesh/geom/point.hpp"

#include <cstdint>

namespace certmesh::cdt {

struct KernelPoint {
  Point2 p;
  // p = (mx, my) / 2^e when `small` (|mx|, |my| < 2^62, e >= 0).
  bool small = false;
  std::int64_t mx = 0, my = 0;
  int e = 0;
  int bits = 0;  // bit length of max(|mx|, |my|) when small
};

KernelPoint make_kernel_point(const Point2& p);

int kernel_orient(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c);
int kernel_incircle(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                    const KernelPoint& d);

// All angles of CCW triangle (a, b, c) are >= phi, tan(phi) = tan_num / tan_den > 0: the same
// exact test as geom's triangle_all_angles_at_least (tan * max dot <= twice the area), done in
// integers when the points allow it (the refinement's hottest predicate).
bool kernel_all_angles_at_least(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                                const Rational& tan_phi);

// Sign of (twice the signed area of a, b, c) - bound (the refinement's max-area test).
int kernel_compare_twice_area(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                              const Rational& bound);

// A key that grows with the circumradius of triangle (a, b, c): 2^20 * floor(log2 R^2) plus
// the 20 mantissa bits of R^2 after its leading one (a monotone piecewise-linear stand-in
// for 2^20 log2 R^2; truncating integer arithmetic, so reproducible everywhere). Orders the
// refinement queue. Degenerate triangles get the minimum key.
std::int64_t kernel_circumradius_key(const KernelPoint& a, const KernelPoint& b,
                                     const KernelPoint& c);

// floor(log2 |a - b|^2) for a != b (the refinement's size key).
long kernel_floor_log2_squared_distance(const KernelPoint& a, const KernelPoint& b);

}  // namespace certmesh::cdt
