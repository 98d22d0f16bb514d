// Step 3 of Sec. 5.2 (src/pipeline/step3_linear_mesh.hpp).
#include "step3_linear_mesh.hpp"

#include "certmesh/cdt/kernel.hpp"
#include "certmesh/cdt/refine.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/geom/bounding_box.hpp"
#include "certmesh/geom/predicates.hpp"

#include <array>
#include <deque>
#include <memory>
#include <unordered_map>
#include <stdexcept>

namespace certmesh::pipeline {

namespace {

std::vector<EnvelopeElement> envelope_elements(const EnvelopeSet& env) {
  std::vector<EnvelopeElement> out;
  for (const Piece& p : env.pieces)
    for (int s = 0; s < 2; ++s) {
      if (!p.env[s]) continue;
      EnvelopeElement e;
      e.tri = &*p.env[s];
      e.on_curve[0] = base_edge(p, s);
      out.push_back(std::move(e));
    }
  for (const CornerTriangle& c : env.corners) {
    EnvelopeElement e;
    e.tri = &c.tri;
    e.on_curve = c.on_curve;
    e.tag = ElementTag::Corner;
    e.corner_mips_limit = c.mips_limit;
    out.push_back(std::move(e));
  }
  return out;
}

BoundingBox padded(const BoundingBox& b, const Rational& fraction) {
  Rational size = std::max(b.hi.x - b.lo.x, b.hi.y - b.lo.y);
  if (size == 0) size = 1;
  // a power of two >= fraction * size keeps the box corners dyadic over the input grid
  return grown(b, power_of_two(floor_log2(fraction * size) + 1));
}

std::string approx(const Point2& p) { return "(" + to_decimal(p.x) + ", " + to_decimal(p.y) + ")"; }

// The CDT: a triangulation of a box around everything, the envelope vertices, their edges
// as constraints and, in box mode, the padded box's sides.
LinearMesh triangulate_envelopes(std::vector<EnvelopeElement> elements, bool box_mode) {
  std::vector<Point2> all;
  for (const EnvelopeElement& e : elements)
    for (const Point2& p : e.tri->domain) all.push_back(p);
  if (all.empty()) throw std::logic_error("no envelope triangles to mesh");
  const BoundingBox inner = padded(bounding_box(all), Rational(1, 4));
  const BoundingBox outer = padded(inner, Rational(1, 4));
  LinearMesh m{cdt::Triangulation(outer.lo, outer.hi), std::move(elements), box_mode, {}};
  std::unordered_map<Point2, cdt::VertexId, Point2Hash> vid;
  auto vertex = [&](const Point2& p) {
    auto it = vid.find(p);
    if (it != vid.end()) return it->second;
    const cdt::VertexId v = m.cdt.insert_point(p);
    vid.emplace(p, v);
    return v;
  };
  for (const EnvelopeElement& e : m.elements)
    for (const Point2& p : e.tri->domain) vertex(p);
  for (std::size_t ei = 0; ei < m.elements.size(); ++ei) {
    const auto& d = m.elements[ei].tri->domain;
    for (int l = 0; l < 3; ++l)
      if (m.cdt.insert_constraint(vertex(d[l]), vertex(d[(l + 1) % 3]), static_cast<cdt::ConstraintOwner>(ei * 4 + l)))
        throw std::logic_error("envelope segment from " + approx(d[l]) + " conflicts with another envelope after step 2 (a bug)");
  }
  if (box_mode) {
    m.box = {inner.lo, Point2(inner.hi.x, inner.lo.y), inner.hi, Point2(inner.lo.x, inner.hi.y)};
    std::array<cdt::VertexId, 4> v;
    for (int k = 0; k < 4; ++k) v[k] = vertex(m.box[k]);
    for (int k = 0; k < 4; ++k)
      if (m.cdt.insert_constraint(v[k], v[(k + 1) % 4], kBoxOwner + static_cast<cdt::ConstraintOwner>(k)))
        throw std::logic_error("box side conflicts with an envelope (a bug)");
  }
  return m;
}

// Faces are separated by edges on input curves and by the box sides.
bool blocks_faces(const LinearMesh& m, const CurveNetwork& net, cdt::TriangleId t, int i) {
  if (!m.cdt.is_constrained(t, i)) return false;
  for (cdt::ConstraintOwner o : m.cdt.owners(t, i)) {
    if (o >= kBoxOwner) return true;
    const auto& oc = m.elements[o / 4].on_curve[o % 4];
    if (oc && !net.curves[oc->curve].is_virtual) return true;
  }
  return false;
}

// Component index per triangle (faces of the linear arrangement), in `order`'s order.
std::vector<std::size_t> face_components(const LinearMesh& m, const CurveNetwork& net,
                                         const std::vector<cdt::TriangleId>& order, std::size_t& count) {
  std::vector<std::size_t> comp(m.cdt.triangle_capacity(), kNone);
  count = 0;
  for (cdt::TriangleId seed : order) {
    if (comp[seed.value] != kNone) continue;
    std::deque<cdt::TriangleId> q{seed};
    comp[seed.value] = count;
    while (!q.empty()) {
      const cdt::TriangleId t = q.front();
      q.pop_front();
      const auto nb = m.cdt.neighbours(t);
      for (int i = 0; i < 3; ++i) {
        if (!nb[i].valid() || blocks_faces(m, net, t, i) || comp[nb[i].value] != kNone) continue;
        comp[nb[i].value] = count;
        q.push_back(nb[i]);
      }
    }
    ++count;
  }
  return comp;
}

// Whether the side of constraint owner o's edge where `opposite` lies (the vertex of a
// triangle across from that edge) is domain; nullopt for virtual curves and apex edges.
std::optional<bool> domain_side_vote(const LinearMesh& m, const CurveNetwork& net, const DomainSides& domain,
                                     cdt::ConstraintOwner o, const Point2& opposite) {
  if (o >= kBoxOwner) {
    const std::size_t k = o - kBoxOwner;
    return orient2d(m.box[k], m.box[(k + 1) % 4], opposite) > 0;  // box corners CCW
  }
  const EnvelopeElement& e = m.elements[o / 4];
  const int l = static_cast<int>(o % 4);
  const auto& oc = e.on_curve[l];
  if (!oc || net.curves[oc->curve].is_virtual) return std::nullopt;
  const auto& d = e.tri->domain;
  const bool inner = orient2d(d[l], d[(l + 1) % 3], opposite) > 0;  // the element is CCW
  const int beyond = side_beyond(*oc);
  return domain.borders_domain(oc->curve, inner ? 1 - beyond : beyond);
}

// Region tags from the votes of the curve sides around each face; the name of the curve
// whose votes disagree when they do.
std::string classify_faces(LinearMesh& m, const CurveNetwork& net, const DomainSides& domain, bool one_sided) {
  std::vector<cdt::TriangleId> order;
  m.cdt.for_each_triangle([&](cdt::TriangleId t) { order.push_back(t); });
  std::size_t faces = 0;
  const std::vector<std::size_t> comp = face_components(m, net, order, faces);
  std::vector<int> vote(faces, -1);  // -1 none yet, else 0 / 1
  for (cdt::TriangleId t : order) {
    const auto v = m.cdt.vertices(t);
    for (int i = 0; i < 3; ++i) {
      if (!blocks_faces(m, net, t, i)) continue;
      for (cdt::ConstraintOwner o : m.cdt.owners(t, i)) {
        const std::optional<bool> d = domain_side_vote(m, net, domain, o, m.cdt.point(v[i]));
        if (!d) continue;
        int& w = vote[comp[t.value]];
        if (w >= 0 && w != *d) {
          const std::string what = o >= kBoxOwner ? std::string("the padded box") : net.describe(m.elements[o / 4].on_curve[o % 4]->curve);
          // With both sides enveloped the straight edges are isotopic to the curves: a bug.
          if (!one_sided) throw std::logic_error("face classification disagrees at " + what + " with both sides enveloped (a bug)");
          return "the straight envelope edges of " + what + " do not separate the faces as the curves do";
        }
        w = *d;
      }
    }
  }
  std::vector<int> region(faces, -1);
  int next = 0;
  for (cdt::TriangleId t : order) {
    const std::size_t c = comp[t.value];
    const bool keep = vote[c] == 1;
    if (keep && region[c] < 0) region[c] = next++;
    m.cdt.set_region_tag(t, keep ? region[c] + 1 : 0);
  }
  if (next == 0) throw std::logic_error("no domain face found");
  return {};
}

}  // namespace

LinearMeshOutcome constrained_linear_mesh(const CurveNetwork& net, const EnvelopeSet& env, const DomainSides& domain,
                                          bool box_mode, ElementStats& stats) {
  LinearMeshOutcome out;
  LinearMesh m = triangulate_envelopes(envelope_elements(env), box_mode);
  stats.cdt_vertices = m.cdt.live_vertex_count();
  out.face_mismatch = classify_faces(m, net, domain, env.sides.exterior_sides > 0);
  if (out.face_mismatch.empty()) out.mesh = std::move(m);
  return out;
}

// Flood from the inner side of envelope edges (constrained edges stop the flood).
std::vector<std::size_t> envelope_of_triangles(const LinearMesh& m) {
  const cdt::Triangulation& cdt = m.cdt;
  std::vector<std::size_t> env(cdt.triangle_capacity(), kNone);
  // The orientation tests run on kernel points (cdt/kernel.hpp: the same signs as geom's):
  // the CDT's own, and the envelope corners' made once per element met.
  std::vector<std::unique_ptr<const std::array<cdt::KernelPoint, 3>>> kernel_corners(m.elements.size());
  const auto corners_of = [&](std::size_t e) -> const std::array<cdt::KernelPoint, 3>& {
    auto& k = kernel_corners[e];
    if (!k) {
      const auto& d = m.elements[e].tri->domain;
      k = std::make_unique<const std::array<cdt::KernelPoint, 3>>(
          std::array<cdt::KernelPoint, 3>{cdt::make_kernel_point(d[0]), cdt::make_kernel_point(d[1]), cdt::make_kernel_point(d[2])});
    }
    return *k;
  };
  std::deque<cdt::TriangleId> q;
  cdt.for_each_triangle([&](cdt::TriangleId t) {
    if (cdt.region_tag(t) == 0 || env[t.value] != kNone) return;
    const auto v = cdt.vertices(t);
    for (int i = 0; i < 3 && env[t.value] == kNone; ++i) {
      if (!cdt.is_constrained(t, i)) continue;
      for (cdt::ConstraintOwner o : cdt.owners(t, i)) {
        if (o >= kBoxOwner) continue;
        const auto& d = corners_of(o / 4);
        const int l = static_cast<int>(o % 4);
        const int side = cdt::kernel_orient(d[l], d[(l + 1) % 3], cdt.kernel_point(v[i]));
        if (side != 0 && side == cdt::kernel_orient(d[l], d[(l + 1) % 3], d[(l + 2) % 3])) {
          env[t.value] = o / 4;
          q.push_back(t);
          break;
        }
      }
    }
  });
  while (!q.empty()) {
    const cdt::TriangleId t = q.front();
    q.pop_front();
    const auto nb = cdt.neighbours(t);
    for (int i = 0; i < 3; ++i)
      if (nb[i].valid() && !cdt.is_constrained(t, i) && env[nb[i].value] == kNone) {
        env[nb[i].value] = env[t.value];
        q.push_back(nb[i]);
      }
  }
  return env;
}

Rational free_mips_upper(const Rational& lin2) { return sqrt_upper(lin2, 32); }

void mark_envelope_interiors(LinearMesh& m) {
  const std::vector<std::size_t> env = envelope_of_triangles(m);
  m.cdt.for_each_triangle([&](cdt::TriangleId t) {
    if (env[t.value] != kNone) m.cdt.set_region_tag(t, -m.cdt.region_tag(t));
  });
}

void unmark_envelope_interiors(LinearMesh& m) {
  m.cdt.for_each_triangle([&](cdt::TriangleId t) {
    if (m.cdt.region_tag(t) < 0) m.cdt.set_region_tag(t, -m.cdt.region_tag(t));
  });
}

void refine_linear_mesh(LinearMesh& m, const MeshParams& params, ElementStats& stats, const RunObserver& observer) {
  // an insertion gives the new triangles the tag of the triangle they replace, so the
  // envelope marks follow the splits
  mark_envelope_interiors(m);
  cdt::RefineOptions ro;
  ro.tan_min_angle = std::min(params.tan_inside, params.tan_linear);
  ro.tan_min_angle_of = [&](cdt::TriangleId t) -> const Rational& {
    return m.cdt.region_tag(t) < 0 ? params.tan_inside : params.tan_linear;
  };
  // small angles only at input corners sharper than phi
  ro.tan_exempt_corner_below = std::max(params.tan_inside, params.tan_linear);
  ro.rounding_k = params.options.rounding_k;
  ro.max_inserted_points = params.options.max_elements;
  ro.limit_name = "--max-elements";
  ro.max_edge = params.options.max_edge;  // envelope sub-triangles fit already (step 2)
  ro.on_insertion = [&observer] { observer.check_time(); };
  ro.in_domain = [&m](cdt::TriangleId t) { return m.cdt.region_tag(t) != 0; };
  const cdt::RefineStats rs = cdt::refine(m.cdt, ro);
  unmark_envelope_interiors(m);
  stats.steiner_points = m.cdt.live_vertex_count() - stats.cdt_vertices;
  stats.max_bits = rs.max_coordinate_bits;
  check_bits(stats.max_bits, params, "the linear mesh of step 3");
}

}  // namespace certmesh::pipeline
