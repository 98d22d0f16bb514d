// Steps 1 and 2 of Sec. 5.2 (src/pipeline/step2_loop.hpp).
#include "step2_loop.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/exact/error.hpp"
#include "step1_corners.hpp"
#include "step2_criteria.hpp"
#include "step2e_disjoint.hpp"
#include "step2_merge.hpp"
#include "split_parameter.hpp"

#include <algorithm>

namespace certmesh::pipeline {

namespace {

void bisect(EnvelopeSet& set, const CurveNetwork& net, std::size_t pi, const MeshParams& params,
            bool for_neighbours) {
  if (++set.stats.bisections > params.options.max_bisections)
    throw LimitError("more than " + std::to_string(params.options.max_bisections) +
                         " curve bisections (--max-bisections); last at " + net.describe(set.pieces[pi].curve),
                     "--max-bisections");
  Piece& p = set.pieces[pi];
  p.alive = false;
  p.split_for_neighbours = for_neighbours;
  p.halves = std::array<std::size_t, 2>{set.pieces.size(), set.pieces.size() + 1};
  // t of the piece's own [0, 1]: the halves are exact restrictions to [s0, mid], [mid, s1]
  const Rational t = split_parameter(p.bez, params.options.split);
  if (t != Rational(1, 2)) ++set.stats.off_center_splits;
  const Rational s0 = p.s0, s1 = p.s1, mid = s0 + t * (s1 - s0);
  Piece left, right;
  left.curve = right.curve = p.curve;
  left.s0 = s0;
  left.s1 = right.s0 = mid;
  right.s1 = s1;
  if (p.weights.empty()) {
    auto [a, b] = split(p.bez, t);
    left.bez = std::move(a);
    right.bez = std::move(b);
  } else {  // normalised again from the network curve (a split keeps the degree, not the end weights)
    WeightedCurve a = piece_curve(net, p.curve, s0, mid), b = piece_curve(net, p.curve, mid, s1);
    left.bez = std::move(a.curve);
    left.weights = std::move(a.weights);
    right.bez = std::move(b.curve);
    right.weights = std::move(b.weights);
  }
  set.pieces.push_back(std::move(left));
  set.pieces.push_back(std::move(right));
}

// Every alive piece becomes at least one element: a run whose pieces outnumber
// --max-elements is stopped here, in step 2, not after it.
void check_piece_count(const EnvelopeSet& set, const MeshParams& params) {
  const std::size_t alive = static_cast<std::size_t>(
      std::count_if(set.pieces.begin(), set.pieces.end(), [](const Piece& p) { return p.alive; }));
  if (alive > params.options.max_elements)
    throw LimitError("step 2 has " + std::to_string(alive) + " curve pieces, each at least one element: above --max-elements " +
                         std::to_string(params.options.max_elements),
                     "--max-elements");
}

// for_neighbours: the marks come from 2b or 2e (every alive piece has its envelopes).
void refine_marked(EnvelopeSet& set, const CurveNetwork& net, const RefinementMarks& marks, const MeshParams& params,
                   const RunObserver& obs, bool for_neighbours) {
  for (std::size_t pi : marks.pieces) bisect(set, net, pi, params, for_neighbours);
  for (std::size_t ji : marks.joints) shrink_corner(set, net, ji, params, obs);
  check_piece_count(set, params);
}

std::string progress_line(const EnvelopeSet& set, std::size_t triangles, const RefinementMarks& marks) {
  const EnvelopeStats& st = set.stats;
  return "step 2: " + std::to_string(triangles) + " envelope triangles, " + std::to_string(marks.pieces.size()) +
         " to bisect, " + std::to_string(marks.joints.size()) + " corners to shrink (so far: no apex " +
         std::to_string(st.fail_apex) + ", sj " + std::to_string(st.fail_sj) + ", mips " + std::to_string(st.fail_mips) +
         ", outer angle " + std::to_string(st.fail_outer_angle) + ", overlap " + std::to_string(st.fail_overlap) + ")";
}

// The bisection loop of step 2, on a set fresh from step 1.
void bisection_loop(EnvelopeSet& set, const CurveNetwork& net, const MeshParams& params, RunObserver& obs,
                    DisjointEnvelopes& disjoint) {
  OuterAngleCache outer_angles;
  for (;;) {
    obs.check_time();
    ++set.stats.iterations;
    RefinementMarks marks;
    {
      auto timer = obs.time(&StepTimes::step2ad);
      build_curve_envelopes(set, params, marks, obs);
    }
    if (marks.empty()) {
      const std::vector<EnvelopeTriangleView> tris = envelope_triangles(set);
      {
        auto timer = obs.time(&StepTimes::step2b);
        check_outer_angles(set, tris, params, marks, outer_angles);
      }
      {
        auto timer = obs.time(&StepTimes::step2e);
        if (marks.empty()) disjoint.check(set, tris, marks, obs, params.options.threads);
      }
      if (marks.empty()) {
        obs.progress("step 2: " + std::to_string(tris.size()) + " envelope triangles, done after " +
                     std::to_string(set.stats.bisections) + " bisections");
        return;
      }
      obs.progress(progress_line(set, tris.size(), marks));
      refine_marked(set, net, marks, params, obs, true);
      continue;
    }
    refine_marked(set, net, marks, params, obs, false);
  }
}

FailureState failure_of(const EnvelopeSet& set) {
  FailureState state;
  state.step = "steps 1-2 (envelopes)";
  for (const EnvelopeTriangleView& t : envelope_triangles(set)) {
    state.triangles.push_back(t.v);
    state.corner.push_back(t.is_corner);
  }
  return state;
}

}  // namespace

EnvelopeSet construct_envelopes(CurveNetwork& net, const DomainSides& sides, const MeshParams& params,
                                RunObserver& observer, const std::string& source) {
  EnvelopeSet set;
  set.sides = sides;
  try {
    {
      auto timer = observer.time(&StepTimes::step1);
      observer.enter("step 1 (corner envelopes)");
      set.stats.virtual_curves = add_virtual_bisectors(net, sides, params);
      build_corner_envelopes(set, net, params, observer);
    }
    observer.enter("step 2 (envelopes)");
    DisjointEnvelopes disjoint(net, set, params.options.lambda, source);
    bisection_loop(set, net, params, observer, disjoint);
    if (params.options.merge_envelopes) {
      auto timer = observer.time(&StepTimes::step2_merge);
      set.stats.merged_pieces = merge_pieces(set, disjoint, params, observer);
      // a pass that finds nothing to refine: 2a-2e hold for the merged set as for any other
      bisection_loop(set, net, params, observer, disjoint);
    }
  } catch (const LimitError&) {
    observer.set_failure(failure_of(set));
    throw;
  }
  std::vector<Piece> alive;
  for (Piece& p : set.pieces)
    if (p.alive) alive.push_back(std::move(p));
  std::sort(alive.begin(), alive.end(),
            [](const Piece& a, const Piece& b) { return a.curve < b.curve || (a.curve == b.curve && a.s0 < b.s0); });
  set.pieces = std::move(alive);
  return set;
}

}  // namespace certmesh::pipeline
