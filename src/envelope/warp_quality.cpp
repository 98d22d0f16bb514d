#include "certmesh/envelope/warp_quality.hpp"

#include "certmesh/bezier/jacobian.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/bezier/triangle_product.hpp"
#include "certmesh/bezier/triangle_subdivision.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"

#include <algorithm>
#include <queue>
#include <vector>

namespace certmesh::envelope {

namespace {

using Net = BernsteinTriangle<Rational>;

struct Piece {
  Net n;  // numerator N
  Net d;  // det X
  int depth = 0;
};

bool is_corner_index(const Net& p, std::size_t idx) {
  for (int l = 0; l < 3; ++l)
    if (triangle_corner_index(p.degree, l) == idx) return true;
  return false;
}

enum class Verdict { Holds, Fails, Split };

// Termwise decision on one piece for the bound c = mu det E (see header).
Verdict decide(const Piece& p, const Rational& c) {
  bool holds = true;
  for (std::size_t k = 0; k < p.n.net.size(); ++k) {
    const bool ok = p.d.net[k].sign() > 0 && p.n.net[k] <= c * p.d.net[k];
    if (ok) continue;
    // Corner coefficients are exact values of the polynomials: a counterexample.
    if (is_corner_index(p.n, k)) return Verdict::Fails;
    holds = false;
  }
  return holds ? Verdict::Holds : Verdict::Split;
}

std::array<Piece, 4> split(const Piece& p) {
  auto ns = midpoint_split(p.n);
  auto ds = midpoint_split(p.d);
  std::array<Piece, 4> out;
  for (std::size_t l = 0; l < 4; ++l) out[l] = {std::move(ns[l]), std::move(ds[l]), p.depth + 1};
  return out;
}

// Smallest c with N <= c det X termwise (nullopt unless every det coefficient is > 0).
std::optional<Rational> termwise_ratio(const Piece& p) {
  Rational worst(0);
  for (std::size_t k = 0; k < p.n.net.size(); ++k) {
    if (p.d.net[k].sign() <= 0) return std::nullopt;
    worst = std::max(worst, p.n.net[k] / p.d.net[k]);
  }
  return worst;
}

}  // namespace

DomainMetric domain_metric(const std::array<Point2, 3>& domain) {
  const Point2 e1 = domain[0] - domain[2];
  const Point2 e2 = domain[1] - domain[2];
  return {dot(e1, e1), dot(e1, e2), dot(e2, e2)};
}

BernsteinTriangle<Rational> mips_numerator_net(const BezierTriangle& g, const DomainMetric& metric) {
  const BezierTriangle xu = derivative_u(g);
  const BezierTriangle xv = derivative_v(g);
  struct Pair {
    const Point2* u;
    const Point2* v;
  };
  BernsteinTriangle<Pair> uv{xu.degree, {}};
  uv.net.reserve(xu.net.size());
  for (std::size_t r = 0; r < xu.net.size(); ++r) uv.net.push_back({&xu.net[r], &xv.net[r]});
  // Summing over all ordered pairs (r, s) symmetrises the mixed term.
  return bernstein_product(uv, uv, [&](const Pair& a, const Pair& b) {
    return metric.e2e2 * dot(*a.u, *b.u) - metric.e1e2 * (dot(*a.u, *b.v) + dot(*a.v, *b.u)) +
           metric.e1e1 * dot(*a.v, *b.v);
  });
}

WarpMipsNets warp_mips_nets(const BezierTriangle& g, const std::array<Point2, 3>& domain) {
  require_triangle_net(g, "warp_mips_nets");
  if (g.degree < 1) throw InputError("warp_mips_nets: a degree-0 map has no Jacobian");
  const Rational det_e = cross(domain[0] - domain[2], domain[1] - domain[2]);
  if (det_e.sign() <= 0) throw InputError("warp_mips_nets: the domain triangle is not counter-clockwise");
  return {mips_numerator_net(g, domain_metric(domain)), jacobian_polynomials(g).det, det_e};
}

std::optional<Rational> warp_mips_at(const BezierTriangle& g, const std::array<Point2, 3>& domain,
                                     const Bary& u) {
  const WarpMipsNets nets = warp_mips_nets(g, domain);
  const Rational d = evaluate(nets.det_x, u);
  if (d.sign() <= 0) return std::nullopt;
  return evaluate(nets.numerator, u) / (nets.det_e * d);
}

Certainty warp_mips_at_most(const BezierTriangle& g, const std::array<Point2, 3>& domain,
                            const Rational& mu, int depth) {
  WarpMipsNets nets = warp_mips_nets(g, domain);
  const Rational c = mu * nets.det_e;
  std::vector<Piece> todo;
  todo.push_back({std::move(nets.numerator), std::move(nets.det_x), 0});
  bool undecided = false;
  while (!todo.empty()) {
    Piece p = std::move(todo.back());
    todo.pop_back();
    const Verdict v = decide(p, c);
    if (v == Verdict::Fails) return Certainty::Fails;
    if (v == Verdict::Holds) continue;
    if (p.depth >= depth) {
      undecided = true;  // keep looking: another piece may still give an exact Fails
      continue;
    }
    for (Piece& child : split(p)) todo.push_back(std::move(child));
  }
  return undecided ? Certainty::Undecided : Certainty::Holds;
}

std::optional<Rational> warp_mips_upper(const BezierTriangle& g, const std::array<Point2, 3>& domain,
                                        int depth) {
  WarpMipsNets nets = warp_mips_nets(g, domain);
  struct Ranked {
    Rational bound;  // +infinity encoded by positive = false
    bool finite;
    Piece piece;
  };
  const auto worse = [](const Ranked& a, const Ranked& b) {  // max-heap on the bound
    if (a.finite != b.finite) return a.finite;
    return a.finite && a.bound < b.bound;
  };
  std::priority_queue<Ranked, std::vector<Ranked>, decltype(worse)> heap(worse);
  const auto push = [&](Piece p) {
    const auto r = termwise_ratio(p);
    heap.push({r ? *r : Rational(0), r.has_value(), std::move(p)});
  };
  // Exact values at the corners of the pieces give a lower bound of the true maximum.
  Rational lower(0);
  const auto note_corners = [&](const Piece& p) {
    for (int l = 0; l < 3; ++l) {
      const std::size_t k = triangle_corner_index(p.n.degree, l);
      if (p.d.net[k].sign() > 0) lower = std::max(lower, p.n.net[k] / p.d.net[k]);
    }
  };
  Piece root{std::move(nets.numerator), std::move(nets.det_x), 0};
  note_corners(root);
  push(std::move(root));
  // Refine the worst piece until it is within 2^-12 of the lower bound, at its depth
  // limit, or a budget of splits is spent (keeps the statistics cheap).
  const int budget = 16 * std::max(depth, 1);
  for (int splits = 0; splits < budget; ++splits) {
    const Ranked& top = heap.top();
    if (top.finite && top.bound <= lower * Rational(4097, 4096)) break;
    if (top.piece.depth >= depth) break;
    Piece p = top.piece;
    heap.pop();
    for (Piece& child : split(p)) {
      note_corners(child);
      push(std::move(child));
    }
  }
  if (!heap.top().finite) return std::nullopt;
  const Rational bound = heap.top().bound / nets.det_e;
  const long m = 40;  // round up: short numbers in the statistics
  return Rational(ceil_to_integer(bound * power_of_two(m))) * power_of_two(-m);
}

}  // namespace certmesh::envelope
