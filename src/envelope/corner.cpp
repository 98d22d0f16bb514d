#include "certmesh/envelope/corner.hpp"

#include "certmesh/bezier/barycentric_extension.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/envelope/warp_quality.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/angle.hpp"
#include "certmesh/geom/predicates.hpp"
#include "certmesh/quality/certified_tests.hpp"

#include <string>
#include <utility>

namespace certmesh::envelope {

namespace {

constexpr int kTighteningsBeforeLine1 = 8;  // bracket width <= 2^-8
constexpr int kMaxTighteningsPerRadius = 64;

std::string joint_name(const Point2& p0) {
  return "joint (" + to_decimal(p0.x) + ", " + to_decimal(p0.y) + ")";
}

bool is_zero(const Point2& v) { return v.x.sign() == 0 && v.y.sign() == 0; }

// Direction of travel along c at t (away from the joint). A vanishing derivative at an
// end falls back to the first nonzero control vector (curve_shape.hpp).
Point2 forward_tangent(const BezierCurve& c, const std::vector<Rational>& w, const Rational& t) {
  Point2 d = derivative_at(c, w, t);
  if (!is_zero(d)) return d;
  if (t.sign() == 0) return start_tangent(c);
  if (t == 1) return -end_tangent(c);
  throw InputError("corner envelope: curve with vanishing derivative at t = " + to_decimal(t));
}

struct Bracket {
  Rational t_s{0};
  Rational t_q{1};
  Point2 s, q;          // c(t_s), c(t_q)
  Point2 ts, tq;        // forward tangents there
};

struct Sector {
  std::size_t i, j;  // c_i -> c_j counter-clockwise
};

void set_point(const BezierCurve& c, const std::vector<Rational>& w, const Rational& t, Point2& p, Point2& tangent) {
  p = evaluate(c, w, t);
  tangent = forward_tangent(c, w, t);
}

// The corner triangle's curved edge when the caller gives none (corner.hpp CornerEdge).
WeightedCurve curve_edge(const BezierCurve& c, const std::vector<Rational>& w, const Rational& from, const Rational& to) {
  if (w.empty()) return restrict_to(c, w, from, to);
  return with_unit_end_weights(restrict_to(as_rational(c, w), from, to));
}

// The outer angle at `at` (forward tangent `tangent`) towards `other` is in
// [90, 180 - phi], with `other` on the sector side (left of the tangent when left).
bool outer_angle_ok(const Point2& at, const Point2& tangent, const Point2& other, bool left,
                    const RationalAngle& upper) {
  const Point2 e = other - at;
  if (is_zero(e)) return false;
  const int turn = sign_of(cross(tangent, e));
  if (left ? turn <= 0 : turn >= 0) return false;
  return angle_at_least(tangent, e, right_angle()) && angle_at_most(tangent, e, upper);
}

// Line 1 of Algorithm 1 for one side of a sector: with x the true circle points,
// alpha_a in [180 - gamma_a, delta_a]; gamma_a <= phi or delta_a <= 90 makes the
// range [90, 180 - phi] unreachable at this radius (exactly so for straight curves).
bool radius_hopeless(const Bracket& a, const Bracket& b, const RationalAngle& phi) {
  const Point2 to_far = b.q - a.s;    // gamma at s_a, against -tangent
  const Point2 to_near = b.s - a.q;   // delta at q_a, against the forward tangent
  if (is_zero(to_far) || is_zero(to_near)) return true;
  return angle_at_most(-a.ts, to_far, phi) || angle_at_most(a.tq, to_near, right_angle());
}

}  // namespace

CornerResult corner_envelopes(const Point2& p0, const std::vector<BezierCurve>& curves,
                              const std::vector<int>& sector_starts,
                              const Rational& r_squared_start, const QualityParams& params,
                              int max_halvings, const std::vector<std::vector<Rational>>& weights,
                              const CornerEdge& edge) {
  const std::size_t m = curves.size();
  const std::vector<Rational> none;
  const auto w = [&](std::size_t i) -> const std::vector<Rational>& { return i < weights.size() ? weights[i] : none; };
  const std::string where = joint_name(p0);
  if (m < 2) throw InputError("corner envelope at " + where + ": needs at least two curves");
  for (std::size_t i = 0; i < m; ++i) {
    require_nondegenerate(curves[i], "corner envelope");
    if (curves[i].front() != p0)
      throw InputError("corner envelope at " + where + ": curve " + std::to_string(i) +
                       " does not start at the joint");
  }
  if (r_squared_start.sign() <= 0)
    throw InputError("corner envelope at " + where + ": start radius^2 must be > 0");
  const RationalAngle phi = angle_from_tan(params.tan_phi);
  const RationalAngle upper = supplement(phi);             // alpha <= 180 - phi
  const RationalAngle widest = supplement(multiply_angle(phi, 2));

  std::vector<Sector> sectors;
  std::vector<bool> in_sector(m, false);
  for (const int start : sector_starts) {
    if (start < 0 || static_cast<std::size_t>(start) >= m)
      throw InputError("corner envelope at " + where + ": sector index " + std::to_string(start) +
                       " out of range");
    const std::size_t i = static_cast<std::size_t>(start), j = (i + 1) % m;
    const Point2 ui = start_tangent(curves[i]), uj = start_tangent(curves[j]);
    if (sign_of(cross(ui, uj)) <= 0 || compare_ccw_angle(ui, uj, widest) >= 0)
      throw InputError("corner envelope at " + where + ": sector " + std::to_string(i) + " -> " +
                       std::to_string(j) + " is not a counter-clockwise corner below 180 - 2 phi");
    sectors.push_back({i, j});
    in_sector[i] = in_sector[j] = true;
  }

  Rational r2 = r_squared_start;
  int halvings = 0;
  const auto halve = [&] {
    r2 /= 2;
    if (++halvings > max_halvings)
      throw LimitError("corner envelope at " + where + ": no valid corner triangle after " +
                       std::to_string(max_halvings) + " radius halvings (r^2 = " +
                       to_decimal(r2) + ")");
  };
  std::vector<Bracket> br(m);
  for (std::size_t i = 0; i < m; ++i) {
    if (!in_sector[i]) continue;
    set_point(curves[i], w(i), br[i].t_s, br[i].s, br[i].ts);
    set_point(curves[i], w(i), br[i].t_q, br[i].q, br[i].tq);
    // The start radius must not exceed the curve's reach: |c(1) - p0|^2 >= r^2.
    while (squared_distance(p0, br[i].q) < r2) halve();
  }

  int tightenings = 0;
  while (true) {
    // Line 5 first: any rational q that passes the exact checks is taken.
    bool accept = true;
    for (std::size_t i = 0; i < m && accept; ++i)
      if (in_sector[i] && br[i].t_q >= Rational(1, 2)) accept = false;
    for (const Sector& s : sectors) {
      if (!accept) break;
      const Bracket& a = br[s.i];
      const Bracket& b = br[s.j];
      accept = orient2d(p0, a.q, b.q) > 0 && outer_angle_ok(a.q, a.tq, b.q, true, upper) &&
               outer_angle_ok(b.q, b.tq, a.q, false, upper);
    }
    if (accept) break;
    bool hopeless = tightenings >= kMaxTighteningsPerRadius;
    for (std::size_t i = 0; i < m && !hopeless; ++i)
      if (in_sector[i] && br[i].t_s >= Rational(1, 2)) hopeless = true;  // t_q < 1/2 unreachable
    // Line 1 judges the radius from the bracket [s_i, q_i]; that is only meaningful once the
    // bracket is narrow: for a curved c_i a far q_i (the initial t_q = 1) says nothing about
    // alpha at the circle, and testing it there would halve the radius forever.
    for (const Sector& s : sectors) {
      if (hopeless || tightenings < kTighteningsBeforeLine1) break;
      hopeless = radius_hopeless(br[s.i], br[s.j], phi) || radius_hopeless(br[s.j], br[s.i], phi);
    }
    if (hopeless) {  // lines 2-4
      halve();
      tightenings = 0;
      for (std::size_t i = 0; i < m; ++i)
        if (in_sector[i]) {
          br[i].t_s = 0;
          set_point(curves[i], w(i), br[i].t_s, br[i].s, br[i].ts);
        }
      continue;
    }
    for (std::size_t i = 0; i < m; ++i) {  // lines 6-7: TIGHTEN_T on every corner curve
      if (!in_sector[i]) continue;
      Bracket& b = br[i];
      const Rational t = (b.t_s + b.t_q) / 2;
      const Point2 p = evaluate(curves[i], w(i), t);
      if (squared_distance(p0, p) >= r2) {
        b.t_q = t;
        b.q = p;
        b.tq = forward_tangent(curves[i], w(i), t);
      } else {
        b.t_s = t;
        b.s = p;
        b.ts = forward_tangent(curves[i], w(i), t);
      }
    }
    ++tightenings;
  }

  CornerResult result;
  result.r_squared = r2;
  result.t_q.assign(m, Rational(1));
  for (std::size_t i = 0; i < m; ++i)
    if (in_sector[i]) result.t_q[i] = br[i].t_q;
  for (const Sector& s : sectors) {
    const auto edge_along = [&](std::size_t i, const Rational& from, const Rational& to) {
      return edge ? edge(i, from, to) : curve_edge(curves[i], w(i), from, to);
    };
    const WeightedCurve e0 = edge_along(s.i, Rational(0), br[s.i].t_q);
    const WeightedCurve e1{BezierCurve({br[s.i].q, br[s.j].q}), {}};
    const WeightedCurve e2 = edge_along(s.j, br[s.j].t_q, Rational(0));
    EnvelopeTriangle t;
    t.domain = {p0, br[s.i].q, br[s.j].q};
    set_warp(t, e0, e1, e2);
    t.side = Side::Left;
    result.triangles.push_back(std::move(t));
  }
  return result;
}

namespace {

// The corner's tangents at p0: along edge 0 and back along edge 2.
std::pair<Point2, Point2> corner_tangents(const EnvelopeTriangle& t) {
  return {start_tangent(edge_curve(t.warp, 0)), end_tangent(edge_curve(t.warp, 2))};
}

// mu_g_lower for an angle of tangent tan_angle (nullopt: >= 90°, no compensation needed).
std::optional<Rational> limit_for_angle(const std::optional<Rational>& tan_angle, const Rational& mu,
                                        const Rational& tan_smallest) {
  if (!tan_angle || *tan_angle >= tan_smallest) return mu_g_lower(mu, tan_smallest);
  if (tan_angle->sign() <= 0) return std::nullopt;
  // ~40 significant bits, rounded down (a smaller angle: the safe side), keep mu_g_lower cheap.
  const Rational t = floor_to_dyadic(*tan_angle, 40 - floor_log2(*tan_angle));
  if (t.sign() <= 0) return std::nullopt;
  return mu_g_lower(mu, t);
}

}  // namespace

bool corner_is_sharp(const EnvelopeTriangle& t, const Rational& tan_phi) {
  const auto [u, v] = corner_tangents(t);
  return !angle_at_least(u, v, angle_from_tan(tan_phi));
}

bool corner_chords_sharp(const EnvelopeTriangle& t, const Rational& tan_phi) {
  const auto& d = t.domain;
  return !angle_at_least(d[1] - d[0], d[2] - d[0], angle_from_tan(tan_phi));
}

std::optional<Rational> corner_mips_limit(const EnvelopeTriangle& t, const Rational& mu, const Rational& tan_smallest) {
  const std::optional<Rational> tan_min = tan_of_smallest_angle(t.domain[0], t.domain[1], t.domain[2]);
  if (!tan_min) return std::nullopt;
  return limit_for_angle(tan_min, mu, tan_smallest);
}

std::optional<Rational> corner_mips_limit_at_zero_radius(const EnvelopeTriangle& t, const Rational& mu,
                                                         const Rational& tan_smallest) {
  const auto [u, v] = corner_tangents(t);
  const RationalAngle a = angle_between(u, v);  // (u.v, |u x v|)
  return limit_for_angle(a.c.sign() > 0 ? std::optional<Rational>(a.s / a.c) : std::nullopt, mu, tan_smallest);
}

WarpCheck check_corner_warp(const EnvelopeTriangle& t, const QualityParams& params,
                            const std::optional<Rational>& mips_limit) {
  return check_warp(t, params, mips_limit);
}

}  // namespace certmesh::envelope
