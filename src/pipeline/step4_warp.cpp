// Step 4 of Sec. 5.2 (src/pipeline/step4_warp.hpp).
#include "step4_warp.hpp"

#include "certmesh/bezier/corner_angles.hpp"
#include "certmesh/bezier/barycentric.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/bezier/triangle_subdivision.hpp"
#include "certmesh/envelope/params.hpp"
#include "certmesh/envelope/warp_quality.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/parallel.hpp"
#include "certmesh/geom/mips.hpp"
#include "certmesh/geom/predicates.hpp"
#include "certmesh/quality/element_certificate.hpp"
#include "certmesh/quality/rational_certificate.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

namespace certmesh::pipeline {

namespace {

// The parameter on an input curve that runs from t_start to t_end along the network curve.
Rational input_parameter(const EdgeOnCurve& oc, const domain::NetworkCurve& nc, const Rational& sigma,
                         const Rational& t_start, const Rational& t_end) {
  const Rational s = nc.input_fraction(oc.s_from + sigma * (oc.s_to - oc.s_from));
  return t_start + s * (t_end - t_start);
}

// The curve_edges of element `triangle` (corners p) inside envelope element e.
void add_curve_edges(std::vector<CurveEdge>& out, std::size_t triangle, const std::array<Point2, 3>& p,
                     const EnvelopeElement& e, const CurveNetwork& net) {
  const auto& d = e.tri->domain;
  for (int l = 0; l < 3; ++l) {
    const auto& oc = e.on_curve[l];
    if (!oc || net.curves[oc->curve].is_virtual) continue;
    const Point2& a = d[l];
    const Point2& b = d[(l + 1) % 3];
    for (int k = 0; k < 3; ++k) {
      const Point2& x = p[k];
      const Point2& y = p[(k + 1) % 3];
      if (orient2d(a, b, x) != 0 || orient2d(a, b, y) != 0) continue;
      const Rational len2 = squared_length(b - a);
      const Rational sx = dot(x - a, b - a) / len2, sy = dot(y - a, b - a) / len2;
      const NetworkCurve& nc = net.curves[oc->curve];
      const Rational rho = piece_moebius_factor(net, *oc);
      const Rational fx = moebius_parameter(rho, sx), fy = moebius_parameter(rho, sy);
      auto emit = [&](std::size_t input_index, const Rational& t_start, const Rational& t_end) {
        out.push_back({input_index, input_parameter(*oc, nc, fx, t_start, t_end), input_parameter(*oc, nc, fy, t_start, t_end),
                       triangle, k});
      };
      emit(nc.input_index, nc.input_t0, nc.input_t1);
      for (const domain::CurveAlias& al : nc.aliases) emit(al.input_index, al.input_t_start, al.input_t_end);
    }
  }
}

// One domain triangle of the linear mesh, in the CDT's triangle order.
struct LinearTriangle {
  std::array<Point2, 3> p;
  std::size_t envelope;  // envelope element holding it (kNone: free)
  int region;
};

// Where a vertex of the linear mesh goes when a warp moves it: the image and weight of the
// homogeneous warp of an envelope holding it. NearUnitEnds pieces (bezier/weighted_curve.hpp)
// make the straight sides of envelopes rational segments of their end weights, so a vertex
// on such a side moves along it; a free triangle with such a vertex is then the projective
// triangle of the images and weights, which restricts to the same segment on that side.
struct VertexImage {
  Point2 point;
  Rational weight;
};
using VertexImages = std::unordered_map<Point2, VertexImage, Point2Hash>;

// One warped element before its control points get indices.
struct WarpedTriangle {
  BezierTriangle bez;
  BernsteinTriangle<Rational> weights{0, {}};  // rational elements: per control point; empty: all 1
  MeshElement me;  // without nodes
  bool sharp = false;
  std::vector<CurveEdge> curve_edges;
};

// Warps and certifies the triangles of a linear mesh: warp() is a pure function of one
// triangle (run on any thread), add() merges its result into the mesh in triangle order.
class TriangleWarper {
 public:
  // sharp_warp_mips: per envelope element, its certified warp MIPS bound where it is exempt
  // and holds a triangle (computed beforehand, so that warp() only reads).
  // images: the moved vertices of free triangles (empty when no warp moves one).
  // identity: per envelope element, whether its warp is the identity (identity_warps).
  TriangleWarper(const LinearMesh& m, const CurveNetwork& net, const MeshParams& params,
                 std::vector<std::optional<Rational>> sharp_warp_mips, VertexImages images, std::vector<char> identity)
      : m_(m),
        net_(net),
        params_(params),
        sharp_warp_mips_(std::move(sharp_warp_mips)),
        images_(std::move(images)),
        identity_(std::move(identity)) {}

  // The element over t as the index-th element of the mesh; LimitError (--max-bits) when
  // one of its control points is too wide.
  WarpedTriangle warp(const LinearTriangle& t, std::size_t index) const {
    WarpedTriangle w = warped(t, index);
    // exact: the control legs at the corners (a linear free element's are its edges)
    const bool linear = t.envelope == kNone && w.weights.net.empty();
    w.me.angle_lower = linear ? smallest_corner_angle_cot(t.p[0], t.p[1], t.p[2]) : smallest_corner_angle_cot(w.bez);
    std::size_t bits = 0;
    for (const Point2& q : w.bez.net) bits = std::max({bits, bit_length(q.x), bit_length(q.y)});
    check_bits(bits, params_, "the control points of step 4 (element " + std::to_string(index) + ")");
    return w;
  }

  void add(Mesh& mesh, WarpedTriangle&& w, ElementStats& stats) {
    MeshElement& me = w.me;
    shorten_claims(me);
    if (me.tag == ElementTag::Free) ++stats.free_elements;
    else (me.tag == ElementTag::Corner ? stats.corner_elements : stats.curve_elements)++;
    stats.sharp_corner_elements += w.sharp;
    if (!stats.min_sj || *me.sj_lower < *stats.min_sj) stats.min_sj = me.sj_lower;
    auto& worst = w.sharp ? stats.max_mips_sharp_corners : stats.max_mips_away_from_corners;
    if (me.mips_upper && (!worst || *me.mips_upper > *worst)) worst = me.mips_upper;
    for (std::size_t g = 0; g < w.bez.net.size(); ++g)
      me.nodes.push_back(point_index(mesh, std::move(w.bez.net[g]), w.weights.net.empty() ? one_ : w.weights.net[g]));
    for (CurveEdge& c : w.curve_edges) mesh.curve_edges.push_back(std::move(c));
    mesh.triangles.push_back(std::move(me));
  }

  // The per-point weights once every element is in: left empty when all are 1, so that a
  // polynomial mesh is written as before (model/mesh.hpp).
  void finish(Mesh& mesh) {
    if (rational_points_) mesh.point_weights = std::move(weights_);
  }

 private:
  const LinearMesh& m_;
  const CurveNetwork& net_;
  const MeshParams& params_;
  std::vector<std::optional<Rational>> sharp_warp_mips_;
  VertexImages images_;
  std::vector<char> identity_;
  std::unordered_map<Point2, std::size_t, Point2Hash> index_;  // exact points to their index
  std::vector<Rational> weights_;  // per mesh point
  bool rational_points_ = false;   // some weight differs from 1
  const Rational one_{1};

  // The claims as written: exact when short, else short bounds on the safe side that still
  // meet rho and mu (exact/bits.hpp), so that long joint weights do not make files that a
  // reader's number limit refuses.
  void shorten_claims(MeshElement& me) const {
    if (me.sj_lower) me.sj_lower = short_lower_bound(*me.sj_lower, params_.options.rho);
    if (me.mips_upper) me.mips_upper = short_upper_bound(*me.mips_upper, params_.options.mu);
    if (me.angle_lower) me.angle_lower = short_upper_bound(*me.angle_lower);  // a cot: larger is safe
  }

  WarpedTriangle warped(const LinearTriangle& t, std::size_t index) const {
    WarpedTriangle w;
    const auto& p = t.p;
    w.me.region = t.region;
    const Rational lin2 = linear_mips_squared(p[0], p[1], p[2]).value();
    if (t.envelope == kNone) {
      w.me.tag = ElementTag::Free;
      if (!moved_free_triangle(t, w)) {
        w.bez = linear_triangle(p[0], p[1], p[2], net_.order);
        w.me.sj_lower = Rational(1);
        w.me.mips_upper = free_mips_upper(lin2);
      }
      return w;
    }
    const EnvelopeElement& e = m_.elements[t.envelope];
    if (identity_[t.envelope]) {
      // the restriction of the identity: the net the subdivision would give, without it
      w.bez = linear_triangle(p[0], p[1], p[2], e.tri->warp.degree);
    } else {
      const auto& d = e.tri->domain;
      const std::array<Bary, 3> corners{barycentric_of(p[0], d), barycentric_of(p[1], d), barycentric_of(p[2], d)};
      if (e.tri->is_rational()) {
        // the restriction of the homogeneous warp, projected (rational_triangle.hpp)
        RationalBezierTriangle r = subtriangle(e.tri->rational(), corners);
        w.bez = std::move(r.poles);
        w.weights = std::move(r.weights);
      } else {
        w.bez = subtriangle(e.tri->warp, corners);
      }
    }
    w.me.tag = e.tag;
    w.me.sj_lower = params_.options.rho;  // certified on the whole envelope triangle by step 2d
    w.sharp = w.me.sharp_corner = e.exempt();
    if (e.tag != ElementTag::Corner)
      w.me.mips_upper = envelope::composed_mips_upper(params_.mu_g, lin2);
    else if (e.corner_mips_limit)
      w.me.mips_upper = envelope::composed_mips_upper(*e.corner_mips_limit, lin2);
    else if (sharp_warp_mips_[t.envelope])
      w.me.mips_upper = envelope::composed_mips_upper(*sharp_warp_mips_[t.envelope], lin2);
    // The composition bound assumes the element's angles are at least its envelope's
    // (Sec. 5.4.1); the refinement's sharp-corner exemption can keep a triangle whose
    // shortest edge spans two envelope edges at a corner without that (cdt/refine.hpp):
    // such an element gets its own certificate of the Bézier triangle instead.
    if (!w.sharp && w.me.mips_upper && *w.me.mips_upper > params_.options.mu) {
      const ElementCertificate own = w.weights.net.empty() ? certify_element(w.bez, {}, 32)
                                                           : certify_element(RationalBezierTriangle{w.bez, w.weights}, {}, 32);
      if (own.mips_upper && *own.mips_upper < *w.me.mips_upper) w.me.mips_upper = own.mips_upper;
    }
    add_curve_edges(w.curve_edges, index, p, e, net_);
    return w;
  }

  // A free triangle with a moved vertex (VertexImages): the projective triangle, with its
  // own certificate; false when no vertex moved.
  bool moved_free_triangle(const LinearTriangle& t, WarpedTriangle& w) const {
    std::array<Point2, 3> corners = t.p;
    std::array<Rational, 3> weights{Rational(1), Rational(1), Rational(1)};
    bool moved = false;
    for (int l = 0; l < 3; ++l) {
      const auto it = images_.find(t.p[l]);
      if (it == images_.end()) continue;
      corners[l] = it->second.point;
      weights[l] = it->second.weight;
      moved = true;
    }
    if (!moved) return false;
    RationalBezierTriangle r = projective_triangle(corners, weights, net_.order);
    const ElementCertificate own = certify_element(r, {}, 32);
    w.me.sj_lower = own.valid == Certainty::Holds && own.sj_lower ? *own.sj_lower : Rational(0);
    w.me.mips_upper = own.mips_upper;
    w.bez = std::move(r.poles);
    w.weights = std::move(r.weights);
    return true;
  }

  // Most nodes are shared with earlier elements: try_emplace copies nothing for those.
  // Points are stored once with one weight: elements sharing an edge restrict one
  // homogeneous map to it (or meet on a curve piece's shared normalised net, on straight
  // edges of weight 1, or on the rational segment of an envelope side, VertexImages), so a
  // second weight at the same point is a bug, not an input problem.
  std::size_t point_index(Mesh& mesh, Point2&& p, const Rational& weight) {
    auto [it, fresh] = index_.try_emplace(std::move(p), mesh.points.size());
    if (fresh) {
      mesh.points.push_back(it->first);
      weights_.push_back(weight);
      rational_points_ = rational_points_ || weight != 1;
    } else if (weights_[it->second] != weight) {
      throw std::logic_error("step 4: mesh point " + std::to_string(it->second) + " gets two different weights");
    }
    return it->second;
  }
};

// The domain triangles of the linear mesh in the CDT's order, with their envelope element.
std::vector<LinearTriangle> linear_triangles(const LinearMesh& linear) {
  const std::vector<std::size_t> env = envelope_of_triangles(linear);
  std::vector<LinearTriangle> out;
  linear.cdt.for_each_triangle([&](cdt::TriangleId t) {
    const int tag = linear.cdt.region_tag(t);
    if (tag == 0) return;
    const auto v = linear.cdt.vertices(t);
    out.push_back({{linear.cdt.point(v[0]), linear.cdt.point(v[1]), linear.cdt.point(v[2])}, env[t.value], tag - 1});
  });
  return out;
}

// The certified warp MIPS bound of every exempt corner element that holds a triangle.
std::vector<std::optional<Rational>> sharp_warp_bounds(const LinearMesh& m, const std::vector<LinearTriangle>& tris,
                                                       const MeshParams& params, const RunObserver& observer) {
  std::vector<char> used(m.elements.size(), 0);
  for (const LinearTriangle& t : tris)
    if (t.envelope != kNone && m.elements[t.envelope].exempt()) used[t.envelope] = 1;
  std::vector<std::optional<Rational>> bound(m.elements.size());
  parallel_for(params.options.threads, m.elements.size(), [&](std::size_t e) {
    if (!used[e]) return;
    observer.check_time();
    bound[e] = envelope::warp_mips_bound(*m.elements[e].tri, params.options.quality_depth);
  });
  return bound;
}

// Per envelope element: its warp is the identity on its domain (a straight piece's envelope,
// envelope/warp.hpp), so that its triangles are elevated, not subdivided.
std::vector<char> identity_warps(const LinearMesh& m, const MeshParams& params) {
  std::vector<char> identity(m.elements.size(), 0);
  parallel_for(params.options.threads, m.elements.size(), [&](std::size_t e) {
    const envelope::EnvelopeTriangle& t = *m.elements[e].tri;
    identity[e] = !t.is_rational() && is_identity_on(t.warp, t.domain);
  });
  return identity;
}

// The images of the free triangles' vertices that an envelope's warp moves: only
// NearUnitEnds networks have any (elsewhere the straight sides of envelopes are identities).
VertexImages moved_vertices(const LinearMesh& m, const std::vector<LinearTriangle>& tris, const CurveNetwork& net) {
  VertexImages images;
  if (net.pieces == PieceWeights::UnitEnds) return images;
  std::unordered_map<Point2, char, Point2Hash> free_vertex;
  for (const LinearTriangle& t : tris)
    if (t.envelope == kNone)
      for (const Point2& x : t.p) free_vertex.emplace(x, 0);
  for (const LinearTriangle& t : tris) {
    if (t.envelope == kNone) continue;
    const envelope::EnvelopeTriangle& e = *m.elements[t.envelope].tri;
    if (!e.is_rational()) continue;
    for (const Point2& x : t.p) {
      const auto it = free_vertex.find(x);
      if (it == free_vertex.end() || it->second) continue;
      it->second = 1;
      const Bary u = barycentric_of(x, e.domain);
      VertexImage image{evaluate(e.rational(), u), evaluate(e.weights, u)};
      if (image.weight != 1 || image.point != x) images.emplace(x, std::move(image));
    }
  }
  return images;
}

}  // namespace

Mesh warp_linear_mesh(const LinearMesh& linear, const CurveNetwork& net, const MeshParams& params, ElementStats& stats,
                      const RunObserver& observer) {
  const std::vector<LinearTriangle> tris = linear_triangles(linear);
  if (tris.size() > params.options.max_elements)
    throw LimitError("the linear mesh of step 3 has " + std::to_string(tris.size()) + " triangles, above --max-elements " +
                         std::to_string(params.options.max_elements),
                     "--max-elements");
  Mesh mesh;
  mesh.order = net.order;
  TriangleWarper warper(linear, net, params, sharp_warp_bounds(linear, tris, params, observer),
                        moved_vertices(linear, tris, net), identity_warps(linear, params));
  std::size_t max_bits = stats.max_bits;
  for (const LinearTriangle& t : tris)
    for (const Point2& x : t.p) max_bits = std::max({max_bits, bit_length(x.x), bit_length(x.y)});
  // Blocks bound the memory of warped elements waiting for their merge.
  constexpr std::size_t kBlock = 4096;
  std::vector<WarpedTriangle> block;
  for (std::size_t b0 = 0; b0 < tris.size(); b0 += kBlock) {
    const std::size_t n = std::min(kBlock, tris.size() - b0);
    block.assign(n, WarpedTriangle{});
    parallel_for(params.options.threads, n, [&](std::size_t i) {
      observer.check_time();
      block[i] = warper.warp(tris[b0 + i], b0 + i);
    });
    for (WarpedTriangle& w : block) warper.add(mesh, std::move(w), stats);
  }
  warper.finish(mesh);
  stats.max_bits = max_bits;
  return mesh;
}

}  // namespace certmesh::pipeline
