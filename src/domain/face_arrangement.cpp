// The faces of a curve arrangement (src/domain/face_arrangement.hpp).
#include "face_arrangement.hpp"

#include "certmesh/bezier/curve_ray.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/bezier/weighted_curve.hpp"

#include <numeric>
#include <optional>
#include <stdexcept>

namespace certmesh::domain {

namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

bool in_box(const Point2& p, const BoundingBox& b) {
  return b.lo.x <= p.x && p.x <= b.hi.x && b.lo.y <= p.y && p.y <= b.hi.y;
}

}  // namespace

FaceArrangement::FaceArrangement(const CurveNetwork& net) : net_(net) {
  trace_cycles();
  find_components();
  face_ = faces_of_cycles();
}

std::size_t FaceArrangement::face_at(const Point2& p) const {
  const std::optional<std::size_t> best = innermost_cycle_around(p, kNone);
  return best ? face_[*best] : 0;
}

std::optional<std::size_t> FaceArrangement::innermost_cycle_around(const Point2& p, std::size_t skip) const {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < cycles_.size(); ++i) {
    const Cycle& cy = cycles_[i];
    if (!cy.bounded || cy.component == skip || !in_box(p, cy.box)) continue;
    if (best && (cycles_[*best].component == cy.component || inside_of(cycles_[*best], cy))) continue;
    if (inside(p, cy)) best = i;
  }
  return best;
}

std::size_t FaceArrangement::end_position(std::size_t joint, std::size_t curve, bool at_start) const {
  const Joint& j = net_.joints[joint];
  for (std::size_t k = 0; k < j.ends.size(); ++k)
    if (j.ends[k].curve == curve && j.ends[k].at_start == at_start) return k;
  throw std::logic_error("curve end missing at its joint");
}

// The dart that continues the boundary of the face on the Left of dart d.
std::size_t FaceArrangement::next_dart(std::size_t d) const {
  const std::size_t c = d / 2;
  const bool forward = d % 2 == 0;
  const std::size_t ji = forward ? net_.end_joint[c] : net_.start_joint[c];
  const Joint& j = net_.joints[ji];
  const std::size_t k = end_position(ji, c, !forward);
  const CurveEnd& e = j.ends[(k + j.ends.size() - 1) % j.ends.size()];
  return 2 * e.curve + (e.at_start ? 0 : 1);
}

void FaceArrangement::trace_cycles() {
  const std::size_t darts = 2 * net_.curves.size();
  cycle_of_.assign(darts, kNone);
  for (std::size_t d0 = 0; d0 < darts; ++d0) {
    if (cycle_of_[d0] != kNone) continue;
    Cycle cy;
    std::vector<Point2> poles;
    for (std::size_t d = d0; cycle_of_[d] == kNone; d = next_dart(d)) {
      cycle_of_[d] = cycles_.size();
      cy.darts.push_back(d);
      const NetworkCurve& nc = net_.curves[d / 2];
      cy.area_exact = cy.area_exact && !nc.is_rational();
      poles.insert(poles.end(), nc.curve.poles.begin(), nc.curve.poles.end());
    }
    // The sign of the area: exact, or from bounds halved until they exclude 0.
    for (int halvings = 2;; ++halvings) {
      Rational lo = 0, hi = 0;
      for (std::size_t d : cy.darts) {
        const NetworkCurve& nc = net_.curves[d / 2];
        const XdyBounds b = x_dy_bounds(nc.curve, nc.weights, halvings);
        lo += d % 2 == 0 ? b.lo : -b.hi;
        hi += d % 2 == 0 ? b.hi : -b.lo;
      }
      if (cy.area_exact || lo > 0 || hi <= 0) {
        cy.bounded = lo > 0;
        cy.area = cy.bounded ? lo : hi;
        break;
      }
      if (halvings >= 16)
        throw std::logic_error("the orientation of a cycle of rational curves stayed undecided after 2^16 pieces");
    }
    cy.box = bounding_box(poles);
    cycles_.push_back(std::move(cy));
  }
}

void FaceArrangement::find_components() {
  std::vector<std::size_t> parent(net_.joints.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t c = 0; c < net_.curves.size(); ++c) parent[find(net_.start_joint[c])] = find(net_.end_joint[c]);
  std::vector<std::size_t> id(net_.joints.size(), kNone);
  std::size_t count = 0;
  for (Cycle& cy : cycles_) {
    const std::size_t root = find(net_.start_joint[cy.darts.front() / 2]);
    if (id[root] == kNone) id[root] = count++;
    cy.component = id[root];
  }
  outer_of_.assign(count, kNone);
  for (std::size_t i = 0; i < cycles_.size(); ++i) {
    if (cycles_[i].bounded) {
      ++bounded_count_;
      continue;
    }
    if (outer_of_[cycles_[i].component] != kNone)
      throw std::logic_error("two outer boundaries in one component of the curve network");
    outer_of_[cycles_[i].component] = i;
  }
}

// Whether p lies inside the closed chain of curves of a cycle, by the parity of the
// crossings of a ray; rays that are degenerate for some curve are replaced by the next
// direction of a fixed sequence (only finitely many directions from p are degenerate).
bool FaceArrangement::inside(const Point2& p, const Cycle& cy) const {
  for (long i = 0; i < 4096; ++i) {
    const Point2 dir(Rational(1), Rational(i % 2 == 0 ? i / 2 : -(i + 1) / 2));
    std::size_t crossings = 0;
    bool degenerate = false;
    for (std::size_t d : cy.darts) {
      const NetworkCurve& nc = net_.curves[d / 2];
      const auto n = ray_crossings(p, dir, seen_from(nc.curve, nc.weights, p));
      if (!n) {
        degenerate = true;
        break;
      }
      crossings += static_cast<std::size_t>(*n);
    }
    if (!degenerate) return crossings % 2 == 1;
  }
  throw std::logic_error("no ray from a joint avoids the joints and tangents of a curve loop");
}

bool FaceArrangement::inside_of(const Cycle& a, const Cycle& b) const {
  if (a.area_exact && b.area_exact) return a.area <= b.area;
  return inside(net_.curves[a.darts.front() / 2].curve.front(), b);
}

// Face index per cycle: 0 the unbounded face, then one per bounded cycle.
std::vector<std::size_t> FaceArrangement::faces_of_cycles() const {
  std::vector<std::size_t> face(cycles_.size(), 0);
  std::size_t next = 1;
  for (std::size_t i = 0; i < cycles_.size(); ++i)
    if (cycles_[i].bounded) face[i] = next++;
  for (std::size_t comp = 0; comp < outer_of_.size(); ++comp) {
    const std::size_t outer = outer_of_[comp];
    const Point2& p = net_.curves[cycles_[outer].darts.front() / 2].curve.front();
    const std::optional<std::size_t> best = innermost_cycle_around(p, comp);
    face[outer] = best ? face[*best] : 0;
  }
  return face;
}

}  // namespace certmesh::domain
