// Implementation of certmesh/io/lagrange_triangle.hpp.
#include "certmesh/io/lagrange_triangle.hpp"

#include <map>
#include <mutex>
#include <string>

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

Bary node_barycentrics(int n, const std::array<int, 3>& ijk) {
  return {Rational(ijk[0], n), Rational(ijk[1], n), Rational(ijk[2], n)};
}

using Matrix = std::vector<std::vector<Rational>>;

// Inverse of the collocation matrix C[p][q] = B_q(x_p): rows p in Gmsh node order,
// columns q in net storage order. Gauss-Jordan in exact arithmetic; C is invertible
// because equispaced points are unisolvent for polynomials of degree n.
Matrix inverse_collocation(int n) {
  const std::vector<std::array<int, 3>> order = lagrange_node_order(n);
  const std::size_t size = order.size();
  Matrix a(size, std::vector<Rational>(2 * size));
  for (std::size_t q = 0; q < size; ++q) {
    BernsteinTriangle<Rational> unit{n, std::vector<Rational>(size)};
    unit.net[q] = 1;
    for (std::size_t p = 0; p < size; ++p) a[p][q] = evaluate(unit, node_barycentrics(n, order[p]));
  }
  for (std::size_t p = 0; p < size; ++p) a[p][size + p] = 1;
  for (std::size_t col = 0; col < size; ++col) {
    std::size_t pivot = col;
    while (a[pivot][col] == 0) ++pivot;  // exists: the matrix is invertible
    std::swap(a[pivot], a[col]);
    const Rational inv = Rational(1) / a[col][col];
    for (Rational& v : a[col]) v *= inv;
    for (std::size_t r = 0; r < size; ++r) {
      if (r == col || a[r][col] == 0) continue;
      const Rational f = a[r][col];
      for (std::size_t c = col; c < 2 * size; ++c) a[r][c] -= f * a[col][c];
    }
  }
  Matrix inverse(size);
  for (std::size_t r = 0; r < size; ++r)
    inverse[r].assign(a[r].begin() + static_cast<std::ptrdiff_t>(size), a[r].end());
  return inverse;
}

const Matrix& cached_inverse_collocation(int n) {
  static std::mutex guard;
  static std::map<int, Matrix> cache;
  std::lock_guard<std::mutex> lock(guard);
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, inverse_collocation(n)).first;
  return it->second;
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
  std::vector<Point2> nodes;
  for (const auto& ijk : lagrange_node_order(t.degree))
    nodes.push_back(evaluate(t, node_barycentrics(t.degree, ijk)));
  return nodes;
}

BezierTriangle bernstein_from_lagrange(int n, const std::vector<Point2>& nodes) {
  require_order(n, "bernstein_from_lagrange");
  const std::size_t size = triangle_net_size(n);
  if (nodes.size() != size)
    throw InputError("bernstein_from_lagrange: order " + std::to_string(n) + " needs " +
                     std::to_string(size) + " nodes, got " + std::to_string(nodes.size()));
  const Matrix& inverse = cached_inverse_collocation(n);
  BezierTriangle t{n, std::vector<Point2>(size)};
  for (std::size_t q = 0; q < size; ++q) {
    Point2 sum{Rational(0), Rational(0)};
    for (std::size_t p = 0; p < size; ++p)
      if (inverse[q][p] != 0) sum = sum + inverse[q][p] * nodes[p];
    t.net[q] = sum;
  }
  return t;
}

LagrangeMesh lagrange_mesh(const Mesh& mesh) {
  LagrangeMesh out;
  std::map<Point2, std::size_t> first_seen;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    std::vector<std::size_t> ids;
    for (Point2& p : lagrange_nodes(mesh.element(t))) {
      auto [it, fresh] = first_seen.emplace(p, out.nodes.size());
      if (fresh) out.nodes.push_back(std::move(p));
      ids.push_back(it->second);
    }
    out.elements.push_back(std::move(ids));
  }
  return out;
}

}  // namespace certmesh::io
