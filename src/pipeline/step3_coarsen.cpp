// Bound-preserving coarsening of step 3's linear mesh (src/pipeline/step3_coarsen.hpp).
#include "step3_coarsen.hpp"

#include "certmesh/cdt/kernel.hpp"
#include "certmesh/geom/mips.hpp"

#include <optional>
#include <vector>

namespace certmesh::pipeline {

namespace {

// The new triangles' acceptance test, as exact values: MIPS^2 of a CCW triangle within mu,
// the size bound, and with --min-angle the angle bound that step 3 gave the free elements
// (tan_linear, mesh_params.hpp); nullopt when the triangle is not allowed. MIPS values are
// kept as LinearMipsParts (geom/mips.hpp) and compared without reduced quotients; they come
// from the CDT's kernel points (cdt/kernel.hpp), already integers over a shared denominator.
class FreeTriangleTest {
 public:
  explicit FreeTriangleTest(const MeshParams& params) : mu2_(params.free_mu * params.free_mu) {
    if (params.options.max_edge) max_edge2_ = *params.options.max_edge * *params.options.max_edge;
    if (params.options.min_angle_degrees) tan_min_angle_ = params.tan_linear;
  }

  std::optional<LinearMipsParts> mips(const cdt::KernelPoint& a, const cdt::KernelPoint& b,
                                      const cdt::KernelPoint& c) const {
    if (max_edge2_ && (squared_length(b.p - a.p) > *max_edge2_ || squared_length(c.p - b.p) > *max_edge2_ ||
                       squared_length(a.p - c.p) > *max_edge2_))
      return std::nullopt;
    std::optional<LinearMipsParts> m2 = cdt::kernel_mips_parts(a, b, c);
    if (!m2 || !mips_squared_at_most(*m2, mu2_)) return std::nullopt;
    if (tan_min_angle_ && !cdt::kernel_all_angles_at_least(a, b, c, *tan_min_angle_)) return std::nullopt;
    return m2;
  }

 private:
  Rational mu2_;
  std::optional<Rational> max_edge2_;
  std::optional<Rational> tan_min_angle_;
};

// The triangulation of polygon p (CCW, simple) without new vertices whose largest MIPS is
// smallest, every triangle passing `test`; empty when there is none. Ties go to the
// smallest middle vertex, so the choice is a function of p alone.
std::vector<std::array<std::size_t, 3>> best_triangulation(const std::vector<const cdt::KernelPoint*>& p,
                                                           const FreeTriangleTest& test) {
  const std::size_t n = p.size();
  // cost[i][l]: the best largest MIPS^2 over triangulations of the sub-polygon p_i .. p_l
  // (closed by the chord p_l p_i); split[i][l]: the apex j of the triangle on that chord.
  std::vector<std::vector<std::optional<LinearMipsParts>>> cost(n, std::vector<std::optional<LinearMipsParts>>(n));
  std::vector<std::vector<std::size_t>> split(n, std::vector<std::size_t>(n, 0));
  for (std::size_t i = 0; i + 1 < n; ++i) cost[i][i + 1] = LinearMipsParts{Integer(0), Integer(1)};
  const auto larger = [](const LinearMipsParts& x, const LinearMipsParts& y) -> const LinearMipsParts& {
    return compare_mips(x, y) < 0 ? y : x;
  };
  for (std::size_t len = 2; len < n; ++len)
    for (std::size_t i = 0; i + len < n; ++i) {
      const std::size_t l = i + len;
      for (std::size_t j = i + 1; j < l; ++j) {
        if (!cost[i][j] || !cost[j][l]) continue;
        std::optional<LinearMipsParts> t = test.mips(*p[i], *p[j], *p[l]);
        if (!t) continue;
        const LinearMipsParts& worst = larger(larger(*t, *cost[i][j]), *cost[j][l]);
        if (!cost[i][l] || compare_mips(worst, *cost[i][l]) < 0) {
          cost[i][l] = worst;
          split[i][l] = j;
        }
      }
    }
  std::vector<std::array<std::size_t, 3>> out;
  if (!cost[0][n - 1]) return out;
  std::vector<std::array<std::size_t, 2>> todo{{0, n - 1}};
  while (!todo.empty()) {
    const auto [i, l] = todo.back();
    todo.pop_back();
    if (l < i + 2) continue;
    const std::size_t j = split[i][l];
    out.push_back({i, j, l});
    todo.push_back({i, j});
    todo.push_back({j, l});
  }
  return out;
}

// Whether v may be removed: free, and its star all domain outside envelopes (envelope
// interiors carry negated region tags meanwhile).
bool removable(const cdt::Triangulation& cdt, cdt::VertexId v) {
  if (!cdt.is_vertex_live(v) || cdt.is_box_vertex(v) || cdt.constrained_degree(v) != 0) return false;
  for (cdt::TriangleId t : cdt.star(v))
    if (cdt.region_tag(t) <= 0) return false;
  return true;
}

// Removes v when its link has an acceptable triangulation; whether it did.
bool try_remove(cdt::Triangulation& cdt, cdt::VertexId v, const FreeTriangleTest& test, const Rational& mu) {
  const std::vector<cdt::VertexId> ring = cdt.link(v);
  std::vector<const cdt::KernelPoint*> p;
  p.reserve(ring.size());
  for (cdt::VertexId x : ring) p.push_back(&cdt.kernel_point(x));
  const std::vector<std::array<std::size_t, 3>> tri = best_triangulation(p, test);
  if (tri.empty()) return false;
  std::vector<std::array<cdt::VertexId, 3>> fresh;
  for (const auto& t : tri) {
    // the bound step 4 will write must be within mu too, not only the exact value
    if (free_mips_upper(mips_squared_of(*cdt::kernel_mips_parts(*p[t[0]], *p[t[1]], *p[t[2]]))) > mu) return false;
    fresh.push_back({ring[t[0]], ring[t[1]], ring[t[2]]});
  }
  cdt.replace_star(v, fresh);
  return true;
}

// Flips the free edges between two free domain triangles where both new triangles pass
// `test` and the larger MIPS of the pair drops strictly (so the sorted list of all MIPS
// values drops lexicographically: the passes end); whether any edge was flipped.
bool improve_by_flips(cdt::Triangulation& cdt, const FreeTriangleTest& test, const Rational& mu,
                      const RunObserver& observer) {
  bool any = false;
  for (std::uint32_t k = 0; k < cdt.triangle_capacity(); ++k) {
    const cdt::TriangleId t{k};
    if (!cdt.is_triangle_live(t) || cdt.region_tag(t) <= 0) continue;
    observer.check_time();
    for (int i = 0; i < 3; ++i) {
      const cdt::TriangleId u = cdt.neighbours(t)[i];
      if (!u.valid() || cdt.is_constrained(t, i) || cdt.region_tag(u) <= 0) continue;
      const auto tv = cdt.vertices(t), uv = cdt.vertices(u);
      const cdt::KernelPoint &a = cdt.kernel_point(tv[i]), &b = cdt.kernel_point(tv[(i + 1) % 3]),
                             &c = cdt.kernel_point(tv[(i + 2) % 3]);
      cdt::VertexId dv = uv[0];
      for (cdt::VertexId x : uv)
        if (x != tv[(i + 1) % 3] && x != tv[(i + 2) % 3]) dv = x;
      const cdt::KernelPoint& d = cdt.kernel_point(dv);
      const std::optional<LinearMipsParts> n1 = test.mips(a, b, d), n2 = test.mips(a, d, c);
      if (!n1 || !n2) continue;
      const std::optional<LinearMipsParts> o1 = cdt::kernel_mips_parts(a, b, c), o2 = cdt::kernel_mips_parts(d, c, b);
      if (!o1 || !o2) continue;
      const LinearMipsParts& new_worst = compare_mips(*n1, *n2) < 0 ? *n2 : *n1;
      const LinearMipsParts& old_worst = compare_mips(*o1, *o2) < 0 ? *o2 : *o1;
      if (compare_mips(new_worst, old_worst) >= 0) continue;
      if (free_mips_upper(mips_squared_of(*n1)) > mu || free_mips_upper(mips_squared_of(*n2)) > mu) continue;
      cdt.flip_free_edge(t, i);
      any = true;
    }
  }
  return any;
}

}  // namespace

std::size_t coarsen_linear_mesh(LinearMesh& m, const MeshParams& params, const RunObserver& observer) {
  const FreeTriangleTest test(params);
  mark_envelope_interiors(m);
  std::size_t removed = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::uint32_t i = 0; i < m.cdt.vertex_count(); ++i) {
      observer.check_time();
      const cdt::VertexId v{i};
      if (removable(m.cdt, v) && try_remove(m.cdt, v, test, params.free_mu)) {
        ++removed;
        changed = true;
      }
    }
    // better shaped neighbours let more vertices go in the next pass
    if (improve_by_flips(m.cdt, test, params.free_mu, observer)) changed = true;
  }
  unmark_envelope_interiors(m);
  return removed;
}

}  // namespace certmesh::pipeline
