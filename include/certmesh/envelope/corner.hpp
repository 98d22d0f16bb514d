// certmesh/envelope/corner.hpp — corner envelopes at a (possibly complex) joint (paper
// Sec. 4.2, Construction 4.2 / 4.3, Algorithm 1, Prop. 4.5 / 4.6, Fig. 9, 11).
//
// Input: joint p0 and the m incident curves oriented AWAY from p0 (c_i(0) = p0), sorted
// counter-clockwise by start tangent; corner sector k goes from curve i = sector_starts[k]
// CCW to curve j = (i + 1) mod m, with CCW sector angle < 180 - 2 phi (virtual bisectors,
// virtual_bisector.hpp, are inserted by the caller beforehand).
//
//                 q_j    c_j        one corner triangle per sector, CCW:
//                / ` .  /               v0 = p0, v1 = q_i, v2 = q_j
//      edge 2   /  alpha_j              edge 0: c_i restricted to [0, t_i]   (p0 -> q_i)
//   c_j[t_j,0] /      ` .               edge 1: straight q_i -> q_j
//             /  corner   . edge 1      edge 2: c_j restricted to [t_j, 0]   (q_j -> p0)
//           p0 ----~~~~--- q_i -- c_i   q_i = c_i(t_i), t_i dyadic; side = Left.
//                  edge 0     alpha_i
//
// Our reading of Algorithm 1 (the paper's figure is not available; phi = the parameter,
// as Prop. 4.6 assumes corner angle < 180 - 2 phi):
//  - r^2 shared by all sectors of the joint; per curve a bracket t_s < t_q with
//    |c(t_s) - p0|^2 < r^2 <= |c(t_q) - p0|^2 (start t_s = 0, t_q = 1), tightened by
//    bisection at the midpoint (TIGHTEN_T).
//  - alpha_i (outer angle at q_i) = angle between the forward tangent c_i'(t_q) and the
//    straight edge q_i -> q_j; accept when for every sector both alpha are in
//    [90, 180 - phi] (equivalently the inner angles at q_i, q_j of the curved corner
//    triangle are in [phi, 90]), the straight edge leaves on the sector side of each
//    tangent, (p0, q_i, q_j) is CCW, and every t_q < 1/2 (our addition: the corner
//    envelopes at the two ends of one curve never share a piece of it).
//  - Line 1 (give up this radius): the bracket gives alpha_i in [180 - gamma_i, delta_i]
//    (for straight curves exactly: the inner angle at q_i grows as q_j moves out and
//    shrinks as q_i moves out), with gamma_i = angle at s_i between -c_i'(t_s) and
//    q_j - s_i and delta_i = angle at q_i between c_i'(t_q) and s_j - q_i. If some
//    gamma <= phi or delta <= 90 degrees, then r^2 /= 2 and every t_s = 0 (t_q is kept:
//    it is still outside the smaller circle). Otherwise tighten all brackets.
//  - Also r^2 /= 2 after 64 tightenings at one radius (a true alpha exactly on a bound),
//    and when some t_s >= 1/2 (t_q < 1/2 is then out of reach at this radius).
//  - The acceptance test (line 5) runs first in each round: any rational q_i that passes
//    the exact checks is taken, also before the bracket looks promising.
// Limit: after max_halvings halvings a LimitError names the joint's coordinates.
// Rational curves: `weights` per curve (bezier/weighted_curve.hpp; missing or empty:
// polynomial); circle points and tangents at t are the rational curve's, and the curved
// edges are the nets of the pieces (`edge`), the warp homogeneous (warp.hpp).
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/envelope/params.hpp"
#include "certmesh/envelope/warp.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace certmesh::envelope {

struct CornerResult {
  Rational r_squared;            // the final shared radius^2
  std::vector<Rational> t_q;     // per curve; meaningful for curves in a sector, else 1
  std::vector<EnvelopeTriangle> triangles;  // one per sector, in sector_starts order
};

// The curved edge along curves[i] (oriented from the joint) from its parameter `from` to
// `to`, as the caller's curve pieces have it there (pipeline: the normalised piece of the
// network curve, so that a corner edge equals the net of the piece that later starts at
// its end). Empty: the curve restricted, and a rational one normalised to unit end weights
// (bezier/weighted_curve.hpp).
using CornerEdge = std::function<WeightedCurve(std::size_t i, const Rational& from, const Rational& to)>;

// Algorithm 1 for all sectors of one joint at once, starting from r_squared_start
// (the pipeline passes min width^2 of the incident curves first, and a halved radius when
// a corner curve must be refined). InputError for inconsistent input (curve not starting
// at p0, bad sector index, sector not CCW or >= 180 - 2 phi); LimitError after
// max_halvings radius halvings.
CornerResult corner_envelopes(const Point2& p0, const std::vector<BezierCurve>& curves,
                              const std::vector<int>& sector_starts,
                              const Rational& r_squared_start, const QualityParams& params,
                              int max_halvings = 200, const std::vector<std::vector<Rational>>& weights = {},
                              const CornerEdge& edge = {});

// The corner angle of a corner triangle (angle at p0 between its two curved edges'
// tangents) is below phi: MIPS <= mu at such a corner needs compensation (Sec. 5.4.1).
bool corner_is_sharp(const EnvelopeTriangle& t, const Rational& tan_phi);
// The chord angle at p0 (of the straight domain triangle) is below phi. Step 3 keeps the
// small angles of envelope segments meeting below phi (cdt/refine.hpp's concentric shells),
// and a kept triangle between two shell points can be narrower than the corner itself (a
// 12° triangle seen in a 24.9° chord corner): so a corner that is not sharp by its tangents
// must not be by its chords either (the pipeline's second run, MeshParams::chords_keep_phi).
// They tend to the tangents as the radius shrinks.
bool corner_chords_sharp(const EnvelopeTriangle& t, const Rational& tan_phi);

// Sec. 5.4.1's compensation, per corner. Every element of the output inside corner triangle
// t is a linear triangle of its domain with angles >= min(phi_smallest, the smallest angle
// of t.domain): step 3 refines to phi_smallest and keeps smaller angles only at envelope
// corners sharper than that, where the kept triangle's small angle is the corner's own angle
// (cdt/refine.hpp; shells can keep narrower ones where the chords meet below phi at a
// corner that is not sharp, corner_chords_sharp: the pipeline then shrinks such corners in
// a second run). So with t_min = min(tan_smallest, tan of the smallest domain angle),
// rounded down to about 40 significant bits, warp MIPS <= mu_g_lower(mu, t_min) keeps every
// such element at MIPS <= mu (params.hpp). nullopt when mu <= mu_phi(t_min): no warp limit
// can compensate that domain triangle.
//
//      q_j                 the chord angle at p0 and the angles at q_i, q_j of the straight
//      | ` .               domain triangle differ from the curved triangle's (Algorithm 1
//      |     ` .           bounds the curved ones): they tend to them as the radius
//      p0 ------- q_i      shrinks, so a smaller radius eventually meets the limit.
std::optional<Rational> corner_mips_limit(const EnvelopeTriangle& t, const Rational& mu, const Rational& tan_smallest);

// The limit the domain triangles of ever smaller radii tend to (the corner angle from the
// curve tangents at p0 in place of the chord angle): nullopt when even that corner angle
// leaves no limit, i.e. when mu_phi(corner angle) >= mu. Only then is MIPS <= mu out of
// reach at this corner (Sec. 5.4.1: "at corner angles where mu_phi is larger than mu").
std::optional<Rational> corner_mips_limit_at_zero_radius(const EnvelopeTriangle& t, const Rational& mu,
                                                         const Rational& tan_smallest);

// Scaled Jacobian >= rho always; MIPS <= mips_limit (relative to the domain) when a limit
// is given (none: the corner is exempt from mu). Undecided counts as failure.
WarpCheck check_corner_warp(const EnvelopeTriangle& t, const QualityParams& params,
                            const std::optional<Rational>& mips_limit);

}  // namespace certmesh::envelope
