// Implementation of bench/datasets/datasets.hpp. Layout: cells of side 10 on a g x g grid
// centred at the origin (cell i at row i / g, column i % g); a piece stays in its cell
// (A, B, D) or reaches at most 1.5 into its neighbours (C), so each piece is checked with
// the pieces near it only, and the whole instance once at the end.
#include "datasets.hpp"

#include "certmesh/domain/prepare.hpp"
#include "certmesh/exact/error.hpp"

#include <algorithm>
#include <stdexcept>

namespace certmesh::datasets {

std::string domain_refusal(const std::vector<BezierCurve>& curves, bool all_faces) {
  CurveInput in;
  in.source_name = "generated";
  for (std::size_t i = 0; i < curves.size(); ++i)
    in.curves.push_back({static_cast<long long>(i), curves[i], 0, 0});
  domain::DomainOptions o;
  o.all_faces = all_faces;
  try {
    domain::prepare_domain(in, o);
    return {};
  } catch (const InputError& e) {
    return e.what();
  }
}

namespace {

constexpr int kMaxRedraws = 400;

int grid_side(std::size_t cells) {
  int g = 1;
  while (static_cast<std::size_t>(g) * static_cast<std::size_t>(g) < cells) ++g;
  return g;
}

Point2 cell_center(std::size_t i, int g) {
  const long long row = static_cast<long long>(i) / g, col = static_cast<long long>(i) % g;
  return {Rational(10 * col + 5 - 5 * g), Rational(10 * row + 5 - 5 * g)};
}

void append(std::vector<BezierCurve>& to, const std::vector<BezierCurve>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

// Straight 20%, quadratic 30%, cubic 50% (curved-boundary CAD data is mostly cubic).
int random_degree(Rng& rng) {
  const long long r = rng.between(0, 9);
  return r < 2 ? 1 : r < 5 ? 2 : 3;
}

std::vector<BezierCurve> c0_loop(Rng& rng, const std::vector<Point2>& v, const Rational& bulge, const Grid& grid) {
  std::vector<BezierCurve> loop;
  for (std::size_t k = 0; k < v.size(); ++k)
    loop.push_back(bulged_curve(rng, v[k], v[(k + 1) % v.size()], random_degree(rng), bulge, grid));
  return loop;
}

struct LoopShape {
  Point2 c;
  Rational R, rmin, bulge;
  int m = 3, spikes = 0;
};

// Draws until `accept(loop)` holds (the loop alone, or with its neighbours).
template <class Accept>
std::vector<BezierCurve> draw_loop(Rng& rng, Kind kind, const LoopShape& s, const Grid& grid, int& redraws,
                                   const Accept& accept) {
  for (int attempt = 0; attempt < kMaxRedraws; ++attempt) {
    const std::vector<Point2> v = star_vertices(rng, s.c, s.R, s.m, s.rmin, s.spikes, grid);
    std::vector<BezierCurve> loop = kind == Kind::B ? c1_loop(rng, v, grid) : c0_loop(rng, v, s.bulge, grid);
    if (accept(loop)) return loop;
    ++redraws;
  }
  throw std::runtime_error("gen_dataset: no valid piece after " + std::to_string(kMaxRedraws) + " redraws");
}

bool valid_alone(const std::vector<BezierCurve>& c) { return domain_refusal(c, false).empty(); }

// Kinds A and B.
Instance loops_domain(Kind kind, int n, Rng& rng, const Grid& grid) {
  Instance inst;
  std::vector<BezierCurve> all;
  const bool a = kind == Kind::A;
  if (n < 24) {
    LoopShape s{Point2(0, 0), 4, a ? Rational(35, 100) : Rational(55, 100), Rational(a ? 25 : 0, 100), n,
                a ? static_cast<int>(rng.between(1, 2)) : 0};
    all = draw_loop(rng, kind, s, grid, inst.redraws, valid_alone);
  } else {
    const int m_out = std::clamp(n / 10, 8, 100);
    std::vector<int> holes;
    for (int rest = n - m_out; rest > 0;) {
      int m = static_cast<int>(rng.between(6, 14));
      if (rest - m < 6) m = rest;
      holes.push_back(m);
      rest -= m;
    }
    const int g = grid_side(holes.size());
    for (std::size_t i = 0; i < holes.size(); ++i) {
      LoopShape s{cell_center(i, g), 4, a ? Rational(1, 2) : Rational(3, 5), Rational(a ? 20 : 0, 100), holes[i],
                  a && rng.percent(30) ? 1 : 0};
      append(all, draw_loop(rng, kind, s, grid, inst.redraws, valid_alone));
    }
    // the outer loop: radii in [0.85, 1] * 10 g around the grid of half side 5 g
    LoopShape outer{Point2(0, 0), Rational(10 * g), Rational(85, 100), Rational(5, 100), m_out, 0};
    const std::vector<BezierCurve> holes_only = all;
    all.clear();
    draw_loop(rng, kind, outer, grid, inst.redraws, [&](const std::vector<BezierCurve>& loop) {
      if (!valid_alone(loop)) return false;
      all = loop;
      append(all, holes_only);
      return valid_alone(all);
    });
  }
  for (std::size_t i = 0; i < all.size(); ++i) inst.input.curves.push_back({static_cast<long long>(i), all[i], 0, 0});
  return inst;
}

// Kind C: open curves, each checked with the curves of the eight cells around it.
Instance isolated_curves(int n, Rng& rng, const Grid& grid) {
  Instance inst;
  const int g = grid_side(static_cast<std::size_t>(n));
  std::vector<BezierCurve> cell(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Point2 c = cell_center(static_cast<std::size_t>(i), g) + Point2(rng.milli(-1000, 1000), rng.milli(-1000, 1000));
    std::vector<BezierCurve> near;
    for (int j = 0; j < i; ++j)
      if (std::abs(j / g - i / g) <= 1 && std::abs(j % g - i % g) <= 1) near.push_back(cell[static_cast<std::size_t>(j)]);
    for (int attempt = 0;; ++attempt) {
      if (attempt == kMaxRedraws) throw std::runtime_error("gen_dataset: no valid isolated curve");
      cell[static_cast<std::size_t>(i)] = open_curve(rng, c, Rational(6), grid);
      near.push_back(cell[static_cast<std::size_t>(i)]);
      const bool ok = valid_alone(near);
      near.pop_back();
      if (ok) break;
      ++inst.redraws;
    }
  }
  for (int i = 0; i < n; ++i) inst.input.curves.push_back({i, cell[static_cast<std::size_t>(i)], 0, 0});
  return inst;
}

}  // namespace

Instance network_cells(int n, Rng& rng, const Grid& grid);  // datasets_network.cpp

Instance make_instance(Kind kind, int curves, std::uint64_t seed, const Grid& grid) {
  if (curves < 3) throw std::invalid_argument("gen_dataset: at least 3 curves");
  Rng rng(seed);
  Instance inst = kind == Kind::C ? isolated_curves(curves, rng, grid)
                  : kind == Kind::D ? network_cells(curves, rng, grid)
                                    : loops_domain(kind, curves, rng, grid);
  std::vector<BezierCurve> all;
  for (const auto& c : inst.input.curves) all.push_back(c.curve);
  // the whole instance, as it is written (D: geometry with all_faces, the rule on the side)
  if (const std::string why = domain_refusal(all, kind == Kind::D); !why.empty())
    throw std::logic_error("gen_dataset: an instance assembled from valid pieces is refused: " + why);
  if (kind == Kind::D) inst.default_rule_refusal = domain_refusal(all, false);
  return inst;
}

Rational coordinate_bound(Kind kind, int curves) {
  const std::size_t n = static_cast<std::size_t>(std::max(curves, 3));
  switch (kind) {
    case Kind::A:
    case Kind::B: return n < 24 ? Rational(10) : Rational(12 * grid_side(n / 6 + 1) + 10);
    case Kind::C: return Rational(5 * grid_side(n) + 8);
    case Kind::D: return Rational(5 * grid_side(n / 8 + 1) + 6);
  }
  return Rational(1000);
}

}  // namespace certmesh::datasets
