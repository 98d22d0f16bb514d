// Benchmark of step 2e (disjoint envelopes with margin, Sec. 5.2.2-5.2.3): the analogue of the
// paper's Table 1, which compares the bounding-volume (AABB tree) approach of Bézier Guarding
// with the paper's CDT approach on inputs of 10, 100 and 1,000 curves.
//
//   bench_disjoint [--mu M] [--rho R] IN.json ...
//
// Per input: steps 1-2 as the mesher runs them (pipeline/step2_loop.hpp), which gives the
// in-loop time of step 2e over all its passes (StepTimes::step2e); then, on the final envelope
// triangles, one full pass of our step 2e (grids of bounding boxes, src/pipeline/
// step2e_disjoint.cpp, fresh so not incremental) against one pass of the plain method:
// every pair of triangles whose grown bounding boxes meet, then the same box-distance filter
// and exact tests (envelope/overlap.hpp). The plain pass applies no exemption (exterior,
// cusps), so it may flag pairs that ours rightly exempts; both counts are printed. Times are
// integer nanoseconds of std::chrono::steady_clock, printed in milliseconds.
#include "certmesh/domain/prepare.hpp"
#include "certmesh/envelope/overlap.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/geom/bounding_box.hpp"
#include "certmesh/io/curve_json.hpp"
#include "envelope_triangles.hpp"
#include "mesh_params.hpp"
#include "step2_loop.hpp"
#include "step2e_disjoint.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>

using namespace certmesh;
using namespace certmesh::pipeline;

namespace {

using Clock = std::chrono::steady_clock;

long long ns_since(Clock::time_point t0) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count();
}

std::string ms(long long ns) {
  const std::string frac = std::to_string(ns / 1000 % 1000);
  return std::to_string(ns / 1000000) + "." + std::string(3 - frac.size(), '0') + frac;
}

bool share_a_vertex(const EnvelopeTriangleView& a, const EnvelopeTriangleView& b) {
  for (const Point2& p : a.v)
    for (const Point2& q : b.v)
      if (p == q) return true;
  return false;
}

// One pass of the plain method; returns the number of pairs that overlap or are too close.
std::size_t all_pairs_pass(const std::vector<EnvelopeTriangleView>& tris, const Rational& lambda,
                           std::size_t& box_hits) {
  std::vector<BoundingBox> boxes, tight;
  std::vector<Rational> longest2;
  for (const EnvelopeTriangleView& t : tris) {
    const BoundingBox b = bounding_box(std::vector<Point2>(t.v.begin(), t.v.end()));
    tight.push_back(b);
    longest2.push_back(std::max({squared_length(t.v[1] - t.v[0]), squared_length(t.v[2] - t.v[1]),
                                 squared_length(t.v[0] - t.v[2])}));
    boxes.push_back(grown(b, lambda * ((b.hi.x - b.lo.x) + (b.hi.y - b.lo.y))));
  }
  const Rational lambda2 = lambda * lambda;
  std::size_t flagged = 0;
  box_hits = 0;
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (std::size_t j = i + 1; j < tris.size(); ++j) {
      if (boxes_disjoint(boxes[i], boxes[j])) continue;
      ++box_hits;
      const Rational dx = std::max({Rational(0), tight[j].lo.x - tight[i].hi.x, tight[i].lo.x - tight[j].hi.x});
      const Rational dy = std::max({Rational(0), tight[j].lo.y - tight[i].hi.y, tight[i].lo.y - tight[j].hi.y});
      if (dx * dx + dy * dy >= lambda2 * std::min(longest2[i], longest2[j]) && (dx > 0 || dy > 0)) continue;
      const EnvelopeTriangleView &a = tris[i], &b = tris[j];
      const bool overlap = envelope::interiors_overlap(a.v, b.v);
      if (overlap || (!share_a_vertex(a, b) && envelope::closer_than_margin(a.v, a.on_curve, b.v, b.on_curve, lambda)))
        ++flagged;
    }
  return flagged;
}

}  // namespace

int main(int argc, char** argv) {
  MeshOptions options;
  options.rho = 0;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--mu" || a == "--rho") && i + 1 < argc) {
      (a == "--mu" ? options.mu : options.rho) = parse_rational(argv[++i]);
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) {
    std::cerr << "usage: bench_disjoint [--mu M] [--rho R] IN.json ...\n";
    return 2;
  }
  const MeshParams params = derive_params(options);
  std::cout << "input curves envelope_triangles in_loop_2e_ms iterations ours_pass_ms ours_flagged all_pairs_pass_ms "
               "all_pairs_box_hits all_pairs_flagged\n";
  for (const std::string& f : files) {
    try {
      const CurveInput input = io::read_curve_json(f);
      domain::PreparedDomain d = domain::prepare_domain(input, domain::DomainOptions{});
      RunObserver obs;
      EnvelopeSet set = construct_envelopes(d.net, d.sides, params, obs);
      const std::vector<EnvelopeTriangleView> tris = envelope_triangles(set);
      RefinementMarks marks;
      DisjointEnvelopes fresh(d.net, set, options.lambda, "bench");
      const std::size_t before = set.stats.fail_overlap;
      auto t0 = Clock::now();
      fresh.check(set, tris, marks, obs, options.threads);
      const long long ours = ns_since(t0);
      std::size_t box_hits = 0;
      t0 = Clock::now();
      const std::size_t plain_flagged = all_pairs_pass(tris, options.lambda, box_hits);
      const long long plain = ns_since(t0);
      std::cout << f << ' ' << input.curves.size() << ' ' << tris.size() << ' ' << obs.times().step2e << ' '
                << set.stats.iterations << ' ' << ms(ours) << ' ' << set.stats.fail_overlap - before << ' ' << ms(plain)
                << ' ' << box_hits << ' ' << plain_flagged << std::endl;
    } catch (const std::exception& e) {
      std::cout << f << " refused: " << e.what() << std::endl;
    }
  }
  return 0;
}
