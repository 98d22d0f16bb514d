// bezier/rational_triangle.hpp: homogeneous net in, projection out.
#include "certmesh/bezier/rational_triangle.hpp"

#include <boost/multiprecision/integer.hpp>

#include "certmesh/bezier/triangle_subdivision.hpp"

namespace certmesh {

void require_rational_triangle(const RationalBezierTriangle& t, const std::string& what) {
  require_triangle_net(t.poles, what.c_str());
  require_triangle_net(t.weights, what.c_str());
  if (t.poles.degree != t.weights.degree)
    throw InputError(what + ": poles of degree " + std::to_string(t.poles.degree) + " but weights of degree " +
                     std::to_string(t.weights.degree));
  for (std::size_t g = 0; g < t.weights.net.size(); ++g)
    if (sign_of(t.weights.net[g]) <= 0)
      throw InputError(what + ": weight " + std::to_string(g) + " is " + t.weights.net[g].str() +
                       " (weights must be positive)");
}

BernsteinTriangle<HomogeneousPoint> homogeneous_net(const RationalBezierTriangle& t) {
  require_rational_triangle(t, "homogeneous_net");
  BernsteinTriangle<HomogeneousPoint> h{t.degree(), {}};
  h.net.reserve(t.poles.net.size());
  for (std::size_t g = 0; g < t.poles.net.size(); ++g) h.net.push_back(HomogeneousPoint::of(t.poles.net[g], t.weights.net[g]));
  return h;
}

RationalBezierTriangle from_homogeneous(const BernsteinTriangle<HomogeneousPoint>& h) {
  RationalBezierTriangle t{{h.degree, {}}, {h.degree, {}}};
  for (const HomogeneousPoint& p : h.net) {
    if (sign_of(p.w) <= 0)
      throw InputError("from_homogeneous: a homogeneous control point has weight " + p.w.str() + " (must be positive)");
    t.poles.net.push_back(p.projected());
    t.weights.net.push_back(p.w);
  }
  require_rational_triangle(t, "from_homogeneous");
  return t;
}

Point2 evaluate(const RationalBezierTriangle& t, const Bary& u) {
  const HomogeneousPoint p = evaluate(homogeneous_net(t), u);
  if (sign_of(p.w) == 0) throw InputError("evaluate (rational Bézier triangle): the weight polynomial vanishes");
  return p.projected();
}

RationalBezierTriangle elevate_to(const RationalBezierTriangle& t, int degree) {
  return from_homogeneous(elevate_to(homogeneous_net(t), degree));
}

RationalBezierTriangle subtriangle(const RationalBezierTriangle& t, const std::array<Bary, 3>& corners) {
  // Blossoming is linear in the control points, so the homogeneous net's sub-triangle is
  // taken componentwise, on the integer path of the polynomial subtriangle (triangle_integer.cpp):
  // (X, Y) as one map, (w, 0) as another.
  const BernsteinTriangle<HomogeneousPoint> h = homogeneous_net(t);
  BezierTriangle xy{h.degree, {}}, w0{h.degree, {}};
  xy.net.reserve(h.net.size());
  w0.net.reserve(h.net.size());
  for (const HomogeneousPoint& p : h.net) {
    xy.net.emplace_back(p.x, p.y);
    w0.net.emplace_back(p.w, Rational(0));
  }
  const BezierTriangle sub_xy = subtriangle(xy, corners), sub_w = subtriangle(w0, corners);
  BernsteinTriangle<HomogeneousPoint> out{h.degree, {}};
  out.net.reserve(h.net.size());
  for (std::size_t g = 0; g < h.net.size(); ++g)
    out.net.emplace_back(sub_xy.net[g].x, sub_xy.net[g].y, sub_w.net[g].x);
  return from_homogeneous(out);
}

RationalBezierCurve edge_curve(const RationalBezierTriangle& t, int l) {
  require_rational_triangle(t, "edge_curve");
  return RationalBezierCurve(edge_net(t.poles, l), edge_net(t.weights, l));
}

RationalBezierTriangle projective_triangle(const std::array<Point2, 3>& corners, const std::array<Rational, 3>& weights,
                                           int n) {
  BernsteinTriangle<HomogeneousPoint> h{1, {}};  // degree-1 order: v0, v1, v2
  for (int l = 0; l < 3; ++l) h.net.push_back(HomogeneousPoint::of(corners[l], weights[l]));
  return from_homogeneous(elevate_to(h, n));
}

RationalBezierTriangle with_unit_weights(const BezierTriangle& t) {
  return {t, {t.degree, std::vector<Rational>(t.net.size(), Rational(1))}};
}

IntegerHomogeneousNet integer_homogeneous_net(const RationalBezierTriangle& t) {
  require_rational_triangle(t, "integer_homogeneous_net");
  std::array<std::vector<Rational>, 3> entries;  // x, y, w of (w p, w)
  for (std::vector<Rational>& c : entries) c.reserve(t.poles.net.size());
  for (std::size_t k = 0; k < t.poles.net.size(); ++k) {
    const Rational& w = t.weights.net[k];
    entries[0].push_back(w * t.poles.net[k].x);
    entries[1].push_back(w * t.poles.net[k].y);
    entries[2].push_back(w);
  }
  IntegerHomogeneousNet out;
  out.scale = 1;
  for (const std::vector<Rational>& c : entries)
    for (const Rational& v : c) {
      const Integer d = denominator_of(v);
      if (d != 1) out.scale = boost::multiprecision::lcm(out.scale, d);
    }
  for (std::size_t c = 0; c < 3; ++c) {
    out.components[c] = {t.degree(), {}};
    out.components[c].net.reserve(entries[c].size());
    for (const Rational& v : entries[c])
      out.components[c].net.push_back(numerator_of(v) * (out.scale / denominator_of(v)));
  }
  return out;
}

RationalBezierTriangle with_integer_homogeneous_net(const RationalBezierTriangle& t) {
  const Rational scale(integer_homogeneous_net(t).scale);
  RationalBezierTriangle out = t;
  for (Rational& w : out.weights.net) w *= scale;
  return out;
}

}  // namespace certmesh
