// certmesh/bezier/curve_intersection.hpp — exact intersection tests of Bézier curves by
// subdivision (input assumption of paper Sec. 3.1: curves meet only at end points;
// envelope conflicts of Sec. 5.2 step (2e) reuse it).
//
// Pairs of pieces (a over [a0, a1], b over [b0, b1]) are halved at 1/2, breadth first,
// and each pair is decided by exact tests, cheapest first:
//   1. end points: a common piece end that is not an end of both curves (T-contact,
//      crossing at a dyadic parameter) is an exact common point -> Intersect;
//      identical pieces (also run backwards) -> Intersect with overlap = true;
//   2. bounding boxes, then convex hulls of the poles, strictly apart -> nothing here;
//   3. joint (a piece end that is an end of both curves, P): the pieces' poles seen from
//      P span two pointed cones; if they share no ray the pieces meet only at P:
//
//            b ..        cone of b             if both curves leave P in the same
//           /   ..                             direction (zero angle at the joint)
//          P------- a    cone of a             the pair is Undecided, with
//                                              tangent_at_joint = true (never split)
//   4. crossing certificate: with T the strip parallel to b's chord holding b's poles and
//      U the strip parallel to a's chord holding a's poles, a's ends strictly outside T on
//      opposite sides and b's ends strictly outside U on opposite sides prove a crossing
//      inside the parallelogram T n U (two paths joining opposite sides must meet); tried
//      also with a piece widened around a subdivision point, so that crossings at a dyadic
//      parameter of only one curve are found;
//   5. otherwise halve both (until max_depth: Undecided with that pair).
// Before answering Undecided, an exact test looks for an end point of one curve on the
// other at a parameter in (0, 1) (T-contact at a non-dyadic parameter: a root of
// gcd(x - E.x, y - E.y), polynomial.hpp); found -> Intersect with that exact point.
// Partially coincident arcs are found that way too (an end of one lies inside the
// other), as Intersect without the overlap flag. Not decided: tangential contacts between
// interiors at non-dyadic parameters, and the same arc under different parameterisations
// with the same end points (e.g. c(t^2) against c(t)): Undecided at max_depth, or when
// more than 4096 pairs are alive on one level.
// Two straight segments (degree 1) are decided exactly by geom/segment.hpp; a straight
// segment (degree 1, or elevated from degree 1) against a curve not on its line is
// decided exactly by intersect_segment_curve (tangencies included).
//
// Result: Intersect (with the pair, and the exact point when one is known) as soon as one
// is found; else Undecided if any pair stayed open; else MeetAtSharedEndpoints if the
// curves meet at joints only; else Disjoint.
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/bezier/weighted_curve.hpp"

#include <optional>
#include <vector>

namespace certmesh {

enum class IntersectionKind { Disjoint, MeetAtSharedEndpoints, Intersect, Undecided };

const char* to_string(IntersectionKind kind);

// Parameter intervals [a0, a1] of the first and [b0, b1] of the second curve.
struct ParameterBox {
  Rational a0{0}, a1{1}, b0{0}, b1{1};
};

struct CurveIntersection {
  IntersectionKind kind = IntersectionKind::Undecided;
  // Intersect: contains a common point that is not a joint (a0 == a1 and b0 == b1 when it
  // is exact). Undecided: the first pair left open.
  ParameterBox where;
  std::optional<Point2> point;    // the exact common point, when known (tangent_at_joint: that joint)
  bool overlap = false;           // identical pieces: the curves share a whole arc
  bool tangent_at_joint = false;  // Undecided because of a zero angle at a joint
  std::vector<Point2> joints;     // shared end points where the curves were seen to meet
};

// Both curves need >= 2 poles, not all equal (InputError). Degrees may differ.
// Rational curves: the poles with their weights (bezier/weighted_curve.hpp; empty: the
// polynomial curve). Every test above reads only hulls, cones of control vectors and end
// points, which positive weights leave valid; the halves are split in homogeneous
// coordinates, the T-contact root test runs on the numerator X(t) - E.x w(t) (the curve
// seen from E, weighted_curve.hpp seen_from), and the exact segment tests are used only
// when the other curve is polynomial.
CurveIntersection intersect(const BezierCurve& a, const BezierCurve& b, int max_depth = 24,
                            const std::vector<Rational>& a_weights = {}, const std::vector<Rational>& b_weights = {});

// Exact answer for the segment p -> q (as the first curve, parameter s) against c (second,
// parameter t): the roots of f(t) = cross(q - p, c(t) - p) in [0, 1] are isolated (Sturm)
// and each is kept iff 0 <= s(t) <= 1 there, decided exactly (polynomial.hpp); joints are
// common end points. Irrational roots are bracketed to width <= 2^-max_depth (s too when
// it is monotone there, else [0, 1]). nullopt when c lies on the line through p and q.
// Never Undecided; tangent_at_joint is never set (a tangent joint is decided too).
std::optional<CurveIntersection> intersect_segment_curve(const Point2& p, const Point2& q, const BezierCurve& c,
                                                         int max_depth = 24);

enum class SelfIntersectionKind { Simple, Intersect, Undecided };

const char* to_string(SelfIntersectionKind kind);

struct SelfIntersection {
  SelfIntersectionKind kind = SelfIntersectionKind::Undecided;
  // Intersect: [a0, a1] x [b0, b1] (a1 <= b0) holds parameters s < t with c(s) == c(t);
  // Undecided: the open pair. Simple: unused.
  ParameterBox where;
  std::optional<Point2> point;
  bool overlap = false;  // the curve runs back over itself
  bool closed = false;   // p_0 == p_n: that end contact is not counted as an intersection
};

// A closed curve (p_0 == p_n) is Simple when it meets itself only there. Certificate for
// a piece: its hodograph cone is < 180°, so the piece is strictly monotone in a direction;
// otherwise halve and test both halves and the pair (sharing the middle point).
// Rational c: its weights (the cone of the control legs encloses its tangents as well).
SelfIntersection self_intersection(const BezierCurve& c, int max_depth = 16, const std::vector<Rational>& weights = {});

}  // namespace certmesh
