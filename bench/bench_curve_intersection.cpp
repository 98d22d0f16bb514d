// Benchmark of the exact curve tests the mesher runs for all curve pairs: intersect() on
// typical configurations (far apart, near but disjoint, shared end point, crossing,
// line tangency), self_intersection() and regularity(), on cubic curves with small
// rational coordinates. Prints integer microseconds per call (std::chrono); a program,
// never a test.
#include "certmesh/bezier/curve_intersection.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_regularity.hpp"

#include <chrono>
#include <cstdio>
#include <functional>
#include <random>

using namespace certmesh;

namespace {

Point2 P(long x, long y) { return Point2(Rational(x), Rational(y)); }

BezierCurve random_cubic(std::mt19937& rng, long dx) {
  std::uniform_int_distribution<int> num(-40, 40), den(1, 16);
  std::vector<Point2> poles;
  for (int i = 0; i < 4; ++i)
    poles.emplace_back(Rational(num(rng), den(rng)) + dx, Rational(num(rng), den(rng)));
  return BezierCurve(poles);
}

long long time_us(const std::function<int()>& op, int& sink) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  long calls = 0;
  while (clock::now() - start < std::chrono::milliseconds(400)) {
    sink += op();
    ++calls;
  }
  const auto us = std::chrono::duration_cast<std::chrono::microseconds>(clock::now() - start).count();
  return static_cast<long long>(us) / calls;
}

}  // namespace

int main() {
  std::mt19937 rng(2026);
  int sink = 0;
  const BezierCurve arch({P(0, 0), P(1, 2), P(3, 2), P(4, 0)});
  const BezierCurve next({P(4, 0), P(5, -2), P(7, -1), P(8, 0)});
  const BezierCurve under({P(0, -1), P(1, 1), P(3, 1), P(4, -1)});
  const BezierCurve line({P(-1, 1), P(5, 1)});
  const BezierCurve bowl({P(0, 1), P(1, -1), P(2, 1)});
  const BezierCurve flat({P(-2, 0), P(3, 0)});
  const BezierCurve loop({P(-1, 0), P(3, 3), P(-3, 3), P(1, 0)});
  std::vector<BezierCurve> random_far, random_near;
  for (int i = 0; i < 64; ++i) random_far.push_back(random_cubic(rng, (i % 2) * 100));
  for (int i = 0; i < 64; ++i) random_near.push_back(random_cubic(rng, 0));
  std::size_t k = 0;
  struct Case {
    const char* name;
    std::function<int()> op;
  };
  const Case cases[] = {
      {"intersect far apart (random cubics, boxes)", [&] { k = (k + 2) % 64; return static_cast<int>(intersect(random_far[k], random_far[k + 1]).kind); }},
      {"intersect random cubic pairs (overlapping boxes)", [&] { k = (k + 2) % 64; return static_cast<int>(intersect(random_near[k], random_near[k + 1], 16).kind); }},
      {"intersect near, disjoint (nested arches)", [&] { return static_cast<int>(intersect(arch, under).kind); }},
      {"intersect shared end point (joint)", [&] { return static_cast<int>(intersect(arch, next).kind); }},
      {"intersect line crossing cubic", [&] { return static_cast<int>(intersect(arch, line).kind); }},
      {"intersect cubic crossing cubic", [&] { return static_cast<int>(intersect(arch, BezierCurve({P(0, 2), P(1, 0), P(3, 0), P(4, 2)})).kind); }},
      {"intersect line tangent to parabola (exact path)", [&] { return static_cast<int>(intersect(bowl, flat).kind); }},
      {"self_intersection loop cubic", [&] { return static_cast<int>(self_intersection(loop).kind); }},
      {"self_intersection simple arch", [&] { return static_cast<int>(self_intersection(arch).kind); }},
      {"regularity random cubic", [&] { k = (k + 1) % 64; return static_cast<int>(regularity(random_near[k]).status); }},
  };
  for (const Case& c : cases) std::printf("%-52s %8lld us/call\n", c.name, time_us(c.op, sink));
  std::printf("(checksum %d)\n", sink);
  return 0;
}
