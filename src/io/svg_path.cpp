// Implementation of src/io/svg_path.hpp.
#include "svg_path.hpp"

#include "svg_xml.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"

#include <array>
#include <optional>

namespace certmesh::io::svg_detail {
namespace {

// 4/3 (sqrt2 - 1) = 0.55228474983..., rounded to 8 digits: the quarter-circle handle.
const Rational& kappa() {
  static const Rational k(2209139, 4000000);
  return k;
}

// Square roots that are not exact are replaced by a rational this close (approximation only).
constexpr int kSqrtBits = 48;
// Handle lengths are rounded to this dyadic grid (keeps the numbers short).
constexpr long kHandleGridBits = 40;

// sqrt(x) when it is rational (numerator and denominator perfect squares), else nullopt.
std::optional<Rational> exact_sqrt(const Rational& x) {
  if (x < 0) return std::nullopt;
  const Integer p = isqrt_floor(numerator_of(x)), q = isqrt_floor(denominator_of(x));
  if (p * p != numerator_of(x) || q * q != denominator_of(x)) return std::nullopt;
  return Rational(p, q);
}

Rational approx_sqrt(const Rational& x) {
  const SqrtBounds b = sqrt_bounds(x, kSqrtBits);
  return b.lower == b.upper ? b.lower : (b.lower + b.upper) / 2;
}

// A pseudo-angle in [0, 4), strictly increasing with the angle of v != 0 (quadrant + fraction).
Rational pseudo_angle(const Point2& v) {
  if (v.x > 0 && v.y >= 0) return v.y / (v.x + v.y);
  if (v.x <= 0 && v.y > 0) return 1 + (-v.x) / (v.y - v.x);
  if (v.x < 0 && v.y <= 0) return 2 + (-v.y) / (-v.x - v.y);
  return 3 + v.x / (v.x - v.y);
}

Point2 axis_point(long k) {
  switch (((k % 4) + 4) % 4) {
    case 0: return {Rational(1), Rational(0)};
    case 1: return {Rational(0), Rational(1)};
    case 2: return {Rational(-1), Rational(0)};
    default: return {Rational(0), Rational(-1)};
  }
}

// Rotation by a multiple of 90 degrees: (cos, sin) in {0, 1, -1}.
std::array<int, 2> quarter_turn(long k) {
  switch (((k % 4) + 4) % 4) {
    case 0: return {1, 0};
    case 1: return {0, 1};
    case 2: return {-1, 0};
    default: return {0, -1};
  }
}

Point2 rotate(const Point2& p, const std::array<int, 2>& cs) {
  const Rational c(cs[0]), s(cs[1]);
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}

}  // namespace

void add_segment(PathSegments& out, BezierCurve c, std::vector<Rational> weights) {
  for (const auto& p : c.poles)
    if (p != c.poles.front()) {
      out.segments.push_back(std::move(c));
      out.weights.push_back(std::move(weights));
      return;
    }
  ++out.dropped_zero_length;
}

void add_exact_quarter_arc(PathSegments& out, const Point2& p, const Point2& corner, const Point2& q) {
  add_segment(out, BezierCurve({p, corner, q}), {Rational(1), Rational(1), Rational(2)});
}

std::size_t close_open_subpaths(PathSegments& path) {
  if (path.open.empty()) return 0;
  std::vector<BezierCurve> out;
  std::vector<std::vector<Rational>> weights;
  out.reserve(path.segments.size() + path.open.size());
  std::size_t next = 0;
  for (std::size_t k = 0; k <= path.segments.size(); ++k) {
    for (; next < path.open.size() && path.open[next].end == k; ++next) {
      out.push_back(BezierCurve({path.open[next].last, path.open[next].first}));
      weights.emplace_back();
    }
    if (k < path.segments.size()) {
      out.push_back(std::move(path.segments[k]));
      weights.push_back(std::move(path.weights[k]));
    }
  }
  path.segments = std::move(out);
  path.weights = std::move(weights);
  const std::size_t added = path.open.size();
  path.open.clear();
  return added;
}

BezierCurve quarter_arc(const Point2& p, const Point2& corner, const Point2& q) {
  return BezierCurve({p, p + kappa() * (corner - p), q + kappa() * (corner - q), q});
}

void append_arc(PathSegments& out, const Point2& from, Rational rx, Rational ry,
                const Rational& rotation_degrees, bool large_arc, bool sweep, const Point2& to,
                const std::string& what, const ErrorSite& site, bool exact) {
  // The square roots of the centre construction: exact ones, or approximations (cubics only).
  const auto root = [&](const Rational& x, const char* of) {
    if (!exact) return approx_sqrt(x);
    const std::optional<Rational> r = exact_sqrt(x);
    if (!r)
      throw InputError(what + ": elliptical arc whose " + of + " is irrational cannot be converted exactly;"
                       " use --arcs-to-cubics to approximate it by cubics", site);
    return *r;
  };
  if (from == to) return;  // spec: the arc is omitted
  if (rx < 0) rx = -rx;
  if (ry < 0) ry = -ry;
  if (rx == 0 || ry == 0) {  // spec: a straight line
    add_segment(out, BezierCurve({from, to}));
    return;
  }
  // Work in a frame where the ellipse axes are the coordinate axes.
  std::array<int, 2> turn{1, 0};
  if (rx != ry) {
    const Rational quarters = rotation_degrees / 90;
    if (denominator_of(quarters) != 1)
      throw InputError(what + ": elliptical arc with x-axis-rotation " + to_decimal(rotation_degrees, 12) +
                       " (not a multiple of 90 degrees, and rx != ry) cannot be represented exactly",
                       site);
    turn = quarter_turn(static_cast<long>(numerator_of(quarters) % 4));
  }
  const std::array<int, 2> back{turn[0], -turn[1]};
  const Point2 a = rotate(from, back), b = rotate(to, back);

  // Centre (spec F.6.5) in the axis frame.
  const Point2 h = (a - b) / Rational(2);
  const Rational lambda = h.x * h.x / (rx * rx) + h.y * h.y / (ry * ry);
  if (lambda > 1) {  // radii too small: scaled up until the end points fit (centre = midpoint)
    const Rational s = exact ? root(lambda, "radius scale (radii too small for the end points)")
                             : sqrt_upper(lambda, kSqrtBits);
    rx *= s;
    ry *= s;
  }
  const Rational rx2 = rx * rx, ry2 = ry * ry;
  Rational num = rx2 * ry2 - rx2 * h.y * h.y - ry2 * h.x * h.x;
  const Rational den = rx2 * h.y * h.y + ry2 * h.x * h.x;
  if (num < 0) num = 0;
  Rational coef = root(num / den, "centre");
  if (large_arc == sweep) coef = -coef;
  const Point2 centre = Point2{coef * rx * h.y / ry, -coef * ry * h.x / rx} + midpoint(a, b);

  // Unit-circle frame; a clockwise sweep (sweep = 0) is mirrored to counter-clockwise.
  const Rational mirror = sweep ? Rational(1) : Rational(-1);
  auto to_unit = [&](const Point2& p) { return Point2{(p.x - centre.x) / rx, mirror * (p.y - centre.y) / ry}; };
  auto from_unit = [&](const Point2& u) {
    return rotate(Point2{centre.x + rx * u.x, centre.y + mirror * ry * u.y}, turn);
  };
  const Point2 ua = to_unit(a), ub = to_unit(b);
  const Rational pa = pseudo_angle(ua);
  Rational pb = pseudo_angle(ub);
  if (pb <= pa) pb += 4;
  std::vector<Point2> stops{ua};
  for (long k = static_cast<long>(floor_to_integer(pa)) + 1; Rational(k) < pb; ++k) stops.push_back(axis_point(k));
  stops.push_back(ub);

  for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
    const Point2& p = stops[k];
    const Point2& q = stops[k + 1];
    if (exact) {  // header: middle pole (p + q) / (1 + p.q), weights (1, 1, 2 / (1 + p.q))
      const Rational one_plus_cos = 1 + dot(p, q);
      add_segment(out, BezierCurve({from_unit(p), from_unit((p + q) / one_plus_cos), from_unit(q)}),
                  {Rational(1), Rational(1), Rational(2) / one_plus_cos});
      continue;
    }
    // tan(theta/2) = sin/(1 + cos), tan(theta/4) = T / (1 + sqrt(1 + T^2)).
    const Rational t_half = cross(p, q) / (1 + dot(p, q));
    const Rational t_quarter = t_half / (1 + approx_sqrt(1 + t_half * t_half));
    const Rational handle = round_to_dyadic(Rational(4, 3) * t_quarter, kHandleGridBits);
    const Point2 p1 = p + handle * Point2{-p.y, p.x};
    const Point2 q1 = q - handle * Point2{-q.y, q.x};
    const Point2 start = k == 0 ? from : from_unit(p);
    const Point2 end = k + 2 == stops.size() ? to : from_unit(q);
    add_segment(out, BezierCurve({start, from_unit(p1), from_unit(q1), end}));
  }
  if (!exact) ++out.approximated_arcs;
}

PathSegments parse_path_data(std::string_view d, const std::string& what, bool arcs_to_cubics,
                             const ErrorSite& site) {
  PathSegments out;
  NumberScanner s(d, what, site);
  Point2 current{Rational(0), Rational(0)}, start = current;
  Point2 last_cubic = current, last_quad = current;  // reflected by S and T
  char previous = 0;                                  // command of the previous segment
  bool have_current = false;
  char command = 0;
  bool drawn = false;  // a drawing command since the subpath began
  auto end_subpath = [&] {
    if (drawn && current != start) out.open.push_back({out.segments.size(), current, start});
    drawn = false;
  };
  auto point = [&](bool relative) {
    Rational x = s.number();
    Rational y = s.number();
    Point2 p{std::move(x), std::move(y)};
    return relative ? current + p : p;
  };
  if (s.at_end()) return out;  // an empty d attribute draws nothing (spec)
  for (;;) {
    s.skip_separators();
    if (s.at_end()) break;
    const char c = s.peek();
    if (std::string_view("MmLlHhVvCcSsQqTtZzAa").find(c) != std::string_view::npos) {
      command = s.take();
    } else if (!s.at_number()) {
      s.fail(std::string("unknown path command '") + c + "'");
    } else if (command == 0) {
      s.fail("path data must begin with M or m");
    } else if (command == 'Z' || command == 'z') {
      s.fail("a number after Z");
    }
    // (else: a number repeats the previous command; after M/m it is an implicit L/l)
    const bool rel = command >= 'a' && command <= 'z';
    const char up = static_cast<char>(rel ? command - 'a' + 'A' : command);
    if (!have_current && up != 'M') s.fail("path data must begin with M or m");
    if (up == 'M') end_subpath();
    drawn = drawn || (up != 'M' && up != 'Z');
    switch (up) {
      case 'M':
        current = point(rel && have_current);
        start = current;
        have_current = true;
        command = rel ? 'l' : 'L';  // following pairs are line-tos
        previous = 'M';
        break;
      case 'L': {
        const Point2 p = point(rel);
        add_segment(out, BezierCurve({current, p}));
        current = p;
        previous = 'L';
        break;
      }
      case 'H': {
        Rational x = s.number();
        const Point2 p{rel ? current.x + x : x, current.y};
        add_segment(out, BezierCurve({current, p}));
        current = p;
        previous = 'L';
        break;
      }
      case 'V': {
        Rational y = s.number();
        const Point2 p{current.x, rel ? current.y + y : y};
        add_segment(out, BezierCurve({current, p}));
        current = p;
        previous = 'L';
        break;
      }
      case 'C':
      case 'S': {
        Point2 c1 = up == 'S' ? (previous == 'C' ? current + current - last_cubic : current) : point(rel);
        const Point2 c2 = point(rel);
        const Point2 p = point(rel);
        add_segment(out, BezierCurve({current, c1, c2, p}));
        last_cubic = c2;
        current = p;
        previous = 'C';
        break;
      }
      case 'Q':
      case 'T': {
        const Point2 c1 = up == 'T' ? (previous == 'Q' ? current + current - last_quad : current) : point(rel);
        const Point2 p = point(rel);
        add_segment(out, BezierCurve({current, c1, p}));
        last_quad = c1;
        current = p;
        previous = 'Q';
        break;
      }
      case 'A': {
        Rational rx = s.number();
        Rational ry = s.number();
        Rational rot = s.number();
        const bool large = s.flag();
        const bool sweep = s.flag();
        const Point2 p = point(rel);
        append_arc(out, current, std::move(rx), std::move(ry), rot, large, sweep, p, what, site, !arcs_to_cubics);
        current = p;
        previous = 'A';
        break;
      }
      case 'Z':
        if (current != start) add_segment(out, BezierCurve({current, start}));
        current = start;
        previous = 'Z';
        drawn = false;
        break;
      default:
        s.fail("unknown path command");
    }
  }
  end_subpath();
  return out;
}

}  // namespace certmesh::io::svg_detail
