// bench_certify — cost of the certified quality tests (paper Sec. 5.2.1) per element.
//
// For degrees 2..6: warp-map-like Bézier triangles (barycentric extension of slightly
// curved edges of a near-equilateral triangle, dyadic coordinates as the mesher produces
// them). Reports microseconds per operation:
//   nets      det J and Q coefficient nets (integer_jacobian_nets)
//   sj        scaled_jacobian_at_least(nets, 1/2)      (nets given)
//   mips      mips_at_most(nets, 5)                     (nets given)
//   both      nets + sj + mips from the map (what the mesher pays per envelope triangle)
//   certify   certify_element (enclosures to 1e-3, as written to the output)
// Two data sets: small edge wiggles (the common case, holds at level 0) and large ones
// (some elements need subdivision or fail).
// Usage: bench_certify [elements-per-degree]   (default 200)
#include "certmesh/bezier/barycentric_extension.hpp"
#include "certmesh/quality/element_certificate.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace certmesh;

namespace {

std::vector<BezierTriangle> make_elements(int n, int count, int amplitude, std::mt19937& gen) {
  std::uniform_int_distribution<int> wiggle(-amplitude, amplitude);
  const Point2 corners[3] = {Point2(0, 0), Point2(64, 0), Point2(32, 55)};
  std::vector<BezierTriangle> out;
  for (int e = 0; e < count; ++e) {
    std::vector<Point2> outer;
    for (int l = 0; l < 3; ++l) {
      const Point2& a = corners[l];
      const Point2& b = corners[(l + 1) % 3];
      for (int t = 0; t < n; ++t) {
        Point2 p = a + Rational(t, n) * (b - a);
        if (t > 0) p += Point2(Rational(wiggle(gen), 4), Rational(wiggle(gen), 4));
        outer.push_back(p);
      }
    }
    out.push_back(barycentric_extension(n, outer));
  }
  return out;
}

// Best of 5 runs: the machine is shared, the minimum is the least disturbed run.
template <class F>
long long nanoseconds_per_op(int count, F f) {
  long long best = -1;
  for (int run = 0; run < 5; ++run) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i) f(i);
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count();
    if (best < 0 || ns < best) best = ns;
  }
  return best / count;
}

void print_us(long long ns) { std::printf(" %6lld.%01lld", ns / 1000, (ns % 1000) / 100); }

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 200;
  if (count < 1) return 2;
  std::mt19937 gen(2026);
  std::printf("microseconds per operation (%d elements per degree)\n", count);
  std::printf("deg     nets       sj     mips     both  certify   sj-holds mips-holds max-subnets\n");
  const Rational rho(1, 2), mu(5);
  for (int amplitude : {6, 40})
  for (int n = 2; n <= 6; ++n) {
    if (n == 2) std::printf("edge wiggle up to %d/4 (edge length 64)\n", amplitude);
    const std::vector<BezierTriangle> elements = make_elements(n, count, amplitude, gen);
    for (const BezierTriangle& e : elements) (void)integer_jacobian_nets(e);  // warm caches
    std::vector<IntegerJacobianNets> nets(elements.size());
    const long long t_nets = nanoseconds_per_op(count, [&](int i) { nets[i] = integer_jacobian_nets(elements[i]); });
    int sj_holds = 0, mips_holds = 0;
    std::size_t max_subnets = 0;
    for (int i = 0; i < count; ++i) {
      const CertifiedAnswer a = scaled_jacobian_at_least(nets[i], rho), b = mips_at_most(nets[i], mu);
      sj_holds += a.answer == Certainty::Holds;
      mips_holds += b.answer == Certainty::Holds;
      max_subnets = std::max({max_subnets, a.subnets, b.subnets});
    }
    const long long t_sj = nanoseconds_per_op(count, [&](int i) { (void)scaled_jacobian_at_least(nets[i], rho); });
    const long long t_mips = nanoseconds_per_op(count, [&](int i) { (void)mips_at_most(nets[i], mu); });
    const long long t_both = nanoseconds_per_op(count, [&](int i) {
      const IntegerJacobianNets j = integer_jacobian_nets(elements[i]);
      (void)scaled_jacobian_at_least(j, rho);
      (void)mips_at_most(j, mu);
    });
    const int certify_count = count < 20 ? count : 20;
    const long long t_cert = nanoseconds_per_op(certify_count, [&](int i) { (void)certify_element(nets[i]); });
    std::printf("%3d ", n);
    print_us(t_nets);
    print_us(t_sj);
    print_us(t_mips);
    print_us(t_both);
    print_us(t_cert);
    std::printf("   %8d %10d %11zu\n", sj_holds, mips_holds, max_subnets);
  }
  return 0;
}
