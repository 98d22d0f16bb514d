// Benchmark of `certmesh mesh`: per-step times of the whole pipeline on
// example1 (mu = 5, rho = 1/2) and on seeded random 10-curve C0 domains (mu = 10), like the
// paper's Table 2 (dataset A: random C0 domains). Prints one line per run; results are
// recorded in bench/README.md. Usage:
//   bench_mesh [PROJECT_ROOT] [RANDOM_DOMAINS] [HOLES] [NESTED] [THREADS] [DIGITS]
// (HOLES = N: also the N x N holes domains for 4, 8, ... up to N, mu = 5; NESTED = K: k
// concentric squares for k = 25, 50, ... up to K; THREADS: MeshOptions::threads, default 1;
// DIGITS = 1: every random domain also with its control points rounded to 3 decimals and
// to 17 significant digits, what floating-point exporters write). With CERTMESH_BENCH_INPUTS=DIR
// in the environment, each input is also written as DIR/SOURCE_NAME.json (curve JSON), so that
// `certmesh mesh` outputs can be compared byte for byte across builds.
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/gmp_pool.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/pipeline/mesher.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

using namespace certmesh;

namespace {

// A star-shaped C0 domain: 10 cubic curves between points at radius 3..5 around the origin,
// inner control points pushed in or out by up to 40% of the chord; corners are whatever the
// tangents make (random, including sharp ones).
CurveInput random_domain(unsigned seed) {
  std::mt19937 rng(seed);
  auto uniform = [&](int lo, int hi) { return Rational(lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1)), 100); };
  // rational points on the circle via t -> ((1-t^2)/(1+t^2), 2t/(1+t^2)), t = tan(angle/2)
  const int n = 10;
  std::vector<Point2> corners;
  for (int k = 0; k < n; ++k) {
    // angles 2 pi k / n approximated by rational tangents of the half angle (fixed table
    // of tan(pi k / 10) to 3 decimals for k = 0..9, negative half for the lower circle)
    static const int tan_milli[10] = {0, 325, 727, 1376, 3078, -3078, -1376, -727, -325, 0};
    const Rational t = k == 5 ? Rational(0) : Rational(tan_milli[k], 1000);
    Point2 unit = k == 5 ? Point2(Rational(-1), Rational(0))
                         : Point2((1 - t * t) / (1 + t * t), 2 * t / (1 + t * t));
    if (k == 0) unit = Point2(Rational(1), Rational(0));
    corners.push_back(uniform(300, 500) * unit);
  }
  CurveInput in;
  in.source_name = "random-" + std::to_string(seed);
  for (int k = 0; k < n; ++k) {
    const Point2& a = corners[k];
    const Point2& b = corners[(k + 1) % n];
    const Point2 d = b - a;
    const Point2 normal(-d.y, d.x);
    const Point2 p1 = a + Rational(1, 3) * d + (uniform(-40, 40) / 1) * normal;
    const Point2 p2 = a + Rational(2, 3) * d + (uniform(-40, 40) / 1) * normal;
    InputCurve c;
    c.id = k;
    c.curve = BezierCurve({a, p1, p2, b});
    in.curves.push_back(std::move(c));
  }
  return in;
}

// Scaling: the square [0, 2N]^2 with N x N round holes of radius 1/2 (4 cubic quarter arcs
// each, handle 5523/10000 of the radius), 4 N^2 + 4 curves.
CurveInput holes_domain(int n) {
  CurveInput in;
  in.source_name = "holes-" + std::to_string(n);
  const Rational side(2 * n);
  const std::array<Point2, 4> sq{Point2(0, 0), Point2(side, 0), Point2(side, side), Point2(0, side)};
  for (int k = 0; k < 4; ++k) in.curves.push_back({k, BezierCurve({sq[k], sq[(k + 1) % 4]}), 0});
  const Rational r(1, 2), h = Rational(5523, 10000) * r;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Point2 c(2 * i + 1, 2 * j + 1);
      // quarter k runs CCW from direction e_k to e_(k+1)
      const std::array<Point2, 4> e{Point2(1, 0), Point2(0, 1), Point2(-1, 0), Point2(0, -1)};
      for (int k = 0; k < 4; ++k) {
        const Point2& u = e[k];
        const Point2& v = e[(k + 1) % 4];
        in.curves.push_back({static_cast<long long>(in.curves.size()),
                             BezierCurve({c + r * u, c + r * u + h * v, c + r * v + h * u, c + r * v}), 0});
      }
    }
  return in;
}

// Long close boundaries: k concentric squares 1 apart (sides 2, 4, ..., 2k), 4k curves.
CurveInput nested_squares(int k) {
  CurveInput in;
  in.source_name = "nested-" + std::to_string(k);
  for (int s = 1; s <= k; ++s) {
    const Rational a(-s), b(s);
    const std::array<Point2, 4> c{Point2(a, a), Point2(b, a), Point2(b, b), Point2(a, b)};
    for (int e = 0; e < 4; ++e)
      in.curves.push_back({static_cast<long long>(in.curves.size()), BezierCurve({c[e], c[(e + 1) % 4]}), 0});
  }
  return in;
}

// x rounded to 3 decimals (half up).
Rational three_decimals(const Rational& x) {
  const Rational y = x * 1000 + Rational(1, 2);
  Integer q = numerator_of(y) / denominator_of(y);  // truncates toward zero
  if (q * denominator_of(y) > numerator_of(y)) q -= 1;  // floor for negative y
  return Rational(q, Integer(1000));
}

// The domain with every control point coordinate replaced by round(coordinate).
CurveInput rounded(const CurveInput& in, Rational (*round)(const Rational&), const std::string& tag) {
  CurveInput out = in;
  out.source_name += tag;
  for (InputCurve& c : out.curves)
    for (Point2& p : c.curve.poles) p = Point2(round(p.x), round(p.y));
  return out;
}

Rational seventeen_digits(const Rational& x) { return x == 0 ? x : parse_rational(to_decimal(x, 17)); }

void report(const std::string& name, const pipeline::MeshOptions& opt, const CurveInput& in) {
  if (const char* dir = std::getenv("CERTMESH_BENCH_INPUTS")) {
    std::string file = in.source_name;
    std::replace(file.begin(), file.end(), '/', '_');
    std::ofstream out(std::string(dir) + "/" + file + ".json");
    io::write_curve_json(out, in);
  }
  try {
    const auto r = pipeline::mesh_curves(in, opt);
    const auto& s = r.stats;
    std::printf("%-22s mu %-3s elements %6zu  ms: validate %5lld  step1 %5lld  2a-d %6lld  2b %5lld  2e %6lld  3 cdt %5lld  3 refine %6lld  4 warp %6lld  total %6lld\n",
                name.c_str(), to_decimal(opt.mu, 4).c_str(), r.mesh.triangles.size(), s.ms.validate,
                s.ms.step1, s.ms.step2ad, s.ms.step2b, s.ms.step2e, s.ms.step3_cdt,
                s.ms.step3_refine, s.ms.step4_warp, s.ms.total);
  } catch (const std::exception& e) {
    std::printf("%-22s mu %-3s refused: %s\n", name.c_str(), to_decimal(opt.mu, 4).c_str(), e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  // As the certmesh command does (exact/gmp_pool.hpp); CERTMESH_BENCH_DEFAULT_ALLOCATOR=1 keeps
  // GMP's own allocator, for before/after comparisons in one build.
  if (std::getenv("CERTMESH_BENCH_DEFAULT_ALLOCATOR") == nullptr) install_gmp_pool();
  const std::string root = argc > 1 ? argv[1] : ".";
  const int randoms = argc > 2 ? std::stoi(argv[2]) : 10;
  const unsigned threads = argc > 5 ? static_cast<unsigned>(std::stoi(argv[5])) : 1;
  const bool digits = argc > 6 && std::string(argv[6]) == "1";
  const CurveInput ex1 = io::read_curve_json(root + "/test/data/bezier-guarding/example1.json");
  for (const Rational& mu : {Rational(5), Rational(10)}) {
    pipeline::MeshOptions opt;
    opt.threads = threads;
    opt.mu = mu;
    report("example1", opt, ex1);
  }
  for (int s = 1; s <= randoms; ++s) {
    pipeline::MeshOptions opt;
    opt.threads = threads;
    opt.mu = 10;
    const CurveInput in = random_domain(static_cast<unsigned>(s));
    report("random C0 #" + std::to_string(s), opt, in);
    if (!digits) continue;
    report("random C0 #" + std::to_string(s) + " d3", opt, rounded(in, three_decimals, "-d3"));
    report("random C0 #" + std::to_string(s) + " d17", opt, rounded(in, seventeen_digits, "-d17"));
  }
  const int holes = argc > 3 ? std::stoi(argv[3]) : 0;
  for (int n = 4; n <= holes; n *= 2) {
    pipeline::MeshOptions opt;
    opt.threads = threads;
    report("holes " + std::to_string(n) + "x" + std::to_string(n), opt, holes_domain(n));
  }
  const int nested = argc > 4 ? std::stoi(argv[4]) : 0;
  for (int k = 25; k <= nested; k *= 2) {
    pipeline::MeshOptions opt;
    opt.threads = threads;
    report("nested squares " + std::to_string(k), opt, nested_squares(k));
  }
  return 0;
}
