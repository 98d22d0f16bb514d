// Bounding boxes and their overlapping pairs (geom/bounding_box.hpp).
#include "certmesh/geom/bounding_box.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"

#include <algorithm>
#include <array>
#include <map>

namespace certmesh {

BoundingBox bounding_box(const std::vector<Point2>& points) {
  if (points.empty()) throw InputError("bounding_box: empty point list");
  BoundingBox box{points.front(), points.front()};
  for (const Point2& p : points) {
    if (p.x < box.lo.x) box.lo.x = p.x;
    if (p.y < box.lo.y) box.lo.y = p.y;
    if (p.x > box.hi.x) box.hi.x = p.x;
    if (p.y > box.hi.y) box.hi.y = p.y;
  }
  return box;
}

bool boxes_disjoint(const BoundingBox& a, const BoundingBox& b) {
  return a.hi.x < b.lo.x || b.hi.x < a.lo.x || a.hi.y < b.lo.y || b.hi.y < a.lo.y;
}

BoundingBox grown(const BoundingBox& b, const Rational& d) {
  return {Point2(b.lo.x - d, b.lo.y - d), Point2(b.hi.x + d, b.hi.y + d)};
}

Rational squared_distance(const BoundingBox& a, const BoundingBox& b) {
  auto gap = [](const Rational& lo1, const Rational& hi1, const Rational& lo2, const Rational& hi2) {
    return lo2 > hi1 ? Rational(lo2 - hi1) : lo1 > hi2 ? Rational(lo1 - hi2) : Rational(0);
  };
  const Rational dx = gap(a.lo.x, a.hi.x, b.lo.x, b.hi.x), dy = gap(a.lo.y, a.hi.y, b.lo.y, b.hi.y);
  return dx * dx + dy * dy;
}

namespace {

using Cell = std::pair<long long, long long>;
using Grids = std::map<int, std::map<Cell, std::vector<std::size_t>>>;  // level -> cell -> boxes

// Box corners as integers in units of 2^-kUnitBits of the finest cell, so that cells of
// every level are shifts and most disjoint pairs separate on integers (cells_apart); far
// apart scales (more than 2^60 units) coarsen the unit instead of overflowing.
constexpr int kUnitBits = 16;
struct GridFrame {
  std::vector<int> level;
  std::vector<std::array<long long, 4>> base;  // lo.x, lo.y, hi.x, hi.y
  int finest = 0;  // level of the finest cell
  int unit = 0;    // the unit is 2^unit, unit <= finest
};

GridFrame grid_frame(const std::vector<BoundingBox>& boxes) {
  const std::size_t n = boxes.size();
  GridFrame f;
  f.level.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Rational size = std::max(boxes[i].hi.x - boxes[i].lo.x, boxes[i].hi.y - boxes[i].lo.y);
    f.level[i] = size > 0 ? floor_log2(size) + 1 : 0;
    f.finest = i == 0 ? f.level[i] : std::min(f.finest, f.level[i]);
  }
  f.unit = f.finest - kUnitBits;
  std::vector<std::array<Integer, 4>> units(n);
  std::size_t widest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const BoundingBox& b = boxes[i];
    units[i] = {floor_times_power_of_two(b.lo.x, -f.unit), floor_times_power_of_two(b.lo.y, -f.unit),
                floor_times_power_of_two(b.hi.x, -f.unit), floor_times_power_of_two(b.hi.y, -f.unit)};
    for (const Integer& u : units[i]) widest = std::max(widest, bit_length(u));
  }
  const int excess = std::max(0, static_cast<int>(widest) - 60);
  f.base.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 4; ++k) {
      Integer& u = units[i][k];
      if (excess > 0) mpz_fdiv_q_2exp(u.backend().data(), u.backend().data(), static_cast<mp_bitcnt_t>(excess));
      f.base[i][k] = mpz_get_si(u.backend().data());  // fits: at most 60 bits
    }
  f.unit += excess;
  f.finest = std::max(f.finest, f.unit);
  return f;
}

template <class F>
void for_cells(const GridFrame& f, std::size_t i, int lev, F&& visit) {
  const int shift = std::max(0, lev - f.unit);
  const auto& b = f.base[i];
  for (long long x = b[0] >> shift; x <= b[2] >> shift; ++x)
    for (long long y = b[1] >> shift; y <= b[3] >> shift; ++y) visit(Cell{x, y});
}

// Disjoint already by the units: base is a floor of the coordinate over one positive
// unit, so base hi < base lo of the other means hi < lo; the exact test of
// boxes_disjoint (Rational comparisons, costly for the large denominators of apexes) is
// left for the pairs this cannot separate.
bool cells_apart(const GridFrame& f, std::size_t i, std::size_t j) {
  const auto &a = f.base[i], &b = f.base[j];
  return a[2] < b[0] || b[2] < a[0] || a[3] < b[1] || b[3] < a[1];
}

// Not disjoint already by the units: base lo < base hi of the other means lo < hi (lo <
// floor(lo) + 1 <= floor(hi) <= hi), on both axes both ways.
bool cells_overlap(const GridFrame& f, std::size_t i, std::size_t j) {
  const auto &a = f.base[i], &b = f.base[j];
  return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(const std::vector<BoundingBox>& boxes,
                                                                   const std::vector<bool>& old) {
  const std::size_t n = boxes.size();
  if (n == 0) return {};
  const GridFrame f = grid_frame(boxes);
  auto level_of = [&](std::size_t i) { return std::max(f.level[i], f.finest); };
  Grids all, fresh;  // every box / the boxes not old, each at its level
  for (std::size_t i = 0; i < n; ++i) {
    const int lev = level_of(i);
    for_cells(f, i, lev, [&](const Cell& c) { all[lev][c].push_back(i); });
    if (!old[i]) for_cells(f, i, lev, [&](const Cell& c) { fresh[lev][c].push_back(i); });
  }
  std::vector<std::pair<std::size_t, std::size_t>> out;
  auto query = [&](std::size_t i, const Grids& grids) {
    for (auto it = grids.lower_bound(level_of(i)); it != grids.end(); ++it)
      for_cells(f, i, it->first, [&](const Cell& c) {
        const auto cell = it->second.find(c);
        if (cell == it->second.end()) return;
        for (std::size_t j : cell->second)
          if (j != i && !(old[i] && old[j]) && !cells_apart(f, i, j) &&
              (cells_overlap(f, i, j) || !boxes_disjoint(boxes[i], boxes[j])))
            out.push_back({std::min(i, j), std::max(i, j)});
      });
  };
  // a pair is found from its finer box: new boxes look among all, old ones among the new
  for (std::size_t i = 0; i < n; ++i) query(i, old[i] ? fresh : all);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace certmesh
