// Implementation of certmesh/io/lagrange_triangle.hpp.
#include "certmesh/io/lagrange_triangle.hpp"

#include <map>
#include <mutex>
#include <string>

#include "certmesh/bezier/bernstein.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/error.hpp"

namespace certmesh::io {
namespace {

void require_order(int n, const char* what) {
  if (n < 1 || n > kMaxLagrangeOrder)
    throw InputError(std::string(what) + ": Lagrange triangle order " + std::to_string(n) +
                     " is not supported (1.." + std::to_string(kMaxLagrangeOrder) + ")");
}

// Appends the nodes of the sub-triangle of order m whose multi-indices are all shifted by s.
void append_nodes(int m, int s, std::vector<std::array<int, 3>>& out) {
  if (m == 0) {
    out.push_back({s, s, s});
    return;
  }
  out.push_back({m + s, s, s});
  out.push_back({s, m + s, s});
  out.push_back({s, s, m + s});
  for (int t = 1; t < m; ++t) out.push_back({m - t + s, t + s, s});
  for (int t = 1; t < m; ++t) out.push_back({s, m - t + s, t + s});
  for (int t = 1; t < m; ++t) out.push_back({t + s, s, m - t + s});
  if (m >= 3) append_nodes(m - 3, s + 1, out);
}

using Matrix = std::vector<std::vector<Rational>>;

// Exact inverse of a square invertible matrix (Gauss-Jordan).
Matrix invert(Matrix m) {
  const std::size_t size = m.size();
  for (std::size_t p = 0; p < size; ++p) {
    m[p].resize(2 * size);
    m[p][size + p] = 1;
  }
  for (std::size_t col = 0; col < size; ++col) {
    std::size_t pivot = col;
    while (m[pivot][col] == 0) ++pivot;  // exists: the matrix is invertible
    std::swap(m[pivot], m[col]);
    const Rational inv = Rational(1) / m[col][col];
    for (Rational& v : m[col]) v *= inv;
    for (std::size_t r = 0; r < size; ++r) {
      if (r == col || m[r][col] == 0) continue;
      const Rational f = m[r][col];
      for (std::size_t c = col; c < 2 * size; ++c) m[r][c] -= f * m[col][c];
    }
  }
  Matrix inverse(size);
  for (std::size_t r = 0; r < size; ++r)
    inverse[r].assign(m[r].begin() + static_cast<std::ptrdiff_t>(size), m[r].end());
  return inverse;
}

// The multi-index (i, j, k) of each net position, in net storage order.
std::vector<std::array<int, 3>> net_multi_indices(int n) {
  std::vector<std::array<int, 3>> out;
  for (int i = n; i >= 0; --i)
    for (int j = n - i; j >= 0; --j) out.push_back({i, j, n - i - j});
  return out;
}

Integer power(int base, int e) {
  Integer r = 1;
  for (int t = 0; t < e; ++t) r *= base;
  return r;
}

// Collocation weights times n^n: W[p][q] = n^n B_q(x_p) = n!/(i!j!k!) a^i b^j c^k for node
// p = (a, b, c)/n (Gmsh order) and net position q = (i, j, k); integers, so that nodes are
// integer dot products over a common denominator (no gcd per term).
std::vector<std::vector<Integer>> scaled_collocation(int n) {
  const auto nodes = lagrange_node_order(n);
  const auto net = net_multi_indices(n);
  std::vector<std::vector<Integer>> w(nodes.size(), std::vector<Integer>(net.size()));
  for (std::size_t p = 0; p < nodes.size(); ++p)
    for (std::size_t q = 0; q < net.size(); ++q) {
      const auto& [i, j, k] = net[q];
      w[p][q] = binomial(n, i) * binomial(n - i, j) * power(nodes[p][0], i) * power(nodes[p][1], j) *
                power(nodes[p][2], k);
    }
  return w;
}

// Inverse of the collocation matrix C[p][q] = B_q(x_p): rows p in Gmsh node order, columns
// q in net storage order; C is invertible because equispaced points are unisolvent for
// polynomials of degree n.
Matrix inverse_collocation(int n) {
  const auto w = scaled_collocation(n);
  const Rational scale(power(n, n));
  Matrix c(w.size(), std::vector<Rational>(w.size()));
  for (std::size_t p = 0; p < w.size(); ++p)
    for (std::size_t q = 0; q < w.size(); ++q) c[p][q] = Rational(w[p][q]) / scale;
  return invert(std::move(c));
}

// The same for lines: C[p][q] = B_q(t_p), t_p in Gmsh line order, q = 0..n along the curve.
Matrix inverse_line_collocation(int n) {
  const std::vector<int> ts = lagrange_line_order(n);
  Matrix c(ts.size(), std::vector<Rational>(ts.size()));
  for (std::size_t p = 0; p < ts.size(); ++p)
    for (int q = 0; q <= n; ++q)
      c[p][static_cast<std::size_t>(q)] = Rational(binomial(n, q) * power(ts[p], q) * power(n - ts[p], n - q)) /
                                          Rational(power(n, n));
  return invert(std::move(c));
}

// Per-order tables, computed once (thread-safe); one cache per table function.
template <class Table, Table (*make)(int)>
const Table& cached(int n) {
  static std::mutex guard;
  static std::map<int, Table> cache;
  std::lock_guard<std::mutex> lock(guard);
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, make(n)).first;
  return it->second;
}

const Matrix& cached_inverse_collocation(int n) { return cached<Matrix, inverse_collocation>(n); }

// Exact products sum_q M[p][q] v_q for rational vectors v (any number of rows).
std::vector<Point2> apply(const Matrix& m, const std::vector<Point2>& v) {
  std::vector<Point2> out;
  for (const auto& row : m) {
    Point2 sum{Rational(0), Rational(0)};
    for (std::size_t q = 0; q < v.size(); ++q)
      if (row[q] != 0) sum = sum + row[q] * v[q];
    out.push_back(std::move(sum));
  }
  return out;
}

// Values at the Lagrange nodes (Gmsh/VTK order) of the scalar Bernstein polynomial of degree n
// whose coefficient q is coefficient(q), q < count: integer dot products with the scaled
// collocation weights over the coefficients' common denominator (one normalisation per node).
template <class Coefficient>
std::vector<Rational> collocate(int n, std::size_t count, Coefficient coefficient) {
  const auto& w = cached<std::vector<std::vector<Integer>>, scaled_collocation>(n);
  Integer den = 1;
  for (std::size_t q = 0; q < count; ++q) {
    const Integer d = denominator_of(coefficient(q));
    if (d != 1) den = lcm(den, d);
  }
  std::vector<Integer> num;
  num.reserve(count);
  for (std::size_t q = 0; q < count; ++q) {
    const Rational& c = coefficient(q);
    num.push_back(numerator_of(c) * (den / denominator_of(c)));
  }
  const Integer divisor = den * power(n, n);
  std::vector<Rational> values;
  values.reserve(w.size());
  for (std::size_t p = 0; p < w.size(); ++p) {
    Integer sum = 0;
    for (std::size_t q = 0; q < count; ++q)
      if (!num[q].is_zero()) sum += w[p][q] * num[q];
    values.emplace_back(sum, divisor);
  }
  return values;
}

}  // namespace

std::vector<std::array<int, 3>> lagrange_node_order(int n) {
  require_order(n, "lagrange_node_order");
  std::vector<std::array<int, 3>> out;
  out.reserve(triangle_net_size(n));
  append_nodes(n, 0, out);
  return out;
}

std::vector<int> lagrange_line_order(int n) {
  require_order(n, "lagrange_line_order");
  std::vector<int> out{0, n};
  for (int t = 1; t < n; ++t) out.push_back(t);
  return out;
}

std::vector<Point2> lagrange_nodes(const BezierTriangle& t) {
  require_order(t.degree, "lagrange_nodes");
  require_triangle_net(t, "lagrange_nodes");
  const std::size_t count = t.net.size();
  std::vector<Rational> x = collocate(t.degree, count, [&](std::size_t q) -> const Rational& { return t.net[q].x; });
  std::vector<Rational> y = collocate(t.degree, count, [&](std::size_t q) -> const Rational& { return t.net[q].y; });
  std::vector<Point2> nodes;
  nodes.reserve(x.size());
  for (std::size_t p = 0; p < x.size(); ++p) nodes.push_back({std::move(x[p]), std::move(y[p])});
  return nodes;
}

std::vector<Point2> lagrange_nodes(const RationalBezierTriangle& t) {
  require_order(t.degree(), "lagrange_nodes");
  // X and w are polynomials over the homogeneous net: collocate each, then project exactly.
  const BernsteinTriangle<HomogeneousPoint> h = homogeneous_net(t);
  const std::size_t count = h.net.size();
  const std::vector<Rational> x = collocate(h.degree, count, [&](std::size_t q) -> const Rational& { return h.net[q].x; });
  const std::vector<Rational> y = collocate(h.degree, count, [&](std::size_t q) -> const Rational& { return h.net[q].y; });
  const std::vector<Rational> w = collocate(h.degree, count, [&](std::size_t q) -> const Rational& { return h.net[q].w; });
  std::vector<Point2> nodes;
  nodes.reserve(w.size());
  for (std::size_t p = 0; p < w.size(); ++p) nodes.push_back(HomogeneousPoint(x[p], y[p], w[p]).projected());
  return nodes;
}

BezierTriangle bernstein_from_lagrange(int n, const std::vector<Point2>& nodes) {
  require_order(n, "bernstein_from_lagrange");
  const std::size_t size = triangle_net_size(n);
  if (nodes.size() != size)
    throw InputError("bernstein_from_lagrange: order " + std::to_string(n) + " needs " +
                     std::to_string(size) + " nodes, got " + std::to_string(nodes.size()));
  return BezierTriangle{n, apply(cached_inverse_collocation(n), nodes)};
}

BezierCurve bernstein_from_lagrange_line(int n, const std::vector<Point2>& nodes) {
  require_order(n, "bernstein_from_lagrange_line");
  if (nodes.size() != static_cast<std::size_t>(n + 1))
    throw InputError("bernstein_from_lagrange_line: order " + std::to_string(n) + " needs " +
                     std::to_string(n + 1) + " nodes, got " + std::to_string(nodes.size()));
  return BezierCurve(apply(cached<Matrix, inverse_line_collocation>(n), nodes));
}

LagrangeMesh lagrange_mesh(const Mesh& mesh) {
  LagrangeMesh out;
  std::map<Point2, std::size_t> first_seen;
  const bool rational = mesh.is_rational();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    std::vector<std::size_t> ids;
    for (Point2& p : rational ? lagrange_nodes(mesh.rational_element(t)) : lagrange_nodes(mesh.element(t))) {
      auto [it, fresh] = first_seen.emplace(p, out.nodes.size());
      if (fresh) out.nodes.push_back(std::move(p));
      ids.push_back(it->second);
    }
    out.elements.push_back(std::move(ids));
  }
  return out;
}

}  // namespace certmesh::io
