// bezier/barycentric_extension.hpp. The equilateral grid is handled in lattice
// coordinates (j, k) over the basis e1 = (1, 0), e2 = (1/2, sqrt3/2): there
//     2 dot(a, b) = 2 a1 b1 + a1 b2 + a2 b1 + 2 a2 b2   and   cross(a, b) = (sqrt3/2) det(a, b),
// so cot = dot / |cross| = (1/sqrt3) * (2 dot) / |det|, and the common 1/sqrt3 drops out
// when the weights are normalised.
#include "certmesh/bezier/barycentric_extension.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"

#include <map>
#include <memory>
#include <mutex>
#include <sstream>

namespace certmesh {

namespace {

struct Lattice {
  Integer a, b;
};

Lattice minus(const Lattice& p, const Lattice& q) { return {p.a - q.a, p.b - q.b}; }

// sqrt3 * cot of the angle at `at` between the rays to p and q.
Rational scaled_cot(const Lattice& at, const Lattice& p, const Lattice& q) {
  const Lattice u = minus(p, at), v = minus(q, at);
  const Integer twice_dot = 2 * u.a * v.a + u.a * v.b + u.b * v.a + 2 * u.b * v.b;
  Integer det = u.a * v.b - u.b * v.a;
  if (det < 0) det = -det;
  return Rational(twice_dot, det);
}

// Weights of one inner point: as Rationals, and over their common denominator (the
// extension's sums are formed on integers).
struct InnerWeights {
  std::vector<Rational> w;
  CommonDenominator over_common;
};
// Weights of all inner points of degree n, by storage index of the inner point.
using WeightTable = std::map<std::pair<int, int>, InnerWeights>;

std::unique_ptr<WeightTable> build_weights(int n) {
  auto table = std::make_unique<WeightTable>();
  const int m = 3 * n;
  std::vector<Lattice> poly;
  for (int t = 0; t < m; ++t) {
    const auto idx = outer_multi_index(n, t);
    poly.push_back({Integer(idx[1]), Integer(idx[2])});
  }
  for (int i = 1; i < n; ++i)
    for (int j = 1; i + j < n; ++j) {
      const Lattice x{Integer(j), Integer(n - i - j)};
      std::vector<Rational> w(static_cast<std::size_t>(m));
      Rational sum = 0;
      for (int t = 0; t < m; ++t) {
        const Lattice& prev = poly[static_cast<std::size_t>((t + m - 1) % m)];
        const Lattice& cur = poly[static_cast<std::size_t>(t)];
        const Lattice& next = poly[static_cast<std::size_t>((t + 1) % m)];
        w[static_cast<std::size_t>(t)] = scaled_cot(prev, x, cur) + scaled_cot(next, x, cur);
        sum += w[static_cast<std::size_t>(t)];
      }
      for (Rational& v : w) v /= sum;
      std::vector<const Rational*> refs;
      for (const Rational& v : w) refs.push_back(&v);
      CommonDenominator over_common = common_denominator_of(refs);
      (*table)[{i, j}] = InnerWeights{std::move(w), std::move(over_common)};
    }
  return table;
}

void require_outer(int n, const std::vector<Point2>& outer, const char* what) {
  if (n < 1) throw InputError(std::string(what) + ": degree " + std::to_string(n) + " is below 1");
  if (outer.size() != static_cast<std::size_t>(3 * n))
    throw InputError(std::string(what) + ": degree " + std::to_string(n) + " needs " + std::to_string(3 * n) +
                     " outer control points, got " + std::to_string(outer.size()));
}

// The net with the outer points placed, inner points left at zero.
BezierTriangle with_outer(int n, const std::vector<Point2>& outer) {
  BezierTriangle p{n, std::vector<Point2>(triangle_net_size(n))};
  for (int t = 0; t < 3 * n; ++t) {
    const auto idx = outer_multi_index(n, t);
    p.at(idx[0], idx[1], idx[2]) = outer[static_cast<std::size_t>(t)];
  }
  return p;
}

}  // namespace

std::array<int, 3> outer_multi_index(int n, int m) {
  if (n < 1 || m < 0 || m >= 3 * n)
    throw InputError("outer_multi_index: position " + std::to_string(m) + " is not an outer position of degree " +
                     std::to_string(n));
  const int edge = m / n, t = m % n;
  if (edge == 0) return {n - t, t, 0};
  if (edge == 1) return {0, n - t, t};
  return {t, 0, n - t};
}

namespace {

const InnerWeights& inner_weights(int n, int i, int j) {
  if (n < 3 || i < 1 || j < 1 || n - i - j < 1)
    throw InputError("cotan_weights: (" + std::to_string(i) + ", " + std::to_string(j) +
                     ") is not an inner control point of degree " + std::to_string(n));
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<WeightTable>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[n];
  if (!slot) slot = build_weights(n);
  return slot->at({i, j});
}

}  // namespace

const std::vector<Rational>& cotan_weights(int n, int i, int j) { return inner_weights(n, i, j).w; }

BezierTriangle barycentric_extension(int n, const std::vector<Point2>& outer) {
  require_outer(n, outer, "barycentric_extension");
  BezierTriangle p = with_outer(n, outer);
  if (n < 3) return p;  // no inner points
  // sum_t (u_t / U) (X_t / D) over the weights' and the coordinates' common denominators:
  // integer products, one reduction per coordinate
  std::vector<const Rational*> xs, ys;
  for (const Point2& q : outer) {
    xs.push_back(&q.x);
    ys.push_back(&q.y);
  }
  const CommonDenominator cx = common_denominator_of(xs), cy = common_denominator_of(ys);
  Integer sx, sy;
  for (int i = 1; i < n; ++i)
    for (int j = 1; i + j < n; ++j) {
      const CommonDenominator& u = inner_weights(n, i, j).over_common;
      sx = 0;
      sy = 0;
      for (std::size_t t = 0; t < outer.size(); ++t) {
        if (u.num[t].is_zero()) continue;
        mpz_addmul(sx.backend().data(), u.num[t].backend().data(), cx.num[t].backend().data());
        mpz_addmul(sy.backend().data(), u.num[t].backend().data(), cy.num[t].backend().data());
      }
      p.at(i, j, n - i - j) = Point2(Rational(sx, u.den * cx.den), Rational(sy, u.den * cy.den));
    }
  return p;
}

BezierTriangle from_edges(const BezierCurve& e0, const BezierCurve& e1, const BezierCurve& e2) {
  const BezierCurve* edges[3] = {&e0, &e1, &e2};
  int n = 1;
  for (int l = 0; l < 3; ++l) {
    require_poles(*edges[l], 2, "from_edges");
    n = std::max(n, edges[l]->degree());
  }
  for (int l = 0; l < 3; ++l)
    if (edges[l]->back() != edges[(l + 1) % 3]->front()) {
      std::ostringstream msg;
      msg << "from_edges: edge " << l << " ends at " << edges[l]->back() << " but edge " << (l + 1) % 3
          << " starts at " << edges[(l + 1) % 3]->front();
      throw InputError(msg.str());
    }
  std::vector<Point2> outer;
  outer.reserve(static_cast<std::size_t>(3 * n));
  for (int l = 0; l < 3; ++l) {
    if (edges[l]->degree() == n) {
      outer.insert(outer.end(), edges[l]->poles.begin(), edges[l]->poles.end() - 1);
      continue;
    }
    const BezierCurve e = elevate(*edges[l], n);
    outer.insert(outer.end(), e.poles.begin(), e.poles.end() - 1);
  }
  return barycentric_extension(n, outer);
}

BezierTriangle corner_average_extension(int n, const std::vector<Point2>& outer) {
  require_outer(n, outer, "corner_average_extension");
  BezierTriangle p = with_outer(n, outer);
  const Point2& v0 = p.at(n, 0, 0);
  const Point2& v1 = p.at(0, n, 0);
  const Point2& v2 = p.at(0, 0, n);
  const Rational inv(1, n);
  for (int i = 1; i < n; ++i)
    for (int j = 1; i + j < n; ++j) {
      const int k = n - i - j;
      p.at(i, j, k) = Rational(i) * inv * v0 + Rational(j) * inv * v1 + Rational(k) * inv * v2;
    }
  return p;
}

std::vector<Point2> outer_control_points(const BezierTriangle& p) {
  if (p.degree < 1 || p.net.size() != triangle_net_size(p.degree))
    throw InputError("outer_control_points: not a Bézier triangle of degree >= 1");
  std::vector<Point2> outer;
  for (int t = 0; t < 3 * p.degree; ++t) {
    const auto idx = outer_multi_index(p.degree, t);
    outer.push_back(p.at(idx[0], idx[1], idx[2]));
  }
  return outer;
}

}  // namespace certmesh
