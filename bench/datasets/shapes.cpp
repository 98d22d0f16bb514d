// Implementation of bench/datasets/shapes.hpp.
#include "shapes.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/decimal.hpp"

#include <algorithm>

namespace certmesh::datasets {

Rational Grid::round(const Rational& x) const { return Rational(round_half_even(x / step)) * step; }

namespace {

// Intermediate values are kept on the grid 10^-30 so that the series stay small numbers.
const Grid kFine{Rational(1, Integer("1000000000000000000000000000000"))};

const Rational& pi() {
  static const Rational p = parse_rational("3.14159265358979323846264338327950288");
  return p;
}

// cos and sin of |x| <= pi/4 by their Taylor series (terms below 10^-25 dropped).
void cos_sin_small(const Rational& x, Rational& c, Rational& s) {
  const Rational x2 = kFine.round(x * x);
  c = 1;
  s = x;
  Rational term_c = 1, term_s = x;
  for (int k = 1; k <= 12; ++k) {
    term_c = kFine.round(-term_c * x2 / ((2 * k - 1) * (2 * k)));
    term_s = kFine.round(-term_s * x2 / ((2 * k) * (2 * k + 1)));
    c += term_c;
    s += term_s;
  }
}

}  // namespace

Point2 direction(const Rational& turn) {
  // reduce to [-1/2, 1/2) turn, take a quarter of the angle, then the angle-doubling formulas twice
  Rational t = turn - Rational(floor_to_integer(turn + Rational(1, 2)));
  Rational c, s;
  cos_sin_small(kFine.round(2 * pi() * t / 4), c, s);
  for (int k = 0; k < 2; ++k) {
    const Rational c2 = kFine.round(c * c - s * s);
    s = kFine.round(2 * s * c);
    c = c2;
  }
  const Grid out{Rational(1, Integer("1000000000000000"))};
  return {out.round(c), out.round(s)};
}

std::vector<Point2> star_vertices(Rng& rng, const Point2& c, const Rational& R, int m, const Rational& rmin,
                                  int spikes, const Grid& grid) {
  std::vector<Rational> radius(static_cast<std::size_t>(m));
  const long long lo = (rmin * 1000).convert_to<long long>();
  for (auto& r : radius) r = rng.milli(lo, 1000);
  for (int k = 0; k < spikes && m >= 5; ++k) {
    const std::size_t j = static_cast<std::size_t>(rng.between(0, m - 1));
    radius[j] = 1;
    radius[(j + 1) % radius.size()] = std::min(radius[(j + 1) % radius.size()], rmin);
    radius[(j + radius.size() - 1) % radius.size()] = std::min(radius[(j + radius.size() - 1) % radius.size()], rmin);
  }
  std::vector<Point2> v;
  const Rational phase = rng.milli(0, 1000);
  for (int k = 0; k < m; ++k) {
    // jitter of up to 3/10 of the spacing keeps the angular order
    const Rational turn = phase + (Rational(k) + rng.milli(-300, 300)) / m;
    v.push_back(grid.round(c + (radius[static_cast<std::size_t>(k)] * R) * direction(turn)));
  }
  return v;
}

BezierCurve bulged_curve(Rng& rng, const Point2& a, const Point2& b, int degree, const Rational& bulge,
                         const Grid& grid) {
  const Point2 d = b - a;
  const Point2 normal(-d.y, d.x);
  const long long lim = (bulge * 1000).convert_to<long long>();
  std::vector<Point2> poles{a};
  for (int i = 1; i < degree; ++i)
    poles.push_back(grid.round(a + Rational(i, degree) * d + rng.milli(-lim, lim) * normal));
  poles.push_back(b);
  return BezierCurve(std::move(poles));
}

std::vector<BezierCurve> c1_loop(Rng& rng, const std::vector<Point2>& v, const Grid& grid) {
  const std::size_t m = v.size();
  std::vector<Point2> handle(m);
  for (std::size_t k = 0; k < m; ++k)
    handle[k] = grid.round((rng.milli(750, 1000) / 6) * (v[(k + 1) % m] - v[(k + m - 1) % m]));
  std::vector<BezierCurve> loop;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t n = (k + 1) % m;
    loop.emplace_back(std::vector<Point2>{v[k], v[k] + handle[k], v[n] - handle[n], v[n]});
  }
  return loop;
}

BezierCurve open_curve(Rng& rng, const Point2& c, const Rational& half, const Grid& grid) {
  const int degree = static_cast<int>(rng.between(1, 4));
  const long long h = 1000;
  auto point = [&]() { return grid.round(c + half * Point2(rng.milli(-h, h), rng.milli(-h, h))); };
  std::vector<Point2> poles;
  // a start and an end at least half the box apart, interior poles anywhere in the box
  Point2 a = point(), b = point();
  while (std::max(abs(a.x - b.x), abs(a.y - b.y)) < half) b = point();
  poles.push_back(a);
  for (int i = 1; i < degree; ++i) poles.push_back(point());
  poles.push_back(b);
  return BezierCurve(std::move(poles));
}

}  // namespace certmesh::datasets
