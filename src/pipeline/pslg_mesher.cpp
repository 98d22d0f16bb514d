// Implementation of certmesh/pipeline/pslg_mesher.hpp (decisions documented there).
#include "certmesh/pipeline/pslg_mesher.hpp"

#include "certmesh/cdt/kernel.hpp"
#include "certmesh/cdt/regions.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/tan_bounds.hpp"
#include "certmesh/pipeline/observer.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>

#include <gmp.h>

namespace certmesh::pipeline {
namespace {

using cdt::TriangleId;
using cdt::Triangulation;
using cdt::VertexId;

constexpr std::size_t kUnset = std::numeric_limits<std::size_t>::max();

long long elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                               since)
      .count();
}

std::string segment_name(const Pslg& g, std::size_t s) {
  return "segment " + std::to_string(static_cast<long long>(s) + g.first_index) + " (line " +
         std::to_string(g.segments[s].source_line) + ")";
}

Integer gcd_of(Integer a, Integer b) {
  while (!b.is_zero()) {
    Integer r = a % b;
    a = std::move(b);
    b = std::move(r);
  }
  return a;
}

// lcm of the denominators of all vertex coordinates.
Rational common_denominator(const Pslg& g) {
  Integer l = 1;
  for (const PslgVertex& v : g.vertices) {
    for (const Rational* c : {&v.p.x, &v.p.y}) {
      const Integer d = denominator_of(*c);
      l = l / gcd_of(l, d) * d;
    }
  }
  return Rational(l);
}

// x / s for an integer s > 0 (the output coordinates: internal points over the scale). When
// x's numerator and denominator and s fit one limb, one 64-bit gcd gives the lowest terms
// (g = gcd(num, s): num / g and den * (s / g) are coprime), instead of mpq division's gcds.
Rational divided_by_scale(const Rational& x, const Rational& s) {
  const __mpz_struct* num = mpq_numref(x.backend().data());
  const __mpz_struct* den = mpq_denref(x.backend().data());
  const __mpz_struct* sn = mpq_numref(s.backend().data());
  if (mpz_size(num) <= 1 && mpz_size(den) == 1 && mpz_size(sn) == 1 && mpz_sgn(sn) > 0 &&
      mpz_cmp_ui(mpq_denref(s.backend().data()), 1) == 0) {
    const std::uint64_t a = mpz_size(num) == 0 ? 0 : mpz_getlimbn(num, 0), sv = mpz_getlimbn(sn, 0);
    const std::uint64_t g = a == 0 ? sv : std::gcd(a, sv);
    unsigned __int128 d = static_cast<unsigned __int128>(mpz_getlimbn(den, 0)) * (sv / g);
    if (d >> 64 == 0) {
      Rational r;
      mpz_set_ui(mpq_numref(r.backend().data()), a / g);
      if (mpz_sgn(num) < 0) mpz_neg(mpq_numref(r.backend().data()), mpq_numref(r.backend().data()));
      mpz_set_ui(mpq_denref(r.backend().data()), static_cast<std::uint64_t>(d));
      return r;
    }
  }
  return x / s;
}

bool strictly_inside(const Point2& p, const Point2& lo, const Point2& hi) {
  return lo.x < p.x && p.x < hi.x && lo.y < p.y && p.y < hi.y;
}

// Inserts segment s as constraints, split at the vertices lying in its interior.
void insert_segment(Triangulation& t, const Pslg& g, std::size_t s, VertexId a, VertexId b) {
  std::vector<std::pair<VertexId, VertexId>> pending{{a, b}};
  while (!pending.empty()) {
    const auto [u, w] = pending.back();
    pending.pop_back();
    const auto conflict = t.insert_constraint(u, w, static_cast<cdt::ConstraintOwner>(s));
    if (!conflict) continue;
    if (conflict->kind == Triangulation::Conflict::Kind::PassesThroughVertex) {
      pending.push_back({conflict->vertex, w});
      pending.push_back({u, conflict->vertex});
      continue;
    }
    std::string crossed = "an earlier segment";
    if (!conflict->owners.empty()) crossed = segment_name(g, conflict->owners.front());
    throw InputError(g.source_name + ":" + std::to_string(g.segments[s].source_line) + ": " +
                     segment_name(g, s) + " crosses " + crossed);
  }
}

// Linear interpolation of vertex attributes over the CDT of the input (box vertices and
// Steiner-free triangles only carry input vertices; a box vertex's weight is 0 wherever a
// point of the domain can be).
class AttributeInterpolator {
 public:
  AttributeInterpolator(Triangulation initial, const Pslg& g, const std::vector<VertexId>& ids)
      : t_(std::move(initial)), g_(g), input_of_(t_.vertex_count(), kUnset) {
    for (std::size_t i = 0; i < ids.size(); ++i) input_of_[ids[i].value] = i;
  }

  std::vector<Rational> at(const Point2& p) {
    hint_ = t_.locate(p, hint_);
    const auto v = t_.vertices(*hint_);
    std::array<Point2, 3> q{t_.point(v[0]), t_.point(v[1]), t_.point(v[2])};
    const Rational area2 = cross(q[1] - q[0], q[2] - q[0]);
    std::vector<Rational> out(g_.attribute_count);
    for (int k = 0; k < 3; ++k) {
      const std::size_t i = input_of_[v[k].value];
      if (i == kUnset) continue;
      const Rational weight = cross(q[(k + 1) % 3] - p, q[(k + 2) % 3] - p) / area2;
      if (weight.is_zero()) continue;
      for (std::size_t a = 0; a < g_.attribute_count; ++a) {
        out[a] += weight * g_.vertices[i].attributes[a];
      }
    }
    return out;
  }

 private:
  Triangulation t_;
  const Pslg& g_;
  std::vector<std::size_t> input_of_;
  std::optional<TriangleId> hint_;
};

// The scaled input triangulated in its padded integer box, segments as constraints.
struct ScaledCdt {
  Triangulation t;
  std::vector<VertexId> ids;  // per input vertex
  Point2 box_lo, box_hi;
};

ScaledCdt triangulate_scaled(const Pslg& input, const Rational& s) {
  Point2 lo = input.vertices[0].p * s, hi = lo;
  for (const PslgVertex& v : input.vertices) {
    const Point2 p = v.p * s;
    lo = Point2(std::min(lo.x, p.x), std::min(lo.y, p.y));
    hi = Point2(std::max(hi.x, p.x), std::max(hi.y, p.y));
  }
  Rational pad = std::max(hi.x - lo.x, hi.y - lo.y) / 2;
  if (pad < 1) pad = 1;
  const Point2 box_lo(Rational(floor_to_integer(lo.x - pad)), Rational(floor_to_integer(lo.y - pad)));
  const Point2 box_hi(Rational(ceil_to_integer(hi.x + pad)), Rational(ceil_to_integer(hi.y + pad)));
  ScaledCdt c{Triangulation(box_lo, box_hi), {}, box_lo, box_hi};
  c.ids.reserve(input.vertices.size());
  for (const PslgVertex& v : input.vertices)
    c.ids.push_back(c.t.insert_point(v.p * s, c.ids.empty() ? std::nullopt : std::optional(c.ids.back())));
  for (std::size_t k = 0; k < input.segments.size(); ++k)
    insert_segment(c.t, input, k, c.ids[input.segments[k].a], c.ids[input.segments[k].b]);
  return c;
}

// Regions by Triangle's rule, tagged in the CDT; the attribute of each region (the first
// region point lying in it).
std::vector<std::optional<Rational>> tag_regions(ScaledCdt& c, const Pslg& input, const Rational& s,
                                                 std::vector<std::string>& warnings) {
  std::vector<Point2> seeds;
  for (const Point2& h : input.holes)
    if (strictly_inside(h * s, c.box_lo, c.box_hi)) seeds.push_back(h * s);
  const cdt::RegionLabels labels = cdt::classify_regions(c.t, seeds, cdt::HoleRule::SeedsOnly);
  cdt::apply_region_tags(c.t, labels);
  std::vector<std::optional<Rational>> attribute(static_cast<std::size_t>(labels.region_count));
  bool area_constraints = false;
  for (const PslgRegion& r : input.regions) {
    area_constraints = area_constraints || r.max_area.has_value();
    if (!strictly_inside(r.p * s, c.box_lo, c.box_hi)) continue;
    const int id = c.t.region_tag(c.t.locate(r.p * s));
    if (id >= 0 && !attribute[static_cast<std::size_t>(id)]) attribute[static_cast<std::size_t>(id)] = r.attribute;
  }
  if (area_constraints) warnings.push_back("regional area constraints are ignored (use --max-area)");
  return attribute;
}

// Output vertices: the input's, then the Steiner points of the domain by id; returns the
// output index of every CDT vertex (kUnset for the box corners and unused points).
std::vector<std::size_t> number_output_vertices(PslgMesh& mesh, const ScaledCdt& c, const Pslg& input,
                                                std::optional<AttributeInterpolator>& interpolate) {
  const Triangulation& t = c.t;
  std::vector<std::size_t> out_index(t.vertex_count(), kUnset);
  for (std::size_t i = 0; i < c.ids.size(); ++i) out_index[c.ids[i].value] = i;
  std::vector<bool> used(t.vertex_count(), false);
  t.for_each_triangle([&](TriangleId x) {
    if (t.region_tag(x) < 0) return;
    for (VertexId v : t.vertices(x)) used[v.value] = true;
  });
  Pslg& out = mesh.output;
  out.source_name = input.source_name;
  out.first_index = input.first_index;
  out.attribute_count = input.attribute_count;
  out.has_vertex_markers = true;
  out.has_segment_markers = true;
  out.holes = input.holes;
  out.regions = input.regions;
  out.vertices = input.vertices;
  for (PslgVertex& v : out.vertices) v.source_line = 0;
  for (std::uint32_t v = 0; v < t.vertex_count(); ++v) {
    if (!used[v] || out_index[v] != kUnset) continue;
    out_index[v] = out.vertices.size();
    PslgVertex pv;
    const Point2& q = t.point(VertexId{v});
    pv.p = Point2(divided_by_scale(q.x, mesh.scale), divided_by_scale(q.y, mesh.scale));
    if (interpolate) pv.attributes = interpolate->at(t.point(VertexId{v}));
    out.vertices.push_back(std::move(pv));
  }
  mesh.steiner_points = out.vertices.size() - input.vertices.size();
  return out_index;
}

// The first nonzero marker of the input segments an output segment lies on, else 0.
long long segment_marker_of(const Triangulation& t, TriangleId x, int i, const Pslg& input) {
  for (cdt::ConstraintOwner o : t.owners(x, i))
    if (o < input.segments.size() && input.segments[o].marker != 0) return input.segments[o].marker;
  return 0;
}

// Triangles (with region attributes), output segments and markers (pslg_mesher.hpp rules).
void collect_triangles(PslgMesh& mesh, const ScaledCdt& c, const Pslg& input, const std::vector<std::size_t>& out_index,
                       const std::vector<std::optional<Rational>>& region_attribute) {
  const Triangulation& t = c.t;
  Pslg& out = mesh.output;
  std::vector<std::optional<long long>> segment_marker(out.vertices.size());
  std::vector<bool> on_boundary(out.vertices.size(), false);
  t.for_each_triangle([&](TriangleId x) {
    const int tag = t.region_tag(x);
    if (tag < 0) return;
    const auto v = t.vertices(x);
    mesh.triangles.push_back({out_index[v[0].value], out_index[v[1].value], out_index[v[2].value]});
    if (!input.regions.empty()) {
      const auto& attr = region_attribute[static_cast<std::size_t>(tag)];
      mesh.triangle_attributes.push_back(attr ? *attr : Rational(0));
    }
    const auto n = t.neighbours(x);
    for (int i = 0; i < 3; ++i) {
      if (!t.is_constrained(x, i)) continue;
      const bool boundary = !n[i].valid() || t.region_tag(n[i]) < 0;
      if (!boundary && n[i] < x) continue;  // the other side writes it
      const long long marker = segment_marker_of(t, x, i, input);
      const std::size_t a = out_index[v[(i + 1) % 3].value], b = out_index[v[(i + 2) % 3].value];
      for (std::size_t e : {a, b}) {
        if (marker != 0 && !segment_marker[e]) segment_marker[e] = marker;
        if (boundary) on_boundary[e] = true;
      }
      out.segments.push_back({a, b, marker != 0 ? marker : (boundary ? 1 : 0), 0});
    }
  });
  // Vertex markers: a nonzero input marker, else a nonzero segment marker, else boundary 1.
  for (std::size_t k = 0; k < out.vertices.size(); ++k) {
    if (out.vertices[k].marker != 0) continue;
    out.vertices[k].marker = segment_marker[k] ? *segment_marker[k] : (on_boundary[k] ? 1 : 0);
  }
}

// A domain of area A with no triangle larger than a needs more than A / a triangles, hence
// about half as many points: refuse at once what the point limit could never allow.
void refuse_hopeless_area(const ScaledCdt& c, const Rational& max_area, std::size_t max_points) {
  Rational area2 = 0;
  c.t.for_each_triangle([&](TriangleId x) {
    if (c.t.region_tag(x) < 0) return;
    const auto v = c.t.vertices(x);
    area2 += cross(c.t.point(v[1]) - c.t.point(v[0]), c.t.point(v[2]) - c.t.point(v[0]));
  });
  const Rational needed = area2 / (2 * max_area) / 2;
  if (needed > Rational(static_cast<long long>(max_points)))
    throw LimitError("--max-area needs at least " + to_decimal(needed, 4) + " Steiner points for this domain, above --max-points " +
                         std::to_string(max_points),
                     "--max-points");
}

}  // namespace

PslgMesh mesh_pslg(const Pslg& input, const PslgMeshOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  PslgMesh mesh;
  if (input.vertices.empty()) throw InputError(input.source_name + ": the PSLG has no vertices");
  mesh.scale = common_denominator(input);
  const Rational& s = mesh.scale;
  ScaledCdt c = triangulate_scaled(input, s);
  const std::vector<std::optional<Rational>> region_attribute = tag_regions(c, input, s, mesh.warnings);
  std::optional<AttributeInterpolator> interpolate;
  if (input.attribute_count > 0) interpolate.emplace(c.t, input, c.ids);
  mesh.triangulate_ms = elapsed_ms(start);

  // Chew's refinement of the domain (region tags >= 0).
  const auto refine_start = std::chrono::steady_clock::now();
  if (options.max_area) refuse_hopeless_area(c, *options.max_area * s * s, options.max_inserted_points);
  cdt::RefineOptions ro;
  ro.tan_min_angle = options.tan_min_angle;
  if (options.max_area) ro.max_area = *options.max_area * s * s;
  ro.max_inserted_points = options.max_inserted_points;
  ro.limit_name = "--max-points";
  RunObserver clock;
  if (options.time_limit_seconds) clock.set_time_limit(*options.time_limit_seconds);
  clock.enter("Chew's refinement");
  ro.on_insertion = [&clock] { clock.check_time(); };
  ro.rounding_k = options.rounding_k;
  ro.offcenters = options.offcenters;
  ro.fine_order_at_any_width = true;  // same meshes on inputs within 62 bits, better on wider
  mesh.stats = cdt::refine(c.t, ro);
  mesh.refine_ms = elapsed_ms(refine_start);

  const auto collect_start = std::chrono::steady_clock::now();
  const std::vector<std::size_t> out_index = number_output_vertices(mesh, c, input, interpolate);
  collect_triangles(mesh, c, input, out_index, region_attribute);
  if (mesh.triangles.empty()) {
    mesh.warnings.push_back("no triangles: the segments enclose no region (Triangle's rule: the "
                            "part connected to the outside and the hole-seeded parts are removed)");
  }
  mesh.collect_ms = elapsed_ms(collect_start);
  return mesh;
}

Rational certified_min_angle_degrees(const PslgMesh& mesh) {
  if (mesh.triangles.empty()) return Rational(0);
  // The exact per-triangle test (cdt/kernel.hpp, the same as geom/angle.hpp's) on the output
  // points when all of them have the kernel's integer form (short decimals: denominators
  // 2^a 5^b), else on the scaled points (integers and dyadics, whatever the input's
  // denominators): the similarity keeps every angle, and the kernel's integer tiers apply.
  // One frame for all points, never a mix.
  std::vector<cdt::KernelPoint> p;
  p.reserve(mesh.output.vertices.size());
  for (const PslgVertex& v : mesh.output.vertices) {
    p.push_back(cdt::make_kernel_point(v.p));
    if (!p.back().small) break;
  }
  if (p.size() < mesh.output.vertices.size() || (!p.empty() && !p.back().small)) {
    p.clear();
    for (const PslgVertex& v : mesh.output.vertices) p.push_back(cdt::make_kernel_point(v.p * mesh.scale));
  }
  // d (tenths of a degree) is proven when every triangle has all angles >= a rational bound
  // above tan(d); monotone in d, so a binary search finds the largest. A triangle that passes
  // at hi + 1 passes at every level the search still tries, so each step tests only the
  // triangles that failed at the lowest failing level so far (all of them at first): the
  // same answer for a fraction of the tests.
  std::vector<std::size_t> candidates(mesh.triangles.size()), failing;
  for (std::size_t k = 0; k < candidates.size(); ++k) candidates[k] = k;
  auto passes = [&](std::size_t k, const Rational& t) {
    const auto& tri = mesh.triangles[k];
    return cdt::kernel_all_angles_at_least(p[tri[0]], p[tri[1]], p[tri[2]], t);
  };
  int lo = 0, hi = 599;  // invariant: lo proven (0 trivially), hi+1 not
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    const Rational t = tan_degrees_bounds(Rational(mid, 10), 40).upper;
    failing.clear();
    for (std::size_t k : candidates)
      if (!passes(k, t)) failing.push_back(k);
    if (failing.empty()) {
      lo = mid;
    } else {
      hi = mid - 1;
      std::swap(candidates, failing);
    }
  }
  return Rational(lo, 10);
}

}  // namespace certmesh::pipeline
