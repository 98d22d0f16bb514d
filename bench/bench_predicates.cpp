// Benchmark of the exact geometric kernel: orient2d, incircle,
// triangle_all_angles_at_least and rounded_circumcenter on random points with integer
// coordinates of 30 and 200 bits, and on dyadic points (30-bit numerators over 2^20, the
// kind the grid rounding produces). Prints integer nanoseconds per call (std::chrono).
// Results are recorded in bench/README.md; this is a program, never a test.
#include "certmesh/geom/angle.hpp"
#include "certmesh/geom/circumcenter.hpp"
#include "certmesh/geom/predicates.hpp"

#include <chrono>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

using namespace certmesh;

namespace {

Integer random_integer(std::mt19937& rng, int bits) {
  Integer z = 0;
  for (int i = 0; i < bits; i += 16) z = z * 65536 + Integer(rng() & 0xffffu);
  z = z % (Integer(1) << bits);
  return (rng() & 1u) ? Integer(-z) : z;
}

std::vector<Point2> random_points(std::mt19937& rng, int bits, std::size_t n, const Rational& unit) {
  std::vector<Point2> pts;
  for (std::size_t i = 0; i < n; ++i) {
    const Rational x = Rational(random_integer(rng, bits)) * unit;
    pts.push_back({x, Rational(random_integer(rng, bits)) * unit});
  }
  return pts;
}

// Runs `op(i)` over i = 0, 1, ... until about 0.3 s have passed; returns ns per call.
long long time_ns_per_op(const std::function<long(std::size_t)>& op, std::size_t n, long& sink) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  std::size_t calls = 0;
  while (clock::now() - start < std::chrono::milliseconds(300)) {
    for (std::size_t i = 0; i < n; ++i) sink += op(i);
    calls += n;
  }
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(clock::now() - start).count();
  return static_cast<long long>(ns) / static_cast<long long>(calls);
}

}  // namespace

int main() {
  std::mt19937 rng(2026);
  long sink = 0;
  const std::size_t n = 1000;
  struct Kind {
    const char* name;
    int bits;
    Rational unit;
  };
  const Kind kinds[] = {{"int30", 30, Rational(1)},
                        {"int200", 200, Rational(1)},
                        {"dyadic30/2^20", 30, Rational(Integer(1), Integer(1) << 20)}};
  std::printf("%-32s %-14s %10s\n", "operation", "coordinates", "ns/op");
  for (const Kind& kind : kinds) {
    const std::vector<Point2> p = random_points(rng, kind.bits, n + 3, kind.unit);
    auto report = [&](const char* name, const std::function<long(std::size_t)>& op) {
      std::printf("%-32s %-14s %10lld\n", name, kind.name, time_ns_per_op(op, n, sink));
    };
    report("orient2d", [&](std::size_t i) { return orient2d(p[i], p[i + 1], p[i + 2]); });
    report("incircle", [&](std::size_t i) { return incircle(p[i], p[i + 1], p[i + 2], p[i + 3]); });
    report("triangle_all_angles_at_least", [&](std::size_t i) {
      return static_cast<long>(triangle_all_angles_at_least(p[i], p[i + 1], p[i + 2], kDefaultTanPhi));
    });
    report("rounded_circumcenter (k=20)", [&](std::size_t i) {
      if (orient2d(p[i], p[i + 1], p[i + 2]) == 0) return 0L;
      return rounded_circumcenter(p[i], p[i + 1], p[i + 2]).grid_exponent_m;
    });
  }
  std::printf("(checksum %ld)\n", sink);
  return 0;
}
