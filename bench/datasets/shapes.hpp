// bench/datasets/shapes.hpp — the building blocks of the random curve datasets (gen_dataset):
// a portable seeded random source, rounding to the output's decimal grid, approximate
// directions without floating point, and the pieces the four kinds are made of.
//
// Conventions
//  - Everything is exact (Rational); the random source is std::mt19937_64 used through its
//    raw 64-bit output only (the standard fixes that sequence; its distributions are not
//    portable between standard libraries), so a seed gives the same files everywhere.
//  - Every point a builder returns is already on the Grid: the written decimals are exactly
//    the values that were validated (see datasets.hpp). Points that must be equal (shared
//    joints) are the same Point2 object copied, never recomputed.
//  - A star loop's vertices are counter-clockwise around its centre; curve k of a loop runs
//    from vertex k to vertex k+1 (mod m).
//
//        v2 ____ v1          edge k: poles v_k, ..., v_{k+1}; interior poles on the chord
//          /    \              at i/deg, pushed along the chord's normal by a random share
//      v3 (  c   ) v0          of the chord length ("bulge")
//          \____/
//        v4      v5
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/exact/number.hpp"
#include "certmesh/geom/point.hpp"

#include <cstdint>
#include <random>
#include <vector>

namespace certmesh::datasets {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  // Uniform whole number in [lo, hi] (modulo bias below 2^-40 for our small ranges).
  long long between(long long lo, long long hi) {
    return lo + static_cast<long long>(g_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  // A rational in [lo, hi] with denominator 1000.
  Rational milli(long long lo_milli, long long hi_milli) { return Rational(between(lo_milli, hi_milli), 1000); }
  bool percent(int p) { return between(0, 99) < p; }

 private:
  std::mt19937_64 g_;
};

// The decimal grid of the output: coordinates are multiples of `step` (a power of ten), so
// that they print as short decimals (10^-3) or with 17 significant digits.
struct Grid {
  Rational step;
  Rational round(const Rational& x) const;  // nearest multiple of step (ties to even)
  Point2 round(const Point2& p) const { return {round(p.x), round(p.y)}; }
};

// (cos 2 pi turn, sin 2 pi turn) within 10^-15, from Taylor series in rationals (bench/ is
// exact like the library: no floating point). Not a unit vector exactly; the datasets only
// need directions in increasing angular order.
Point2 direction(const Rational& turn);

// m vertices of a star-shaped loop around c: angles 1/m apart with jitter, radii in
// [rmin, 1] * R. `spikes` vertices (at random places) are pushed out to R while their
// neighbours are pulled in, which gives sharp corners (paper Sec. 6, datasets A and D).
std::vector<Point2> star_vertices(Rng& rng, const Point2& c, const Rational& R, int m, const Rational& rmin,
                                  int spikes, const Grid& grid);

// A curve from a to b of the given degree (1: straight), interior poles on the chord pushed
// sideways by up to `bulge` times the chord length (random sign and size).
BezierCurve bulged_curve(Rng& rng, const Point2& a, const Point2& b, int degree, const Rational& bulge,
                         const Grid& grid);

// The closed C1 cubic spline through the vertices (Catmull-Rom handles (v_{k+1}-v_{k-1})/6
// scaled by a random factor in [3/4, 1], rounded once to the grid): exactly C1 at every joint,
// since both handles of a joint are the same grid vector added and subtracted.
std::vector<BezierCurve> c1_loop(Rng& rng, const std::vector<Point2>& v, const Grid& grid);

// A random open curve of degree 1..4 inside the square of half side `half` around c.
BezierCurve open_curve(Rng& rng, const Point2& c, const Rational& half, const Grid& grid);

}  // namespace certmesh::datasets
