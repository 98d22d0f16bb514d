// Curves tangent at a common start point (bezier/tangent_joint.hpp).
#include "certmesh/bezier/tangent_joint.hpp"

#include "certmesh/bezier/polynomial.hpp"

#include <stdexcept>

namespace certmesh {

namespace {

// x~ and y~ w of the header (w = 1 for a polynomial curve), in the power basis.
struct Frame {
  PowerPolynomial x, y;
};

Frame frame_of(const BezierCurve& c, const Point2& u, const std::vector<Rational>& weights) {
  std::vector<Rational> xb, yb;
  for (std::size_t i = 0; i < c.poles.size(); ++i) {
    const Point2 d = c.poles[i] - c.poles.front();
    const Rational w = weights.empty() ? Rational(1) : weights[i];
    xb.push_back(w * dot(u, d));
    yb.push_back(w * cross(u, d));
  }
  PowerPolynomial px = power_from_bernstein(xb), py = power_from_bernstein(yb);
  if (!weights.empty()) py = multiply(py, power_from_bernstein(weights));
  px.resize(std::max<std::size_t>(px.size(), 2));
  py.resize(std::max<std::size_t>(py.size(), 3));
  if (px[1] <= 0 || py[1] != 0)
    throw std::invalid_argument("bending_at_start: the curve does not leave its start along u");
  Frame f;
  f.x.assign(px.begin() + 1, px.end());
  f.y.assign(py.begin() + 2, py.end());
  return f;
}

// p([0, h]) lies in [p(0) - R, p(0) + R] with R = sum_(i >= 1) |a_i| h^i.
std::pair<Rational, Rational> range_near_zero(const PowerPolynomial& p, const Rational& h) {
  Rational r = 0, hi = h;
  for (std::size_t i = 1; i < p.size(); ++i, hi *= h) r += abs(p[i]) * hi;
  const Rational p0 = p.empty() ? Rational(0) : p[0];
  return {p0 - r, p0 + r};
}

// Range of y~ / x~^2 over [0, h], or nullopt while x~ may vanish there.
std::optional<std::pair<Rational, Rational>> bending_range(const Frame& f, const Rational& h) {
  const auto [xl, xh] = range_near_zero(f.x, h);
  if (xl <= 0) return std::nullopt;
  const auto [yl, yh] = range_near_zero(f.y, h);
  const Rational lo2 = xl * xl, hi2 = xh * xh;
  return std::pair<Rational, Rational>{yl >= 0 ? yl / hi2 : yl / lo2, yh >= 0 ? yh / lo2 : yh / hi2};
}

}  // namespace

Rational bending_at_start(const BezierCurve& c, const Point2& u, const std::vector<Rational>& weights) {
  const Frame f = frame_of(c, u, weights);
  return f.y[0] / (f.x[0] * f.x[0]);
}

std::optional<TangentSeparation> separate_at_tangent_start(const BezierCurve& a, const BezierCurve& b,
                                                           const std::vector<Rational>& a_weights,
                                                           const std::vector<Rational>& b_weights, int max_depth) {
  const Point2 u = a.poles[1] - a.poles[0];
  const Frame fa = frame_of(a, u, a_weights), fb = frame_of(b, u, b_weights);
  if (fa.y[0] / (fa.x[0] * fa.x[0]) == fb.y[0] / (fb.x[0] * fb.x[0])) return std::nullopt;
  Rational h(1, 4);
  for (int k = 2; k <= max_depth; ++k, h /= 2) {
    const auto ra = bending_range(fa, h), rb = bending_range(fb, h);
    if (ra && rb && (ra->second < rb->first || rb->second < ra->first)) return TangentSeparation{h, h};
  }
  return std::nullopt;
}

}  // namespace certmesh
