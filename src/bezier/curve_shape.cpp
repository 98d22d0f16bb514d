// Control width and control angle (Defs. 3.1/3.2) on exact directions.
#include "certmesh/bezier/curve_shape.hpp"

#include "certmesh/bezier/bernstein.hpp"

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/exact/error.hpp"

#include <sstream>
#include <string>

namespace certmesh {

namespace {

void require_base_line(const BezierCurve& c, const char* operation) {
  require_nondegenerate(c, operation);
  if (c.front() == c.back()) {
    std::ostringstream os;
    os << operation << ": closed curve (p_0 == p_n == " << c.front()
       << ") has no base line, its control angle is undefined";
    throw InputError(os.str());
  }
}

}  // namespace

Rational width_squared(const BezierCurve& c) {
  require_poles(c, 2, "width_squared");
  return squared_distance(c.front(), c.back());
}

Point2 start_tangent(const BezierCurve& c) {
  require_nondegenerate(c, "start_tangent");
  for (std::size_t k = 1; k < c.poles.size(); ++k)
    if (c.poles[k] != c.front()) return c.poles[k] - c.front();
  return {};  // unreachable: require_nondegenerate
}

Point2 end_tangent(const BezierCurve& c) {
  require_nondegenerate(c, "end_tangent");
  for (std::size_t k = c.poles.size() - 1; k-- > 0;)
    if (c.poles[k] != c.back()) return c.poles[k] - c.back();
  return {};  // unreachable: require_nondegenerate
}

RationalAngle start_angle(const BezierCurve& c) {
  require_base_line(c, "start_angle");
  return angle_between(start_tangent(c), c.back() - c.front());
}

RationalAngle end_angle(const BezierCurve& c) {
  require_base_line(c, "end_angle");
  return angle_between(end_tangent(c), c.front() - c.back());
}

RationalAngle control_angle(const BezierCurve& c) {
  require_base_line(c, "control_angle");
  RationalAngle a0 = start_angle(c), a1 = end_angle(c);
  return compare_angles(a0, a1) >= 0 ? a0 : a1;
}

bool control_angle_at_most(const BezierCurve& c, const Rational& tan_theta) {
  require_base_line(c, "control_angle_at_most");
  if (sign_of(tan_theta) < 0) {
    std::ostringstream os;
    os << "control_angle_at_most: tan(theta) = " << tan_theta << " is negative";
    throw InputError(os.str());
  }
  const RationalAngle theta = angle_from_tan(tan_theta);
  return angle_at_most(start_tangent(c), c.back() - c.front(), theta) &&
         angle_at_most(end_tangent(c), c.front() - c.back(), theta);
}


Rational x_dy_integral(const BezierCurve& c) {
  const int n = c.degree();
  if (n < 1) return Rational(0);
  // x(t) = sum_i x_i B_i^n, y'(t) = n sum_j (y_(j+1) - y_j) B_j^(n-1), and
  // integral_0^1 B_i^n B_j^(n-1) dt = C(n,i) C(n-1,j) / (C(2n-1, i+j) 2n).
  Rational total = 0;
  for (int j = 0; j < n; ++j) {
    const Rational dy = c.poles[j + 1].y - c.poles[j].y;
    for (int i = 0; i <= n; ++i)
      total += c.poles[i].x * dy * Rational(binomial(n, i) * binomial(n - 1, j), binomial(2 * n - 1, i + j) * 2);
  }
  return total;
}

}  // namespace certmesh
