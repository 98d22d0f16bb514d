// bench/datasets/datasets_network.cpp — kind D of datasets.hpp: curve networks with many
// corners and nested faces, one wheel per cell of side 10:
//
//          v2 ________ v1        loop v0..v(m-1) (C0 curves, maybe a spike), spokes from the
//           /\      / \          centre c to k of its vertices (corners of degree k at c and
//          /  \ ()/    \         3 at each spoke end), an island loop () in one wedge, inside
//      v3 (----c-------) v0      it a chord (a face nested in a hole: refused by the default
//          \  /  \     /         nesting rule of domain_sides.hpp, kept and recorded) or a
//           \/____\___/          smaller island (an island in a hole: domain again), and a
//          v4      v5            dangling curve from a loop vertex towards c.
//
// Every piece is checked with the cell's pieces before it (all_faces, see datasets.hpp) and
// redrawn alone on failure; cells are apart, so the cells together stay valid.
#include "datasets.hpp"

#include <algorithm>
#include <stdexcept>

namespace certmesh::datasets {

namespace {

constexpr int kMaxRedraws = 400;

struct Budget {
  int m = 4, spokes = 2, island = 0, nested = 0, dangling = 0;  // nested: 1 chord, 3 inner island
};

Budget split_budget(int b, Rng& rng) {
  Budget u;
  if (b >= 10) u.island = static_cast<int>(rng.between(4, 5));
  if (u.island > 0) u.nested = rng.percent(60) ? 1 : (b >= 14 ? 3 : 0);
  u.dangling = b >= 12 && rng.percent(70) ? 1 : 0;
  const int rest = std::max(5, b - u.island - u.nested - u.dangling);
  u.m = std::max(3, (rest * 3 + 4) / 5);
  u.spokes = std::clamp(rest - u.m, 2, u.m);
  return u;
}

Rational max_norm(const Point2& d) { return std::max(abs(d.x), abs(d.y)); }

class Cell {
 public:
  Cell(Rng& rng, const Grid& grid, int& redraws) : rng_(rng), grid_(grid), redraws_(redraws) {}

  // Calls draw() until the cell with its result is a valid input; keeps that result.
  template <class Draw>
  void add(const Draw& draw) {
    for (int attempt = 0; attempt < kMaxRedraws; ++attempt) {
      std::vector<BezierCurve> trial = curves;
      const std::vector<BezierCurve> piece = draw(attempt);
      trial.insert(trial.end(), piece.begin(), piece.end());
      if (domain_refusal(trial, true).empty()) {
        curves = std::move(trial);
        return;
      }
      ++redraws_;
    }
    throw std::runtime_error("gen_dataset: no valid network piece after " + std::to_string(kMaxRedraws) + " redraws");
  }

  std::vector<BezierCurve> loop(const std::vector<Point2>& v, const Rational& bulge) {
    std::vector<BezierCurve> l;
    for (std::size_t k = 0; k < v.size(); ++k)
      l.push_back(bulged_curve(rng_, v[k], v[(k + 1) % v.size()], static_cast<int>(rng_.between(1, 3)), bulge, grid_));
    return l;
  }

  std::vector<BezierCurve> curves;

 private:
  Rng& rng_;
  const Grid& grid_;
  int& redraws_;
};

std::vector<BezierCurve> wheel(const Point2& c0, int b, Rng& rng, const Grid& grid, int& redraws) {
  const Budget u = split_budget(b, rng);
  Cell cell(rng, grid, redraws);
  const Point2 c = grid.round(c0);
  std::vector<Point2> v;
  std::vector<std::size_t> spoke_at;
  cell.add([&](int) {
    v = star_vertices(rng, c, 4, u.m, Rational(3, 5), rng.percent(40) ? 1 : 0, grid);
    std::vector<BezierCurve> piece = cell.loop(v, Rational(15, 100));
    // k spokes spread over the m vertices, from a random offset
    spoke_at.clear();
    const long long offset = rng.between(0, u.m - 1);
    for (int i = 0; i < u.spokes; ++i) spoke_at.push_back(static_cast<std::size_t>((offset + i * u.m / u.spokes) % u.m));
    std::sort(spoke_at.begin(), spoke_at.end());
    spoke_at.erase(std::unique(spoke_at.begin(), spoke_at.end()), spoke_at.end());
    for (std::size_t j : spoke_at)
      piece.push_back(bulged_curve(rng, c, v[j], static_cast<int>(rng.between(1, 2)), Rational(6, 100), grid));
    return piece;
  });
  // the island: in the wedge from the first spoke to the next one (or round to itself)
  Point2 island_c;
  Rational island_r;
  std::vector<Point2> iv;
  if (u.island > 0) {
    const std::size_t j0 = spoke_at[0], j1 = spoke_at.size() > 1 ? spoke_at[1] : (j0 + v.size() / 2) % v.size();
    const Point2 far = j1 == (j0 + 1) % v.size() ? Rational(1, 2) * (v[j0] + v[j1]) : v[(j0 + 1) % v.size()];
    island_c = grid.round(Rational(1, 2) * (c + far));
    island_r = std::min(max_norm(island_c - c), max_norm(island_c - far)) * Rational(2, 5);
    cell.add([&](int attempt) {
      const Rational r = island_r * Rational(std::max(1, 20 - attempt), 20);
      iv = star_vertices(rng, island_c, r, u.island, Rational(7, 10), 0, grid);
      return cell.loop(iv, Rational(10, 100));
    });
  }
  if (u.nested == 1) {  // a chord of the island: a face nested in a hole
    cell.add([&](int) {
      return std::vector<BezierCurve>{bulged_curve(rng, iv[0], iv[iv.size() / 2], static_cast<int>(rng.between(1, 2)),
                                                   Rational(5, 100), grid)};
    });
  } else if (u.nested == 3) {  // an island in the island
    cell.add([&](int attempt) {
      const Rational r = island_r * Rational(std::max(1, 20 - attempt), 60);
      return cell.loop(star_vertices(rng, island_c, r, 3, Rational(7, 10), 0, grid), Rational(10, 100));
    });
  }
  if (u.dangling == 1) {  // from a vertex without a spoke when there is one, towards c
    std::size_t j = 0;
    while (j < v.size() && std::binary_search(spoke_at.begin(), spoke_at.end(), j)) ++j;
    if (j == v.size()) j = spoke_at.back();
    cell.add([&](int) {
      const Point2 d = c - v[j];
      const Point2 end = grid.round(v[j] + rng.milli(200, 400) * d + rng.milli(-80, 80) * Point2(-d.y, d.x));
      return std::vector<BezierCurve>{bulged_curve(rng, v[j], end, static_cast<int>(rng.between(1, 2)), Rational(1, 10), grid)};
    });
  }
  return cell.curves;
}

}  // namespace

Instance network_cells(int n, Rng& rng, const Grid& grid) {
  std::vector<int> budgets;
  for (int rest = n; rest > 0;) {
    int b = static_cast<int>(rng.between(16, 24));
    if (rest - b < 8) b = rest;
    budgets.push_back(b);
    rest -= b;
  }
  int g = 1;
  while (static_cast<std::size_t>(g * g) < budgets.size()) ++g;
  Instance inst;
  std::vector<BezierCurve> all;
  for (std::size_t i = 0; i < budgets.size(); ++i) {
    const long long row = static_cast<long long>(i) / g, col = static_cast<long long>(i) % g;
    const Point2 c(Rational(10 * col + 5 - 5 * g), Rational(10 * row + 5 - 5 * g));
    const std::vector<BezierCurve> w = wheel(c, budgets[i], rng, grid, inst.redraws);
    all.insert(all.end(), w.begin(), w.end());
  }
  for (std::size_t i = 0; i < all.size(); ++i) inst.input.curves.push_back({static_cast<long long>(i), all[i], 0, 0});
  return inst;
}

}  // namespace certmesh::datasets
