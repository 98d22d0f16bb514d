// certmesh/cdt/kernel.hpp — exact orientation / in-circle signs and the constructions of
// Chew's refinement for the CDT, in integer arithmetic of a width chosen from bit lengths.
//
// Why: general Rational (mpq) arithmetic spends its time in gcds and allocation. The points
// the CDT sees have few distinct denominators: an input scaled by its common denominator is
// integral, Chew's Steiner points are dyadic (rounded circumcenters, midpoints), and decimal
// input (the curved mesher's) has denominators 2^a 5^b. So a KernelPoint keeps, next to the
// Rational, the form
//
//     p = (mx, my) / (o * 2^e)      o odd, 1 <= o < 2^62, e >= 0, |mx|, |my| < 2^253
//
// (o * 2^e the lcm of the two denominators). A predicate brings its points to a common
// denominator O * 2^E (O = lcm of the o's, usually all equal; the mantissas are multiplied
// by O / o and shifted by E - e, an exact similarity with a positive factor), takes the
// largest aligned bit length b and evaluates the determinant of geom/integer_predicates.hpp
// in the fixed tier for b (64, 128 or 256-bit coordinates; no allocation), orient and
// incircle in GMP integers beyond. Only points without that form (odd denominator parts
// >= 2^62, mantissas >= 2^253) and the other tests beyond 253 aligned bits use geom's
// Rational predicates. Results are identical signs in every case: there is no
// approximation, only a cheaper exact route.
//
// Signs (same as geom/predicates.hpp):
//   orient(a, b, c)      > 0  iff a, b, c turn counter-clockwise
//   incircle(a, b, c, d) > 0  iff d is strictly inside the circle through CCW a, b, c
#pragma once

#include "certmesh/exact/fixed_int.hpp"
#include "certmesh/geom/mips.hpp"
#include "certmesh/geom/point.hpp"

#include <cstdint>
#include <optional>

namespace certmesh::cdt {

inline constexpr int kKernelLimbs = 4;        // mantissa storage: |m| < 2^253
inline constexpr int kKernelMantissaBits = 253;

struct KernelPoint {
  Point2 p;
  // p = (mx, my) / (o * 2^e) when `small` (see above); bits = bit length of max(|mx|, |my|).
  bool small = false;
  int e = 0;
  int bits = 0;
  std::uint64_t o = 1;
  FixedInt<kKernelLimbs> mx{}, my{};
};

KernelPoint make_kernel_point(const Point2& p);
KernelPoint make_kernel_point(Point2&& p);  // the same, moving p's numbers in

int kernel_orient(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c);
int kernel_incircle(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                    const KernelPoint& d);

// sign(dot(q - o, p - o)): positive when q - o points in the direction of p - o.
int kernel_forward(const KernelPoint& o, const KernelPoint& q, const KernelPoint& p);

// The angle at apex between the directions to e1 and e2 is < 60°: dot > 0 and cross^2 <
// 3 dot^2 (the refinement's sharp input corners).
bool kernel_sharper_than_60(const KernelPoint& apex, const KernelPoint& e1, const KernelPoint& e2);

// Index i (0, 1, 2) of the shortest edge of (a, b, c), edge i opposite vertex i (edge 0 =
// (b, c), 1 = (c, a), 2 = (a, b)); ties go to the lowest index.
int kernel_shortest_edge(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c);

// The point (a + b + 2 c) / 4, strictly inside a non-degenerate triangle (a, b, c).
KernelPoint kernel_interior_point(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c);

// All angles of CCW triangle (a, b, c) are >= phi, tan(phi) = tan_num / tan_den > 0: the same
// exact test as geom's triangle_all_angles_at_least (tan * max dot <= twice the area), done in
// integers when the points allow it (the refinement's hottest predicate).
bool kernel_all_angles_at_least(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                                const Rational& tan_phi);

// Sign of (twice the signed area of a, b, c) - bound (the refinement's max-area test).
int kernel_compare_twice_area(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                              const Rational& bound);
// The same with the bound prepared once (the refinement compares every triangle with one
// bound): its numerator and denominator in two limbs when it is positive and they fit. Made
// only by make_kernel_area_bound, so the cached forms always belong to the value.
class KernelAreaBound {
 public:
  KernelAreaBound() = default;
  const Rational& value() const { return value_; }

 private:
  Rational value_;
  bool fixed_ = false;
  FixedInt<2> num_{}, den_{};
  int num_bits_ = 0, den_bits_ = 0;

  friend KernelAreaBound make_kernel_area_bound(const Rational& bound);
  friend int kernel_compare_twice_area(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                                       const KernelAreaBound& bound);
};
KernelAreaBound make_kernel_area_bound(const Rational& bound);
int kernel_compare_twice_area(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c,
                              const KernelAreaBound& bound);

// A key that grows with the circumradius of triangle (a, b, c). For dyadic points whose
// mantissas align within 62 bits (and, with fine_at_any_width, for dyadic points of any
// width): 2^20 * floor(log2 R^2) plus the 20 mantissa bits of R^2 after its leading one (a
// monotone piecewise-linear stand-in for 2^20 log2 R^2; truncating integer arithmetic, so
// reproducible everywhere); for all other points 2^20 * floor(log2 R^2) (exact). Orders the
// refinement queue. Degenerate triangles get the minimum key. The 62-bit limit is where the
// fine key began (an int64 fast path); the curved mesher keeps it so that its meshes stay
// the same, the PSLG mesher takes the fine key at every width (cdt/refine.hpp).
std::int64_t kernel_circumradius_key(const KernelPoint& a, const KernelPoint& b,
                                     const KernelPoint& c, bool fine_at_any_width = false);

// floor(log2 |a - b|^2) for a != b (the refinement's size key).
long kernel_floor_log2_squared_distance(const KernelPoint& a, const KernelPoint& b);

// geom/mips.hpp's linear_mips_parts of (a, b, c) from the aligned integers (no Rational
// alignment): the same MIPS, compared and reduced alike (coarsening's many candidates).
std::optional<LinearMipsParts> kernel_mips_parts(const KernelPoint& a, const KernelPoint& b, const KernelPoint& c);

// The circumcenter of the non-degenerate triangle (a, b, c) rounded to the dyadic grid of
// geom/circumcenter.hpp (grid_exponent_for(R^2, k)): the same point as
// rounded_circumcenter(a.p, b.p, c.p, k).p, computed on the aligned integers (one exact
// division per coordinate instead of rational arithmetic). nullopt when the points have no
// aligned form (the caller uses geom's function then).
std::optional<Point2> kernel_rounded_circumcenter(const KernelPoint& a, const KernelPoint& b,
                                                  const KernelPoint& c, int k);

}  // namespace certmesh::cdt
