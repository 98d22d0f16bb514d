// Regularity by hodograph subdivision (see header). Depth-first, left to right; an exact
// zero ends the search at once, an undecided piece only after all others were tried.
#include "certmesh/bezier/curve_regularity.hpp"

#include "certmesh/bezier/bernstein.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/direction_cone.hpp"
#include "certmesh/bezier/polynomial.hpp"
#include "certmesh/exact/decimal.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace certmesh {

namespace {

struct Piece {
  std::vector<Point2> h;  // hodograph coefficients over [t0, t1]
  Rational t0, t1;
  int depth;
};

// The exact decision behind an undecided subdivision: c' vanishes at t iff t is a common
// root of x' and y', i.e. a root of their gcd.
RegularityResult decide_by_gcd(const std::vector<Point2>& h, int max_depth) {
  std::vector<Rational> hx, hy;
  for (const Point2& v : h) {
    hx.push_back(v.x);
    hy.push_back(v.y);
  }
  const PowerPolynomial g = polynomial_gcd(power_from_bernstein(hx), power_from_bernstein(hy));
  RegularityResult r;
  r.status = Certainty::Holds;
  if (g.size() <= 1) return r;  // no common complex root at all
  const Rational width = Rational(1) / Rational(Integer(1) << (max_depth > 0 ? max_depth : 1));
  if (const auto root = first_root(g, Rational(0), Rational(1), width)) {
    r.status = Certainty::Fails;
    r.t0 = root->lo;
    r.t1 = root->hi;
  }
  return r;
}

}  // namespace

RegularityResult regularity(const BezierCurve& c, int max_depth) {
  require_poles(c, 2, "regularity");
  return nonvanishing(bernstein_derivative(c.poles), max_depth);
}

RegularityResult nonvanishing(const std::vector<Point2>& h, int max_depth) {
  if (h.empty()) throw InputError("nonvanishing: a Bernstein polynomial needs at least one coefficient");
  RegularityResult result;
  std::optional<RegularityResult> undecided;
  std::vector<Piece> stack;
  stack.push_back({h, Rational(0), Rational(1), 0});
  const Rational half(1, 2);
  while (!stack.empty()) {
    Piece piece = std::move(stack.back());
    stack.pop_back();
    if (is_zero_vector(piece.h.front()) || is_zero_vector(piece.h.back())) {
      result.status = Certainty::Fails;
      result.t0 = result.t1 = is_zero_vector(piece.h.front()) ? piece.t0 : piece.t1;
      return result;
    }
    if (pointed_cone(piece.h)) continue;
    if (piece.depth >= max_depth) {
      if (!undecided) undecided = RegularityResult{Certainty::Undecided, piece.t0, piece.t1};
      continue;
    }
    auto halves = bernstein_split(std::move(piece.h), half);
    const Rational mid = (piece.t0 + piece.t1) / 2;
    stack.push_back({std::move(halves.second), mid, piece.t1, piece.depth + 1});
    stack.push_back({std::move(halves.first), piece.t0, mid, piece.depth + 1});
  }
  if (undecided) return decide_by_gcd(h, max_depth);
  result.status = Certainty::Holds;
  return result;
}

void require_regular(const BezierCurve& c, const std::string& what, ErrorSite site, int max_depth) {
  const RegularityResult reg = regularity(c, max_depth);
  if (reg.status == Certainty::Holds) return;
  throw_not_regular(reg, evaluate(c, reg.t0), what, std::move(site));
}

void throw_not_regular(const RegularityResult& reg, const Point2& p, const std::string& what, ErrorSite site) {
  site.point = std::array<Rational, 2>{p.x, p.y};
  const std::string at = "(" + to_decimal(p.x, 8) + ", " + to_decimal(p.y, 8) + ")";
  if (reg.status == Certainty::Fails && reg.t0 == reg.t1)
    throw InputError(what + " is not regular: its derivative vanishes at t = " + to_decimal(reg.t0, 8) +
                     ", point " + at, std::move(site));
  if (reg.status == Certainty::Fails)
    throw InputError(what + " is not regular: its derivative vanishes at some t in [" + to_decimal(reg.t0, 8) +
                     ", " + to_decimal(reg.t1, 8) + "], near point " + at, std::move(site));
  throw InputError(what + ": regularity could not be certified near t in [" + to_decimal(reg.t0, 8) + ", " +
                   to_decimal(reg.t1, 8) + "] (derivative nearly vanishes)", std::move(site));
}

}  // namespace certmesh
