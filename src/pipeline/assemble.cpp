// Steps 3 and 4 of Sec. 5.2 (pipeline/assemble.hpp).
#include "certmesh/pipeline/assemble.hpp"

#include "certmesh/bezier/barycentric.hpp"
#include "certmesh/bezier/control_hull.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/bezier/triangle_subdivision.hpp"
#include "certmesh/cdt/refine.hpp"
#include "certmesh/cdt/triangulation.hpp"
#include "certmesh/envelope/params.hpp"
#include "certmesh/envelope/warp_quality.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/geom/mips.hpp"
#include "certmesh/geom/predicates.hpp"

#include <chrono>
#include <deque>
#include <map>
#include <set>
#include <stdexcept>

namespace certmesh::pipeline {

namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);
constexpr cdt::ConstraintOwner kBoxOwner = 0xFFFFFFF0u;

long long ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count();
}

// One envelope triangle (curve or corner) as used by steps 3 and 4.
struct Element {
  const envelope::EnvelopeTriangle* tri = nullptr;
  std::array<std::optional<EdgeOnCurve>, 3> on_curve;
  ElementTag tag = ElementTag::Curve;
  bool sharp = false;
};

std::vector<Element> collect_elements(const EnvelopeSet& env) {
  std::vector<Element> out;
  for (const Piece& p : env.pieces)
    for (int s = 0; s < 2; ++s) {
      if (!p.env[s]) continue;
      Element e;
      e.tri = &*p.env[s];
      e.on_curve[0] = base_edge(p, s);
      out.push_back(std::move(e));
    }
  for (const CornerTriangle& c : env.corners) {
    Element e;
    e.tri = &c.tri;
    e.on_curve = c.on_curve;
    e.tag = ElementTag::Corner;
    e.sharp = c.sharp;
    out.push_back(std::move(e));
  }
  return out;
}

struct Box {
  Point2 lo, hi;
};

Box padded(const Box& b, const Rational& fraction) {
  Rational size = std::max(b.hi.x - b.lo.x, b.hi.y - b.lo.y);
  if (size == 0) size = 1;
  // a power of two >= fraction * size keeps the box corners dyadic over the input grid
  const Rational pad = power_of_two(floor_log2(fraction * size) + 1);
  return {Point2(b.lo.x - pad, b.lo.y - pad), Point2(b.hi.x + pad, b.hi.y + pad)};
}

class Assembler {
 public:
  Assembler(const CurveNetwork& net, const EnvelopeSet& env, const DomainSides& domain, const MeshOptions& o,
            bool box_mode, AssembleStats& st)
      : net_(net),
        domain_(domain),
        one_sided_(env.sides.exterior_sides > 0),
        opt_(o),
        box_mode_(box_mode),
        st_(st),
        elements_(collect_elements(env)) {
    mu_g_ = envelope::mu_g_lower(o.mu, tan_smallest_angle(o)).value();
  }

  Mesh run() {
    auto t0 = std::chrono::steady_clock::now();
    build_cdt();
    classify_faces();
    st_.ms_cdt = ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    refine();
    st_.ms_refine = ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    Mesh m = warp();
    st_.ms_warp = ms_since(t0);
    return m;
  }

 private:
  const CurveNetwork& net_;
  const DomainSides& domain_;
  bool one_sided_;  // envelopes on domain sides only
  const MeshOptions& opt_;
  bool box_mode_;
  AssembleStats& st_;
  std::vector<Element> elements_;
  Rational mu_g_;
  std::optional<cdt::Triangulation> cdt_;
  std::array<Point2, 4> box_;  // box mode: the padded box, CCW

  bool blocks_faces(cdt::TriangleId t, int i) const {
    if (!cdt_->is_constrained(t, i)) return false;
    for (cdt::ConstraintOwner o : cdt_->owners(t, i)) {
      if (o >= kBoxOwner) return true;
      const auto& oc = elements_[o / 4].on_curve[o % 4];
      if (oc && !net_.curves[oc->curve].is_virtual) return true;
    }
    return false;
  }

  void build_cdt() {
    std::vector<Point2> all;
    for (const Element& e : elements_)
      for (const Point2& p : e.tri->domain) all.push_back(p);
    if (all.empty()) throw std::logic_error("no envelope triangles to mesh");
    const BoundingBox bb = bounding_box(all);
    const Box inner = padded({bb.lo, bb.hi}, Rational(1, 4));
    const Box outer = padded(inner, Rational(1, 4));
    cdt_.emplace(outer.lo, outer.hi);
    std::map<Point2, cdt::VertexId> vid;
    auto vertex = [&](const Point2& p) {
      auto it = vid.find(p);
      if (it != vid.end()) return it->second;
      const cdt::VertexId v = cdt_->insert_point(p);
      vid.emplace(p, v);
      return v;
    };
    for (const Element& e : elements_)
      for (const Point2& p : e.tri->domain) vertex(p);
    for (std::size_t ei = 0; ei < elements_.size(); ++ei) {
      const auto& d = elements_[ei].tri->domain;
      for (int l = 0; l < 3; ++l) {
        auto conflict = cdt_->insert_constraint(vertex(d[l]), vertex(d[(l + 1) % 3]),
                                                static_cast<cdt::ConstraintOwner>(ei * 4 + l));
        if (conflict)
          throw std::logic_error("envelope segment from (" + to_decimal(d[l].x) + ", " + to_decimal(d[l].y) +
                                 ") conflicts with another envelope after step 2 (a bug)");
      }
    }
    if (box_mode_) {
      box_ = {inner.lo, Point2(inner.hi.x, inner.lo.y), inner.hi, Point2(inner.lo.x, inner.hi.y)};
      std::array<cdt::VertexId, 4> v;
      for (int k = 0; k < 4; ++k) v[k] = vertex(box_[k]);
      for (int k = 0; k < 4; ++k)
        if (cdt_->insert_constraint(v[k], v[(k + 1) % 4], kBoxOwner + static_cast<cdt::ConstraintOwner>(k)))
          throw std::logic_error("box side conflicts with an envelope (a bug)");
    }
    st_.cdt_vertices = cdt_->live_vertex_count();
  }

  // Faces of the linear arrangement (components of triangles between curve edges and box
  // sides), each kept iff the curve sides around it are domain sides (domain_sides.hpp);
  // the box sides vote for their inner side. Each kept face is a region.
  void classify_faces() {
    const std::size_t cap = cdt_->triangle_capacity();
    std::vector<std::size_t> comp(cap, kNone);
    std::size_t ncomp = 0;
    std::vector<cdt::TriangleId> order;
    cdt_->for_each_triangle([&](cdt::TriangleId t) { order.push_back(t); });
    for (cdt::TriangleId seed : order) {
      if (comp[seed.value] != kNone) continue;
      std::deque<cdt::TriangleId> q{seed};
      comp[seed.value] = ncomp;
      while (!q.empty()) {
        const cdt::TriangleId t = q.front();
        q.pop_front();
        const auto nb = cdt_->neighbours(t);
        for (int i = 0; i < 3; ++i) {
          if (!nb[i].valid()) continue;
          if (blocks_faces(t, i)) continue;
          if (comp[nb[i].value] == kNone) {
            comp[nb[i].value] = ncomp;
            q.push_back(nb[i]);
          }
        }
      }
      ++ncomp;
    }
    std::vector<int> vote(ncomp, -1);  // -1 none yet, else 0 / 1
    for (cdt::TriangleId t : order) {
      const auto v = cdt_->vertices(t);
      for (int i = 0; i < 3; ++i) {
        if (!blocks_faces(t, i)) continue;
        for (cdt::ConstraintOwner o : cdt_->owners(t, i)) {
          const std::optional<bool> d = domain_side_vote(o, cdt_->point(v[i]));
          if (!d) continue;
          int& w = vote[comp[t.value]];
          if (w >= 0 && w != *d) face_mismatch(o);
          w = *d;
        }
      }
    }
    std::vector<int> region(ncomp, -1);
    int next = 0;
    for (cdt::TriangleId t : order) {
      const std::size_t c = comp[t.value];
      const bool keep = vote[c] == 1;
      if (keep && region[c] < 0) region[c] = next++;
      cdt_->set_region_tag(t, keep ? region[c] + 1 : 0);
    }
    if (next == 0) throw std::logic_error("no domain face found");
  }

  // Whether the side of constraint owner o's edge where `opposite` lies (the vertex of a
  // triangle across from that edge) is domain; nullopt for virtual curves and apex edges.
  std::optional<bool> domain_side_vote(cdt::ConstraintOwner o, const Point2& opposite) const {
    if (o >= kBoxOwner) {
      const std::size_t k = o - kBoxOwner;
      return orient2d(box_[k], box_[(k + 1) % 4], opposite) > 0;  // box corners CCW
    }
    const Element& e = elements_[o / 4];
    const int l = static_cast<int>(o % 4);
    const auto& oc = e.on_curve[l];
    if (!oc || net_.curves[oc->curve].is_virtual) return std::nullopt;
    const auto& d = e.tri->domain;
    const bool inner = orient2d(d[l], d[(l + 1) % 3], opposite) > 0;  // the element is CCW
    const int beyond = side_beyond(*oc);
    return domain_.borders_domain(oc->curve, inner ? 1 - beyond : beyond);
  }

  [[noreturn]] void face_mismatch(cdt::ConstraintOwner o) const {
    const std::string what = o >= kBoxOwner ? std::string("the padded box")
                                            : net_.describe(elements_[o / 4].on_curve[o % 4]->curve);
    // With both sides enveloped the straight edges are isotopic to the curves: a bug.
    if (one_sided_) throw SideMismatch("the straight envelope edges of " + what + " do not separate the faces as the curves do");
    throw std::logic_error("face classification disagrees at " + what + " with both sides enveloped (a bug)");
  }

  void refine() {
    cdt::RefineOptions ro;
    ro.tan_min_angle = tan_linear(opt_);
    ro.tan_exempt_corner_below = ro.tan_min_angle;  // only input corners sharper than phi
    ro.rounding_k = opt_.rounding_k;
    ro.max_inserted_points = opt_.max_elements;
    ro.in_domain = [this](cdt::TriangleId t) { return cdt_->region_tag(t) > 0; };
    const cdt::RefineStats rs = cdt::refine(*cdt_, ro);
    st_.steiner_points = cdt_->live_vertex_count() - st_.cdt_vertices;
    st_.max_bits = rs.max_coordinate_bits;
  }

  // Envelope membership of every triangle: flood from the inner side of envelope edges.
  std::vector<std::size_t> envelope_of_triangles() const {
    std::vector<std::size_t> env(cdt_->triangle_capacity(), kNone);
    std::deque<cdt::TriangleId> q;
    cdt_->for_each_triangle([&](cdt::TriangleId t) {
      if (cdt_->region_tag(t) == 0 || env[t.value] != kNone) return;
      const auto v = cdt_->vertices(t);
      for (int i = 0; i < 3 && env[t.value] == kNone; ++i) {
        if (!cdt_->is_constrained(t, i)) continue;
        for (cdt::ConstraintOwner o : cdt_->owners(t, i)) {
          if (o >= kBoxOwner) continue;
          const auto& d = elements_[o / 4].tri->domain;
          const int l = static_cast<int>(o % 4);
          const int side = orient2d(d[l], d[(l + 1) % 3], cdt_->point(v[i]));
          if (side != 0 && side == orient2d(d[l], d[(l + 1) % 3], d[(l + 2) % 3])) {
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
      const auto nb = cdt_->neighbours(t);
      for (int i = 0; i < 3; ++i)
        if (nb[i].valid() && !cdt_->is_constrained(t, i) && env[nb[i].value] == kNone) {
          env[nb[i].value] = env[t.value];
          q.push_back(nb[i]);
        }
    }
    return env;
  }

  // The parameter on an input curve that runs from t_start to t_end along the network curve.
  static Rational input_parameter(const EdgeOnCurve& oc, const Rational& sigma, const Rational& t_start,
                                  const Rational& t_end) {
    const Rational s = oc.s_from + sigma * (oc.s_to - oc.s_from);
    return t_start + s * (t_end - t_start);
  }

  Mesh warp() {
    const std::vector<std::size_t> env = envelope_of_triangles();
    const int n = net_.order;
    Mesh mesh;
    mesh.order = n;
    std::map<Point2, std::size_t> index;
    auto point_index = [&](const Point2& p) {
      auto [it, fresh] = index.emplace(p, mesh.points.size());
      if (fresh) mesh.points.push_back(p);
      return it->second;
    };
    // per element: certified warp MIPS bound for sharp corners (computed once)
    std::vector<std::optional<std::optional<Rational>>> sharp_warp_mips(elements_.size());
    std::size_t max_bits = st_.max_bits;
    cdt_->for_each_triangle([&](cdt::TriangleId t) {
      const int tag = cdt_->region_tag(t);
      if (tag == 0) return;
      const auto v = cdt_->vertices(t);
      const std::array<Point2, 3> p{cdt_->point(v[0]), cdt_->point(v[1]), cdt_->point(v[2])};
      for (const Point2& x : p) max_bits = std::max({max_bits, bit_length(x.x), bit_length(x.y)});
      MeshElement me;
      me.region = tag - 1;
      BezierTriangle net;
      const Rational lin2 = linear_mips_squared(p[0], p[1], p[2]).value();
      const std::size_t ei = env[t.value];
      if (ei == kNone) {
        net = linear_triangle(p[0], p[1], p[2], n);
        me.tag = ElementTag::Free;
        me.sj_lower = Rational(1);
        me.mips_upper = sqrt_upper(lin2, 32);
        ++st_.free_elements;
      } else {
        const Element& e = elements_[ei];
        const auto& d = e.tri->domain;
        net = subtriangle(e.tri->warp, std::array<Bary, 3>{barycentric_of(p[0], d), barycentric_of(p[1], d),
                                                             barycentric_of(p[2], d)});
        me.tag = e.tag;
        me.sj_lower = opt_.rho;  // certified on the whole envelope triangle by step 2d
        if (!e.sharp) {
          me.mips_upper = envelope::composed_mips_upper(mu_g_, lin2);
        } else {
          if (!sharp_warp_mips[ei])
            sharp_warp_mips[ei] = envelope::warp_mips_upper(e.tri->warp, d, opt_.quality_depth);
          if (*sharp_warp_mips[ei]) me.mips_upper = envelope::composed_mips_upper(**sharp_warp_mips[ei], lin2);
          ++st_.sharp_corner_elements;
        }
        (e.tag == ElementTag::Corner ? st_.corner_elements : st_.curve_elements)++;
        // curve edges: element edges lying on a curve edge of the envelope triangle
        for (int l = 0; l < 3; ++l) {
          const auto& oc = e.on_curve[l];
          if (!oc || net_.curves[oc->curve].is_virtual) continue;
          const Point2& a = d[l];
          const Point2& b = d[(l + 1) % 3];
          for (int k = 0; k < 3; ++k) {
            const Point2& x = p[k];
            const Point2& y = p[(k + 1) % 3];
            if (orient2d(a, b, x) != 0 || orient2d(a, b, y) != 0) continue;
            const Rational len2 = squared_length(b - a);
            const Rational sx = dot(x - a, b - a) / len2, sy = dot(y - a, b - a) / len2;
            const NetworkCurve& nc = net_.curves[oc->curve];
            auto emit = [&](std::size_t input_index, const Rational& t_start, const Rational& t_end) {
              CurveEdge ce;
              ce.curve = input_index;
              ce.t0 = input_parameter(*oc, sx, t_start, t_end);
              ce.t1 = input_parameter(*oc, sy, t_start, t_end);
              ce.triangle = mesh.triangles.size();
              ce.edge = k;
              mesh.curve_edges.push_back(std::move(ce));
            };
            emit(nc.input_index, nc.input_t0, nc.input_t1);
            for (const CurveAlias& al : nc.aliases) emit(al.input_index, al.input_t_start, al.input_t_end);
          }
        }
      }
      if (!st_.min_sj || *me.sj_lower < *st_.min_sj) st_.min_sj = me.sj_lower;
      auto& worst = me.tag == ElementTag::Corner && elements_[ei].sharp ? st_.max_mips_sharp_corners
                                                                        : st_.max_mips_away_from_corners;
      if (me.mips_upper && (!worst || *me.mips_upper > *worst)) worst = me.mips_upper;
      for (const Point2& q : net.net) me.nodes.push_back(point_index(q));
      mesh.triangles.push_back(std::move(me));
    });
    st_.max_bits = max_bits;
    return mesh;
  }
};

}  // namespace

Mesh assemble_mesh(const CurveNetwork& net, const EnvelopeSet& env, const DomainSides& domain,
                   const MeshOptions& options, bool box_mode, AssembleStats& stats) {
  return Assembler(net, env, domain, options, box_mode, stats).run();
}

}  // namespace certmesh::pipeline
