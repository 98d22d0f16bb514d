#include "certmesh/envelope/virtual_bisector.hpp"

#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/geom/angle.hpp"

#include <stdexcept>

namespace certmesh::envelope {

namespace {

// Both CCW halves u1 -> w -> u2 strictly inside (phi, 180 - 2 phi). Their sum is then
// below 360, so it equals the sector angle: w lies inside the sector.
bool splits_well(const Point2& u1, const Point2& w, const Point2& u2, const RationalAngle& lo,
                 const RationalAngle& hi) {
  if (w.x.sign() == 0 && w.y.sign() == 0) return false;
  for (const auto& [from, to] : {std::pair{&u1, &w}, std::pair{&w, &u2}})
    if (compare_ccw_angle(*from, *to, lo) <= 0 || compare_ccw_angle(*from, *to, hi) >= 0) return false;
  return true;
}

}  // namespace

std::optional<Point2> virtual_bisector(const Point2& u1, const Point2& u2, const Rational& tan_phi) {
  const Point2 zero{Rational(0), Rational(0)};
  if (u1 == zero || u2 == zero) throw std::invalid_argument("virtual_bisector: zero direction");
  const RationalAngle lo = angle_from_tan(tan_phi);
  if (compare_angles(lo, right_angle()) >= 0) return std::nullopt;
  const RationalAngle hi = supplement(multiply_angle(lo, 2));
  const int turn = sign_of(cross(u1, u2));
  if (turn == 0) {
    if (dot(u1, u2).sign() > 0) return std::nullopt;  // zero sector
    const Point2 w{-u1.y, u1.x};                      // 180 degrees: the exact bisector
    return splits_well(u1, w, u2, lo, hi) ? std::optional<Point2>(w) : std::nullopt;
  }
  // u1 |u2| + u2 |u1| bisects the angle between u1 and u2 (< 180); for a sector > 180 the
  // bisector is its opposite. Rational lengths perturb it by about 2^-bits.
  for (int bits = 12; bits <= 192; bits *= 2) {
    const Rational l1 = sqrt_upper(squared_length(u1), bits);
    const Rational l2 = sqrt_upper(squared_length(u2), bits);
    Point2 w = u1 * l2 + u2 * l1;
    if (turn < 0) w = -w;
    if (splits_well(u1, w, u2, lo, hi)) return w;
  }
  return std::nullopt;
}

}  // namespace certmesh::envelope
