// Tests of the SVG reader (io/svg_input.hpp): path commands, shapes, transforms, arcs,
// bad files, the intersection report, SVG icons shipped with Debian packages, and what is
// drawn: contour groups (fill rule, filled or stroke only) from the style cascade, <use>,
// hidden and never-rendered elements, with exact areas (the Green integral of x dy).
#include "certmesh/bezier/rational_curve.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/curve_shape.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/mesh_reader.hpp"
#include "certmesh/io/svg_input.hpp"

namespace fs = std::filesystem;
using namespace certmesh;
using io::parse_svg;
using io::SvgOptions;

namespace {

std::string svg(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\">\n" + body + "\n</svg>\n";
}

// Shapes drawn as strokes only: their curves are exactly the segments written (a filled
// open subpath would get its closing segment).
std::string stroked(const std::string& body) { return svg("<g fill='none' stroke='black'>" + body + "</g>"); }

std::vector<BezierCurve> curves_of(const std::string& body, bool arcs = false) {
  SvgOptions o;
  o.arcs_to_cubics = arcs;
  std::vector<BezierCurve> out;
  for (const auto& c : parse_svg(stroked(body), "t.svg", o).curves.curves) out.push_back(c.curve);
  return out;
}

Point2 P(const char* x, const char* y) { return {parse_rational(x), parse_rational(y)}; }

// Does some note of the reader contain `text`?
bool says(const io::SvgReadResult& r, const std::string& text) {
  for (const auto& n : r.notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

// The body draws exactly one curve (as a stroke): the segment from a to b.
void check_segment(const std::string& body, const Point2& a, const Point2& b) {
  CAPTURE(body);
  const auto c = curves_of(body);
  REQUIRE(c.size() == 1);
  CHECK(c[0] == BezierCurve({a, b}));
}

// Each text is in some note (a missing one is reported by itself).
void check_notes(const io::SvgReadResult& r, std::initializer_list<const char*> texts) {
  for (const char* t : texts) {
    CAPTURE(t);
    CHECK(says(r, t));
  }
}

// Decimal text of an exact terminating decimal (k / 1000), as SVG writes numbers.
std::string dec(const Rational& r) { return to_decimal(r, 40); }

std::string message_of(const std::string& text, bool arcs = false) {
  SvgOptions o;
  o.arcs_to_cubics = arcs;
  try {
    parse_svg(text, "bad.svg", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("svg numbers: exponents, implicit separators, signs and commas are read exactly") {
  const auto c = curves_of("<path d='M1.5e-3-.5.5-2L-3.25E1 3.,4 5'/>");
  REQUIRE(c.size() == 3);
  CHECK(c[0].poles[0] == Point2(Rational(3, 2000), Rational(-1, 2)));
  CHECK(c[0].poles[1] == Point2(Rational(1, 2), Rational(-2)));  // "-.5.5" is -0.5 then 0.5
  CHECK(c[1].poles[1] == Point2(Rational(-325, 10), Rational(3)));
  CHECK(c[2].poles[1] == Point2(Rational(4), Rational(5)));
  CHECK(c[1].poles[0] == c[0].poles[1]);
}

TEST_CASE("svg path: relative commands give exactly the absolute curves (seeded random)") {
  std::mt19937 rng(20261212);
  std::uniform_int_distribution<int> coord(-50000, 50000);
  auto rnd = [&] { return Point2(Rational(coord(rng), 1000), Rational(coord(rng), 1000)); };
  for (int round = 0; round < 30; ++round) {
    std::vector<Point2> p;
    for (int k = 0; k < 9; ++k) p.push_back(rnd());
    auto xy = [](const Point2& q) { return dec(q.x) + " " + dec(q.y); };
    auto rel = [&](const Point2& q, const Point2& from) { return xy(q - from); };
    // M p0 L p1 C p2 p3 p4 Q p5 p6 H p7.x V p8.y Z
    const std::string abs = std::string(1, 'M') += xy(p[0]) + " L" + xy(p[1]) + " C" + xy(p[2]) + "," + xy(p[3]) + "," + xy(p[4]) +
                            " Q" + xy(p[5]) + " " + xy(p[6]) + " H" + dec(p[7].x) + " V" + dec(p[8].y) + " Z";
    const Point2 h{p[7].x, p[6].y};
    const std::string r = std::string(1, 'm') += xy(p[0]) + " l" + rel(p[1], p[0]) + " c" + rel(p[2], p[1]) + " " + rel(p[3], p[1]) +
                          " " + rel(p[4], p[1]) + " q" + rel(p[5], p[4]) + " " + rel(p[6], p[4]) + " h" +
                          dec(p[7].x - p[6].x) + " v" + dec(p[8].y - p[6].y) + " z";
    const auto a = curves_of("<path d='" + abs + "'/>");
    const auto b = curves_of("<path d='" + r + "'/>");
    REQUIRE(a.size() == 6);
    REQUIRE(b.size() == a.size());
    for (std::size_t k = 0; k < a.size(); ++k) CHECK(a[k] == b[k]);
    CHECK(a[1] == BezierCurve({p[1], p[2], p[3], p[4]}));
    CHECK(a[2] == BezierCurve({p[4], p[5], p[6]}));
    CHECK(a[3] == BezierCurve({p[6], h}));
    CHECK(a[4] == BezierCurve({h, Point2{p[7].x, p[8].y}}));
    CHECK(a[5] == BezierCurve({Point2{p[7].x, p[8].y}, p[0]}));  // the closing line of Z
  }
}

TEST_CASE("svg path: S and T reflect the previous control point, implicit repeats") {
  const auto c = curves_of("<path d='M0 0 C1 2 3 2 4 0 S7 -2 8 0 M10 0 Q11 2 12 0 T14 0 T16 0 M0 5 1 5 2 6'/>");
  REQUIRE(c.size() == 7);
  CHECK(c[1] == BezierCurve({P("4", "0"), P("5", "-2"), P("7", "-2"), P("8", "0")}));
  CHECK(c[3] == BezierCurve({P("12", "0"), P("13", "-2"), P("14", "0")}));
  CHECK(c[4] == BezierCurve({P("14", "0"), P("15", "2"), P("16", "0")}));
  CHECK(c[5] == BezierCurve({P("0", "5"), P("1", "5")}));  // M with extra pairs: line-tos
  CHECK(c[6] == BezierCurve({P("1", "5"), P("2", "6")}));
  // S after a non-cubic uses the current point as first control point.
  const auto s = curves_of("<path d='M0 0 L1 0 S2 1 3 0'/>");
  CHECK(s[1] == BezierCurve({P("1", "0"), P("1", "0"), P("2", "1"), P("3", "0")}));
}

TEST_CASE("svg path: Z adds no zero-length line; zero-length segments are dropped with a note") {
  const auto r = parse_svg(stroked("<path d='M0 0 L1 0 L0 1 L0 0 Z M5 5 L5 5 L6 5'/>"), "t.svg");
  REQUIRE(r.curves.curves.size() == 4);
  CHECK(r.curves.curves[2].curve.back() == P("0", "0"));
  CHECK(says(r, "dropped 1 zero-length segment"));
}

TEST_CASE("svg shapes: polygon, polyline, rect and line") {
  const auto c = curves_of(
      "<polygon points='0,0 4,0 4,3'/><polyline points='0 0 1 1 2 0'/>"
      "<rect x='1' y='2' width='3' height='0.5'/><line x1='0' y1='0' x2='-1' y2='2'/>");
  REQUIRE(c.size() == 3 + 2 + 4 + 1);
  CHECK(c[2] == BezierCurve({P("4", "3"), P("0", "0")}));
  CHECK(c[4] == BezierCurve({P("1", "1"), P("2", "0")}));
  CHECK(c[5] == BezierCurve({P("1", "2"), P("4", "2")}));
  CHECK(c[7] == BezierCurve({P("4", "2.5"), P("1", "2.5")}));
  CHECK(c[9] == BezierCurve({P("0", "0"), P("-1", "2")}));
}

TEST_CASE("svg transforms: composition equals applying the matrices one by one (seeded)") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> v(-9, 9);
  for (int round = 0; round < 20; ++round) {
    Rational m[6];
    do {
      for (auto& x : m) x = Rational(v(rng), 4);
    } while (m[0] * m[3] - m[1] * m[2] == 0);
    const Rational tx(v(rng)), ty(v(rng)), s(v(rng) == 0 ? 2 : 3);
    const Point2 p{Rational(v(rng)), Rational(v(rng))}, q{Rational(v(rng)), Rational(v(rng)) + 20};
    std::string mat = "matrix(";
    for (int k = 0; k < 6; ++k) mat += dec(m[k]) + (k < 5 ? " " : ")");
    const std::string body = "<g transform='translate(" + dec(tx) + "," + dec(ty) + ")'><g transform='" + mat +
                             " scale(" + dec(s) + ")'><line x1='" + dec(p.x) + "' y1='" + dec(p.y) + "' x2='" +
                             dec(q.x) + "' y2='" + dec(q.y) + "' transform='rotate(90)'/></g></g>";
    const auto c = curves_of(body);
    REQUIRE(c.size() == 1);
    auto apply = [&](Point2 a) {
      a = Point2{-a.y, a.x};  // rotate(90)
      a = s * a;
      a = Point2{m[0] * a.x + m[2] * a.y + m[4], m[1] * a.x + m[3] * a.y + m[5]};
      return a + Point2{tx, ty};
    };
    CHECK(c[0] == BezierCurve({apply(p), apply(q)}));
  }
}

TEST_CASE("svg transforms: rotate about a centre, skew by 45, exactness refusals name the element") {
  const auto c = curves_of("<line x1='2' y1='1' x2='3' y2='1' transform='rotate(-270 1 1)'/>"
                           "<line x1='0' y1='1' x2='0' y2='2' transform='skewX(45)'/>");
  CHECK(c[0] == BezierCurve({P("1", "2"), P("1", "3")}));
  CHECK(c[1] == BezierCurve({P("1", "1"), P("2", "2")}));
  const std::string m = message_of(svg("<g id='outer'>\n<path id='leaf' transform='rotate(33)' d='M0 0 L1 1'/></g>"));
  CHECK(m.find("leaf") != std::string::npos);
  CHECK(m.find("bad.svg:4") != std::string::npos);
  CHECK(m.find("rotate(33)") != std::string::npos);
  CHECK(message_of(svg("<g transform='scale(0)'><path d='M0 0 L1 1'/></g>")).find("singular") != std::string::npos);
  CHECK(message_of(svg("<path transform='skewX(30)' d='M0 0 L1 1'/>")).find("skewX(30)") != std::string::npos);
}

namespace {
// Every exact point of the rational curves of `body` at parameters k/16 and k/7 lies on the
// ellipse ((x - cx)/rx)^2 + ((y - cy)/ry)^2 = 1; returns the number of curves.
std::size_t check_on_ellipse(const std::string& body, const Point2& c, const Rational& rx, const Rational& ry) {
  CAPTURE(body);
  const auto r = parse_svg(stroked(body), "t.svg", SvgOptions{});
  CHECK(!r.approximated);
  for (const InputCurve& ic : r.curves.curves) {
    REQUIRE(ic.is_rational());
    const RationalBezierCurve rc = ic.rational();
    CHECK(regularity(rc).status == Certainty::Holds);
    const Rational k = rc.weights[1] * rc.weights[1] / (rc.weights[0] * rc.weights[2]);
    CHECK(k >= Rational(1, 2));  // pieces of at most 90 degrees: cos^2(theta/2) >= 1/2
    CHECK(k < 1);
    for (int q : {7, 16})
      for (int j = 0; j <= q; ++j) {
        const Point2 p = evaluate(rc, Rational(j, q));
        const Rational u = (p.x - c.x) / rx, v = (p.y - c.y) / ry;
        CHECK(u * u + v * v == 1);
      }
  }
  for (std::size_t k = 0; k + 1 < r.curves.curves.size(); ++k)
    CHECK(r.curves.curves[k].curve.back() == r.curves.curves[k + 1].curve.front());  // chained exactly
  return r.curves.curves.size();
}
}  // namespace

TEST_CASE("svg arcs and circles without the flag: exact rational quadratics") {
  CHECK(check_on_ellipse("<circle cx='1' cy='3' r='2'/>", P("1", "3"), Rational(2), Rational(2)) == 4);
  CHECK(check_on_ellipse("<circle cx='0.5' cy='0' r='1.5' transform='translate(1 2) scale(3)'/>", P("2.5", "2"),
                         Rational(9, 2), Rational(9, 2)) == 4);
  CHECK(check_on_ellipse("<ellipse cx='1' cy='-2' rx='3' ry='0.25'/>", P("1", "-2"), Rational(3), Rational(1, 4)) == 4);
  // A circle's quarter is (1,0), (1,1), (0,1) with weights (1, 1, 2), moved.
  const auto unit = parse_svg(stroked("<circle r='1'/>"), "t.svg", SvgOptions{});
  CHECK(unit.curves.curves[0].curve == BezierCurve({P("1", "0"), P("1", "1"), P("0", "1")}));
  CHECK(unit.curves.curves[0].weights == std::vector<Rational>{Rational(1), Rational(1), Rational(2)});
  // Path arcs with a rational centre: (0,0) -> (1,1) on the unit circle about (0,1); a large
  // arc of radius 5 about (3,-4) from (0,0) to (6,0), split at the axis points.
  CHECK(check_on_ellipse("<path d='M0 0 A1 1 0 0 1 1 1'/>", P("0", "1"), Rational(1), Rational(1)) == 1);
  CHECK(check_on_ellipse("<path d='M0 0 A5 5 0 1 1 6 0'/>", P("3", "-4"), Rational(5), Rational(5)) >= 3);
  CHECK(check_on_ellipse("<path d='M0 0 A5 5 0 0 1 6 0'/>", P("3", "4"), Rational(5), Rational(5)) >= 1);
  CHECK(check_on_ellipse("<path d='M0 0 a2 1 90 0 0 1 2'/>", P("1", "0"), Rational(1), Rational(2)) == 1);
  // Rounded corners: 4 lines, 4 exact quarters.
  const auto rect = parse_svg(stroked("<rect width='2' height='2' rx='0.5'/>"), "t.svg", SvgOptions{});
  REQUIRE(rect.curves.curves.size() == 8);
  std::size_t rational = 0;
  for (const InputCurve& ic : rect.curves.curves) rational += ic.is_rational() ? 1 : 0;
  CHECK(rational == 4);
  // An irrational centre is refused by name, suggesting the approximation.
  const std::string m = message_of(svg("<path id='a1' d='M0 0 A1 1 0 0 1 1 0'/>"));
  CHECK(m.find("a1") != std::string::npos);
  CHECK(m.find("irrational") != std::string::npos);
  CHECK(m.find("--arcs-to-cubics") != std::string::npos);
}

TEST_CASE("svg arcs and circles: approximated exactly-joined with the flag") {

  SvgOptions o;
  o.arcs_to_cubics = true;
  const auto circle = parse_svg(svg("<circle cx='1' cy='2' r='3'/>"), "t.svg", o);
  CHECK(circle.approximated);
  REQUIRE(circle.curves.curves.size() == 4);
  const Point2 centre = P("1", "2");
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& a = circle.curves.curves[k].curve;
    CHECK(a.back() == circle.curves.curves[(k + 1) % 4].curve.front());  // closed exactly
    CHECK(squared_distance(a.front(), centre) == 9);
    const Rational d2 = squared_distance(evaluate(a, Rational(1, 2)), centre);
    CHECK(d2 > Rational(9) * Rational(999, 1000));
    CHECK(d2 < Rational(9) * Rational(1001, 1000));
  }

  // Random arcs: end points exact, pieces chained, every piece close to the circle.
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> v(-20, 20);
  for (int round = 0; round < 40; ++round) {
    const Point2 c{Rational(v(rng)), Rational(v(rng))};
    const Point2 a = c + Point2{Rational(3), Rational(4)};
    const Point2 b = c + (round % 2 ? Point2{Rational(-5), Rational(0)} : Point2{Rational(4), Rational(-3)});
    const int large = round % 3 == 0 ? 1 : 0, sweep = (round / 2) % 2;
    const std::string d = std::string(1, 'M') += dec(a.x) + " " + dec(a.y) + " A5 5 17 " + std::to_string(large) + " " +
                          std::to_string(sweep) + " " + dec(b.x) + " " + dec(b.y);
    const auto r = parse_svg(stroked("<path d='" + d + "'/>"), "t.svg", o);
    const auto& cs = r.curves.curves;
    REQUIRE(!cs.empty());
    CHECK(cs.size() <= 5);
    CHECK(cs.front().curve.front() == a);
    CHECK(cs.back().curve.back() == b);
    // Which of the two circles through a, b of radius 5 is used depends on the flags; the
    // pieces' points are all at distance 5 from one centre (a point of the arc's circle).
    for (std::size_t k = 0; k + 1 < cs.size(); ++k) CHECK(cs[k].curve.back() == cs[k + 1].curve.front());
    const Point2 m0 = evaluate(cs.front().curve, Rational(1, 2));
    bool near_some_centre = false;
    for (const Point2& cand : {c, a + b - c}) {
      bool all = true;
      for (const auto& piece : cs) {
        const Rational d2 = squared_distance(evaluate(piece.curve, Rational(1, 2)), cand);
        all = all && d2 > Rational(25) * Rational(999, 1000) && d2 < Rational(25) * Rational(1001, 1000);
      }
      near_some_centre = near_some_centre || all;
    }
    CHECK(near_some_centre);
    (void)m0;
  }
}

TEST_CASE("svg arc flags: the large-arc flag picks the long way, the sweep flag the direction") {
  SvgOptions o;
  o.arcs_to_cubics = true;
  // Quarter of the unit circle from (1,0) to (0,1): small arc counter-clockwise is one piece;
  // large arc the other way round is three quarters (three pieces).
  const auto small = parse_svg(stroked("<path d='M1 0 A1 1 0 0 1 0 1'/>"), "t.svg", o).curves.curves;
  const auto large = parse_svg(stroked("<path d='M1 0 A1 1 0 1 0 0 1'/>"), "t.svg", o).curves.curves;
  CHECK(small.size() == 1);
  CHECK(large.size() == 3);
  CHECK(large[0].curve.back() == P("0", "-1"));  // clockwise from (1,0) about (0,0)
  CHECK(large[1].curve.back() == P("-1", "0"));
}

TEST_CASE("svg arcs: radii too small are scaled up, x-axis-rotation 90 swaps the axes") {
  SvgOptions o;
  o.arcs_to_cubics = true;
  // Radius 1 cannot span (0,0)-(4,0): scaled to 2 (spec F.6.6), a half circle about (2,0),
  // counter-clockwise (sweep 1) through the axis point (2,-2).
  const auto half = parse_svg(stroked("<path d='M0 0 A1 1 0 0 1 4 0'/>"), "t.svg", o).curves.curves;
  REQUIRE(half.size() == 2);
  CHECK(half[0].curve.back() == P("2", "-2"));
  CHECK(half[1].curve.back() == P("4", "0"));
  // rx = 1 along y, ry = 2 along x after rotate 90: half ellipse about (2,0) through (2,-1).
  const auto ell = parse_svg(stroked("<path d='M0 0 A1 2 90 0 1 4 0'/>"), "t.svg", o).curves.curves;
  REQUIRE(ell.size() == 2);
  CHECK(ell[0].curve.back() == P("2", "-1"));
  // Any rotation is fine for circles; not for ellipses.
  CHECK(parse_svg(svg("<path d='M0 0 A1 1 33 0 1 1 1'/>"), "t.svg", o).approximated);
  CHECK(message_of(svg("<path id='e' d='M0 0 A1 2 33 0 1 1 1'/>"), true).find("x-axis-rotation 33") != std::string::npos);
}

TEST_CASE("svg: skipped elements are listed, hidden ones ignored, nested svg is a group") {
  const auto r = parse_svg(stroked("<defs><path d='M0 0 L9 9'/></defs><text>hi</text>"
                               "<path d='M0 0 L1 0' style='display: none'/><svg><path d='M0 0 L2 0'/></svg>"
                               "<sodipodi:namedview/><use href='#x'/>"),
                           "t.svg");
  REQUIRE(r.curves.curves.size() == 1);
  CHECK(r.curves.curves[0].curve.back() == P("2", "0"));
  check_notes(r, {"skipped 1 shape in <defs> (drawn only through <use>)", "1 <use> with a missing target",
                  "1 display:none", "ignored 1 <text>"});
  CHECK(!r.approximated);
}

TEST_CASE("svg bad files: clear errors with the line, never a crash") {
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases = {
      {"<svg><path d='M0 0 L1 1'/>", "never closed"},
      {"<svg>\n<g></svg>", "does not match"},
      {"<svg>\n<path d='M0 0 L1 1/>\n</svg>", "bad.svg:"},
      {"<svg>\n<!-- open comment\n<path/></svg>", "unterminated comment"},
      {"<svg><path d='M0 0 X1 1'/></svg>", "unknown path command 'X'"},
      {"<svg><path d='L1 1'/></svg>", "begin with M"},
      {"<svg><path d='M0 0 C1 1 2'/></svg>", "expected a number"},
      {"<svg><polygon points='0 0 1'/></svg>", "odd number"},
      {"<svg><rect width='1'/></svg>", "height is missing"},
      {"<svg><rect width='1mm' height='1'/></svg>", "unit 'mm'"},
      {"<svg><rect width='-1' height='1'/></svg>", "negative"},
      {"<html><path d='M0 0 L1 1'/></html>", "not <svg>"},
      {"<svg><g/></svg>", "no curves"},
      {"", "no XML elements"},
      {"<svg><path d='M0 0 L1 1' d='M0 0'/></svg>", "given twice"},
      {"<svg><path d=M0/></svg>", "must be quoted"},
      {"<svg><path d='M0 0 &bogus; L1 1'/></svg>", "unknown entity"},
      {"<svg><g transform='rotate(90'><path d='M0 0 L1 1'/></g></svg>", "expected ')'"},
      {"<svg><g transform='spin(3)'><path d='M0 0 L1 1'/></g></svg>", "unknown transform"},
      {"<svg><g transform='scale(1 2 3)'><path d='M0 0 L1 1'/></g></svg>", "takes 1 or 2"},
      {"<svg><path d='M0 0 A1 1 0 2 1 1 1'/></svg>", "arc flag"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.text);
    const std::string m = message_of(c.text, c.text.find("arc") != std::string::npos || c.text.find("A1") != std::string::npos);
    CHECK(m.find(c.expect) != std::string::npos);
  }
  // Truncations of a valid file at every length: an InputError or a result, nothing else.
  const std::string good = svg("<g transform='translate(1 2)'><path id='p' d='M0 0 C1 2 3 2 4 0 Q5 5 6 0 Z'/>"
                               "<rect x='0' y='0' width='2' height='3'/></g>");
  for (std::size_t n = 0; n < good.size(); ++n) {
    try {
      parse_svg(good.substr(0, n), "cut.svg");
    } catch (const InputError&) {
    }
  }
}

TEST_CASE("svg intersection report names the overlapping elements and stays quiet otherwise") {
  const auto crossing = parse_svg(svg("<rect id='left' x='0' y='0' width='4' height='4'/>\n"
                                      "<rect id='right' x='2' y='1' width='4' height='2'/>\n"
                                      "<polygon id='far' points='20,20 21,20 21,21'/>"),
                                  "d.svg");
  const auto lines = io::svg_intersection_report(crossing);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].find("left") != std::string::npos);
  CHECK(lines[0].find("right") != std::string::npos);
  CHECK(lines[0].find("far") == std::string::npos);

  const auto apart = parse_svg(svg("<rect x='0' y='0' width='1' height='1'/><rect x='3' y='0' width='1' height='1'/>"), "d.svg");
  CHECK(io::svg_intersection_report(apart).empty());

  const auto bow = parse_svg(svg("<path id='bow' d='M0 0 L2 2 L2 0 L0 2 Z'/>"), "d.svg");
  const auto b = io::svg_intersection_report(bow);
  REQUIRE(b.size() == 1);
  CHECK(b[0].find("bow") != std::string::npos);
  CHECK(b[0].find("(1, 1)") != std::string::npos);  // the exact crossing point
  CHECK(io::svg_intersection_report(bow.curves).size() == 1);
}

TEST_CASE("svg: icons shipped with Debian packages parse or are refused cleanly") {
  std::vector<fs::path> files;
  for (const char* dir : {"/usr/share/icons/Adwaita/scalable", "/usr/share/icons/hicolor/scalable", "/usr/share/icons"}) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      if (it->path().extension() == ".svg" && it->is_regular_file(ec)) files.push_back(it->path());
    if (!files.empty()) break;
  }
  if (files.empty()) {
    MESSAGE("skipped: no SVG icons under /usr/share/icons on this machine");
    return;
  }
  std::sort(files.begin(), files.end());
  if (files.size() > 60) files.resize(60);
  SvgOptions o;
  o.arcs_to_cubics = true;
  std::size_t parsed = 0, refused = 0, curves = 0;
  for (const auto& f : files) {
    CAPTURE(f.string());
    try {
      const auto r = io::read_svg(f.string(), o);
      ++parsed;
      curves += r.curves.curves.size();
      for (const auto& c : r.curves.curves) CHECK(c.curve.degree() >= 1);
      for (std::size_t k = 0; k < r.curves.curves.size(); ++k)
        CHECK(r.labels[k].find(f.string()) != std::string::npos);
    } catch (const InputError& e) {
      ++refused;
      CHECK(std::string(e.what()).find(f.string()) != std::string::npos);
    }
  }
  MESSAGE("Debian icons: " << parsed << " parsed (" << curves << " curves), " << refused << " refused");
  CHECK(parsed > 0);
}

TEST_CASE("svg: the hand-written leaf drawing (nested translate / scale / rotate about a centre)") {
  const auto r = io::read_svg(std::string(CERTMESH_TEST_DATA) + "/svg/leaf.svg");
  const auto& c = r.curves.curves;
  REQUIRE(c.size() == 3 + 4);
  CHECK(c[1].curve == BezierCurve({P("90", "30"), P("110", "50"), P("110", "70"), P("90", "80")}));  // S reflects
  CHECK(c[2].curve.back() == c[0].curve.front());  // Q ends at the start: Z adds nothing
  // rotate(90, 2.5, 2.5) maps (0,0) to (5,0) and (5,0) to (5,5); then scale(2), translate(45 45).
  CHECK(c[3].curve == BezierCurve({P("55", "45"), P("55", "55")}));
  CHECK(r.labels[3].find("inset") != std::string::npos);
  REQUIRE(r.curves.groups.size() == 2);
  CHECK(r.curves.groups[0].filled);
  CHECK_FALSE(r.curves.groups[1].filled);  // stroke only: feature curves
  CHECK(c[3].group == 1);
  CHECK(io::svg_intersection_report(r).empty());
}

TEST_CASE("mesh_reader: the format comes from the content; JSON and MSH of one mesh agree exactly") {
  const std::string dir = std::string(CERTMESH_TEST_DATA) + "/verify/";
  const io::MeshFile j = io::read_mesh_any(dir + "good_p2.json");
  const io::MeshFile m = io::read_mesh_any(dir + "good_p2.msh");
  CHECK(j.format == io::MeshFormat::CertmeshJson);
  CHECK(j.tags_known);
  CHECK(m.format == io::MeshFormat::GmshMsh);
  CHECK(!m.tags_known);
  REQUIRE(j.mesh.triangles.size() == m.mesh.triangles.size());
  // Lagrange node (1.1, 0.9) is exactly the Bézier control point (6/5, 4/5) of the shared edge.
  for (std::size_t t = 0; t < j.mesh.triangles.size(); ++t) CHECK(j.mesh.element(t).net == m.mesh.element(t).net);
  CHECK_THROWS_AS(io::parse_mesh_any("   hello", "x.txt"), InputError);
  CHECK_THROWS_AS(io::parse_mesh_any("", "empty"), InputError);
  CHECK_THROWS_AS(io::parse_mesh_any("$MeshFormat\n9.9 0 8\n", "v.msh"), InputError);
}

TEST_CASE("svg: seeded random byte mutations of a drawing give a result or an InputError") {
  const std::string good = svg(
      "<g transform='translate(1 2) scale(2)'><path id='p' d='M0 0 C1 2 3 2 4 0 S7 -2 8 0 Q9 3 6 4 T2 5 Z "
      "m1 1 h2 v1 a1 1 0 0 1 -1 1 z'/><rect x='0' y='0' width='2' height='3' rx='0.5'/>"
      "<polygon points='10,10 12,10 11,12'/><circle cx='5' cy='5' r='1'/></g>");
  SvgOptions o;
  o.arcs_to_cubics = true;
  REQUIRE_NOTHROW(parse_svg(good, "m.svg", o));
  std::mt19937 rng(4242);
  const std::string alphabet = "<>/='\" \n-+.,e0123456789MLHVCSQTZAmlhvcsqtzagpr()&;#x";
  std::uniform_int_distribution<std::size_t> pos(0, good.size() - 1), pick(0, alphabet.size() - 1), edits(1, 4);
  std::size_t accepted = 0, refused = 0;
  for (int round = 0; round < 400; ++round) {
    std::string t = good;
    for (std::size_t k = edits(rng); k > 0; --k) t[pos(rng)] = alphabet[pick(rng)];
    try {
      const auto r = parse_svg(t, "m.svg", o);
      ++accepted;
      for (const auto& c : r.curves.curves) CHECK(!is_constant(c.curve));  // no zero-length curves
      CHECK(r.labels.size() == r.curves.curves.size());
    } catch (const InputError&) {
      ++refused;
    }
  }
  MESSAGE("mutations: " << accepted << " accepted, " << refused << " refused with a message");
}

// --- What is drawn: contour groups, the style cascade, <use> -------------------------------

namespace {

io::SvgReadResult read_data(const std::string& name) {
  return io::read_svg(std::string(CERTMESH_TEST_DATA) + "/svg/" + name);
}

std::vector<std::size_t> curves_in(const CurveInput& in, std::size_t group) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < in.curves.size(); ++k)
    if (in.curves[k].group == group) out.push_back(k);
  return out;
}

// The Green integral of x dy over the curves [first, last) of the input: the signed area
// of closed contours (positive counter-clockwise with the y axis up).
Rational x_dy(const CurveInput& in, std::size_t first, std::size_t last) {
  Rational a(0);
  for (std::size_t k = first; k < last; ++k) a += x_dy_integral(in.curves[k].curve);
  return a;
}

Rational group_x_dy(const CurveInput& in, std::size_t group) {
  Rational a(0);
  for (std::size_t k : curves_in(in, group)) a += x_dy_integral(in.curves[k].curve);
  return a;
}

// Winding number of p (on no curve) with respect to the straight curves of a group.
int winding(const CurveInput& in, std::size_t group, const Point2& p) {
  int w = 0;
  for (std::size_t k : curves_in(in, group)) {
    const BezierCurve& c = in.curves[k].curve;
    REQUIRE(c.degree() == 1);
    const Point2 &a = c.front(), &b = c.back();
    const Rational side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
    if (a.y <= p.y && p.y < b.y && side > 0) ++w;
    if (b.y <= p.y && p.y < a.y && side < 0) --w;
  }
  return w;
}

bool filled_at(const CurveInput& in, std::size_t group, const Point2& p) {
  const int w = winding(in, group, p);
  return in.groups[group].fill_rule == FillRule::NonZero ? w != 0 : w % 2 != 0;
}

// The drawn area of polygons with integer corners in [0, n)^2: unit cells whose centre
// some filled group fills.
int drawn_cells(const CurveInput& in, int n) {
  int cells = 0;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y) {
      const Point2 centre{Rational(2 * x + 1, 2), Rational(2 * y + 1, 2)};
      bool drawn = false;
      for (std::size_t g = 0; g < in.groups.size(); ++g)
        drawn = drawn || (in.groups[g].filled && filled_at(in, g, centre));
      cells += drawn ? 1 : 0;
    }
  return cells;
}

}  // namespace

TEST_CASE("svg groups: an invisible background (fill none, no stroke) is skipped, a stroked spine is a feature") {
  const auto r = read_data("frame_and_shape.svg");
  const CurveInput& in = r.curves;
  REQUIRE(in.groups.size() == 2);
  CHECK(in.groups[0].name == "path#blob (line 14)");
  CHECK(in.groups[0].filled);
  CHECK(in.groups[0].fill_rule == FillRule::NonZero);
  CHECK(!in.groups[1].filled);  // fill: none with a stroke: feature curves
  CHECK(in.groups[1].name == "path (line 17)");
  REQUIRE(in.curves.size() == 4 + 1);  // the spine stays open: no closing segment
  CHECK(curves_in(in, 0).size() == 4);
  CHECK(curves_in(in, 1) == std::vector<std::size_t>{4});
  // the patch as drawn: (20,20) (60,20) (60,50) (20,50), counter-clockwise with y up
  CHECK(group_x_dy(in, 0) == 40 * 30);
  for (const auto& c : in.curves) CHECK(c.curve.front().x >= 10);  // neither background nor clip rectangle
  check_notes(r, {"used 1 filled element (nonzero) and 1 stroke-only element as feature curves",
                  "1 shape in <clipPath>", "1 with neither fill nor stroke", "clip-path on 1 element",
                  "stroke-linecap"});
}

TEST_CASE("svg groups: <use> of a <symbol> (viewBox scaled into the use's size) and of a shape in <defs>") {
  const auto r = read_data("symbol_use.svg");
  const CurveInput& in = r.curves;
  REQUIRE(in.groups.size() == 3);
  REQUIRE(in.curves.size() == 4 + 4 + 3);
  // viewBox 0 0 10 10 into 20 x 20 at (20, 5): scale 2, then translate
  CHECK(in.curves[0].curve == BezierCurve({P("20", "5"), P("40", "5")}));
  CHECK(in.curves[2].curve == BezierCurve({P("40", "25"), P("20", "25")}));
  CHECK(group_x_dy(in, 0) == 400);
  CHECK(group_x_dy(in, 1) == 400);
  CHECK(in.curves[4].curve.front() == P("60", "5"));
  CHECK(in.groups[0].fill_rule == FillRule::NonZero);
  CHECK(in.groups[1].fill_rule == FillRule::EvenOdd);  // inherited from the <use>
  CHECK(in.groups[0].name == "path#sqpath (line 9) via <use> (line 11)");
  // translate(100 0), then x = 1, y = 2: the triangle (0,0) (6,0) (0,6) at (101, 2)
  CHECK(in.curves[8].curve == BezierCurve({P("101", "2"), P("107", "2")}));
  CHECK(group_x_dy(in, 2) == 18);
  for (const auto& g : in.groups) CHECK(g.filled);
  for (std::size_t k = 0; k < in.curves.size(); ++k) CHECK(in.curves[k].group == (k < 4 ? 0u : k < 8 ? 1u : 2u));
  CHECK(says(r, "3 of them drawn through <use>"));
  CHECK(!says(r, "skipped"));  // the originals were drawn through <use>
}

TEST_CASE("svg groups: <style> classes: fill none, fill-rule evenodd, display none, specificity, !important") {
  const auto r = read_data("css_classes.svg");
  const CurveInput& in = r.curves;
  REQUIRE(in.groups.size() == 4);
  CHECK(in.groups[0].name == "path (line 16)");
  CHECK(!in.groups[0].filled);  // .outline: fill none, stroked
  CHECK(in.groups[1].filled);
  CHECK(in.groups[1].fill_rule == FillRule::EvenOdd);  // path.holey
  CHECK(in.groups[2].name == "rect#keep (line 20)");   // #keep beats rect { fill: none }
  CHECK(in.groups[2].filled);
  CHECK(in.groups[3].name == "rect (line 21)");  // !important beats the style attribute
  CHECK(in.groups[3].filled);
  CHECK(in.curves.size() == 4 + 8 + 4 + 4);  // .gone and the unfilled, unstroked rect: skipped
  // the two squares of .holey run the same way: evenodd makes the inner one a hole
  const std::vector<std::size_t> holey = curves_in(in, 1);
  REQUIRE(holey.size() == 8);
  CHECK(x_dy(in, holey[0], holey[0] + 4) == 400);
  CHECK(x_dy(in, holey[4], holey[4] + 4) == 100);
  CHECK(filled_at(in, 1, P("7", "7")));
  CHECK(!filled_at(in, 1, P("15", "15")));
  check_notes(r, {"1 display:none", "1 with neither fill nor stroke", "a:hover", "@media"});
}

TEST_CASE("svg groups: two overlapping filled squares are two nonzero groups; the drawing is their union") {
  const auto r = read_data("overlapping_squares.svg");
  const CurveInput& in = r.curves;
  REQUIRE(in.groups.size() == 2);
  for (std::size_t g = 0; g < 2; ++g) {
    CHECK(in.groups[g].filled);
    CHECK(in.groups[g].fill_rule == FillRule::NonZero);
    CHECK(curves_in(in, g).size() == 4);
    CHECK(group_x_dy(in, g) == 100);
  }
  CHECK(in.groups[1].name == "rect#b (line 5)");
  CHECK(drawn_cells(in, 20) == 175);  // 100 + 100 - 25: the overlap is drawn (not a hole)
}

TEST_CASE("svg groups: a figure-eight path: its lobes cancel in x dy, both are filled by either rule") {
  const auto r = read_data("figure_eight.svg");
  const CurveInput& in = r.curves;
  REQUIRE(in.groups.size() == 1);
  REQUIRE(in.curves.size() == 6);
  CHECK(group_x_dy(in, 0) == 0);
  CHECK(winding(in, 0, P("2", "2")) == -winding(in, 0, P("2", "6")));
  CHECK(std::abs(winding(in, 0, P("2", "2"))) == 1);
  CHECK(winding(in, 0, P("2", "9")) == 0);
  CHECK(filled_at(in, 0, P("2", "2")));
  CHECK(filled_at(in, 0, P("2", "6")));
}

TEST_CASE("svg groups: a glyph with an overlapping stem: nonzero fills the overlap, evenodd does not") {
  const auto r = read_data("glyph.svg");
  const CurveInput& in = r.curves;
  REQUIRE(in.groups.size() == 2);
  CHECK(in.groups[0].fill_rule == FillRule::NonZero);
  CHECK(in.groups[1].fill_rule == FillRule::EvenOdd);
  for (std::size_t g = 0; g < 2; ++g) {
    const std::vector<std::size_t> c = curves_in(in, g);
    REQUIRE(c.size() == 8);
    CHECK(x_dy(in, c[0], c[0] + 4) == 20);  // the stem
    CHECK(x_dy(in, c[4], c[4] + 4) == 20);  // the bowl, the same orientation
    const Rational dx(20 * static_cast<int>(g));
    CHECK(winding(in, g, Point2{dx + Rational(3, 2), Rational(2)}) == 2);
    CHECK(filled_at(in, g, Point2{dx + Rational(1, 2), Rational(8)}));
  }
  CHECK(filled_at(in, 0, P("1.5", "2")));
  CHECK(!filled_at(in, 1, P("21.5", "2")));
  // drawn areas: nonzero 20 + 20 - 4 = 36, evenodd 36 - 4 = 32
  int nonzero = 0, evenodd = 0;
  for (int x = 0; x < 40; ++x)
    for (int y = 0; y < 10; ++y) {
      const Point2 c{Rational(2 * x + 1, 2), Rational(2 * y + 1, 2)};
      nonzero += filled_at(in, 0, c) ? 1 : 0;
      evenodd += filled_at(in, 1, c) ? 1 : 0;
    }
  CHECK(nonzero == 36);
  CHECK(evenodd == 32);
}

TEST_CASE("svg groups: filled open subpaths are closed, stroked ones are not; a line is never filled") {
  const auto r = parse_svg(svg("<path d='M0 0 L4 0 L4 3 M10 0 L11 0 L10 1 Z'/>\n"
                               "<polyline points='0 10 4 10 4 13' stroke='red' fill='none'/>\n"
                               "<polyline points='0 20 4 20 4 23'/>\n"
                               "<line x1='0' y1='0' x2='9' y2='9' stroke='black'/>\n"
                               "<line x1='0' y1='0' x2='9' y2='0'/>"),
                           "t.svg");
  const CurveInput& in = r.curves;
  REQUIRE(in.groups.size() == 4);
  CHECK(curves_in(in, 0).size() == 3 + 3);  // the closing segment follows its subpath
  CHECK(in.curves[2].curve == BezierCurve({P("4", "3"), P("0", "0")}));
  CHECK(x_dy(in, 0, 3) == 6);
  CHECK(!in.groups[1].filled);
  CHECK(curves_in(in, 1).size() == 2);
  CHECK(curves_in(in, 2).size() == 3);
  CHECK(group_x_dy(in, 2) == 6);
  CHECK(!in.groups[3].filled);  // the stroked line; the unstroked one draws nothing
  CHECK(curves_in(in, 3).size() == 1);
  CHECK(says(r, "closed 2 open subpaths"));
}

TEST_CASE("svg style: a CDATA style sheet as Illustrator writes it, comments, descendant selectors, !important") {
  const auto r = parse_svg(svg("<style type='text/css'>\n<![CDATA[\n\t.st0{fill:none;stroke:#000000;}\n"
                               "\t.st1{fill:#FFFFFF;} /* .st1{fill:none} */ g .st2 { fill: none }\n"
                               "\t#a.st1 { fill-rule: evenodd } .st1 { fill-rule: nonzero !important }\n]]>\n"
                               "</style>\n<rect class='st0' width='1' height='1'/>"
                               "<rect id='a' class='st1' width='2' height='2'/>"
                               "<g><rect class='st2' width='3' height='3' stroke='red'/></g>"
                               "<rect class='st2' width='4' height='4'/>"
                               "<style type='text/less'>rect { display: none }</style>"),
                           "t.svg");
  const CurveInput& in = r.curves;
  CHECK(says(r, "ignored 1 <style> not of type text/css"));
  REQUIRE(in.groups.size() == 4);
  CHECK((!in.groups[0].filled && in.groups[1].filled && !in.groups[2].filled && in.groups[3].filled));
  CHECK(in.groups[1].fill_rule == FillRule::NonZero);  // !important beats the id's specificity
  CHECK(group_x_dy(in, 2) == 9);
  CHECK(group_x_dy(in, 3) == 16);  // not in a <g>: filled
}

TEST_CASE("svg nested <svg>: x and y translate, the viewBox is fitted by preserveAspectRatio") {
  const std::string line = "<line x1='0' y1='1' x2='1' y2='1'/></svg>";
  const std::string box = "<svg width='20' height='10' viewBox='0 0 10 10'";
  check_segment("<svg x='5' y='1'>" + line, P("5", "2"), P("6", "2"));
  check_segment(box + ">" + line, P("5", "1"), P("6", "1"));  // meet: scale 1, centred in x
  check_segment(box + " preserveAspectRatio='none'>" + line, P("0", "1"), P("2", "1"));  // scale (2, 1)
  check_segment(box + " preserveAspectRatio='xMaxYMax slice'>" + line, P("0", "-8"), P("2", "-8"));  // scale 2
  CHECK(message_of("<svg><svg viewBox='0 0 1 1' width='50%' height='1'><path d='M0 0 H1 V1 Z'/></svg></svg>")
            .find("viewport of unknown size") != std::string::npos);
}

TEST_CASE("svg <switch>: only the first child that applies is drawn") {
  // as Adobe Illustrator writes: private data for itself first, then the drawing
  const std::string adobe = "<foreignObject requiredExtensions='http://ns.adobe.com/AdobeIllustrator/10.0/'/>";
  const CurveInput in = parse_svg(svg("<switch>" + adobe + "<rect requiredExtensions='http://x' width='1' height='1'/>" +
                                      "<rect systemLanguage='en' width='2' height='2'/><rect width='3' height='3'/></switch>"),
                                  "t.svg")
                            .curves;
  REQUIRE(in.groups.size() == 1);
  CHECK(group_x_dy(in, 0) == 4);
}

TEST_CASE("svg style: inheritance, visibility, opacity, transparent paint and the cascade keywords") {
  const auto r = parse_svg(svg("<g fill-rule='evenodd' visibility='hidden'>\n"
                               "  <rect width='1' height='1'/>\n"                                  // hidden
                               "  <rect width='2' height='2' visibility='visible'/>\n"             // evenodd
                               "  <rect width='3' height='3' style='fill-rule: inherit; visibility: inherit'/>\n"
                               "  <rect width='4' height='4' visibility='visible' style='fill-rule: initial'/>\n"
                               "</g>\n"
                               "<g opacity='0'><rect width='5' height='5'/></g>\n"
                               "<g style='opacity: 0%'><rect width='5' height='5'/></g>\n"
                               "<rect width='6' height='6' fill='rgba(0, 0, 0, 0)' stroke='#000'/>\n"
                               "<rect width='7' height='7' fill='#12345600'/>\n"
                               "<rect width='8' height='8' fill-opacity='0' stroke='blue'/>\n"
                               "<rect width='9' height='9' fill='transparent' stroke='blue' stroke-width='0'/>\n"
                               "<rect width='10' height='10' fill='#12' fill-rule='sideways'/>\n"
                               "<rect width='11' height='11' fill='none' style='fill: url(#gradient)'/>"),
                           "t.svg");
  const CurveInput& in = r.curves;
  REQUIRE(in.groups.size() == 6);
  CHECK(group_x_dy(in, 0) == 4);
  CHECK(in.groups[0].fill_rule == FillRule::EvenOdd);  // inherited
  CHECK(group_x_dy(in, 1) == 16);
  CHECK(in.groups[1].fill_rule == FillRule::NonZero);  // initial
  CHECK(group_x_dy(in, 2) == 36);
  CHECK(!in.groups[2].filled);  // alpha 0: stroke only
  CHECK(!in.groups[3].filled);  // fill-opacity 0: stroke only
  CHECK(group_x_dy(in, 4) == 100);  // invalid values are dropped: the inherited black, nonzero
  CHECK(in.groups[4].filled);
  CHECK(in.groups[4].fill_rule == FillRule::NonZero);
  CHECK(group_x_dy(in, 5) == 121);  // a paint server fills
  CHECK(in.groups[5].filled);
  // hidden: 1x1 and the inheriting 3x3; neither fill nor stroke: #rrggbb00, stroke-width 0
  check_notes(r, {"2 hidden (visibility)", "2 with opacity 0", "2 with neither fill nor stroke"});
}

TEST_CASE("svg style: CSS transform replaces the attribute; units and refusals say where") {
  const std::string line = "<line x1='1' y1='0' x2='2' y2='0' ";
  check_segment(line + "transform='scale(5)' style='transform: scale(3)'/>", P("3", "0"), P("6", "0"));
  check_segment(line + "style='transform: translate(1px, 2px) rotate(0.25turn)'/>", P("1", "3"), P("1", "4"));
  check_segment(line + "style='transform: translateX(4) scaleY(50%) skew(45deg)'/>", P("5", "0"), P("6", "0"));
  check_segment(line + "style='transform: none' transform='scale(9)'/>", P("1", "0"), P("2", "0"));
  auto refusal = [](const std::string& style) {
    return message_of(svg("<path d='M0 0 H1 V1 Z' style='" + style + "'/>"));
  };
  CHECK(refusal("transform: rotate(1rad)").find("rad is an irrational") != std::string::npos);
  CHECK(refusal("transform: translate(10%)").find("percentage") != std::string::npos);
  CHECK(refusal("transform: rotateX(90deg)").find("unknown transform 'rotatex'") != std::string::npos);
  const std::string m =
      message_of(svg("<style>\n.t { transform: rotate(30deg) }\n</style>\n<path class='t' d='M0 0 H1 V1 Z'/>"));
  CHECK(m.find("rule `.t`") != std::string::npos);
  CHECK(m.find("bad.svg:6") != std::string::npos);
  CHECK(message_of(svg("<path d='M0 0 H1 V1 Z' transform='scale(2)' style='transform-origin: center'/>"))
            .find("transform-origin") != std::string::npos);
  CHECK(message_of(svg("<rect width='1' height='1' style='width: 5px'/>")).find("width") != std::string::npos);
  // the same origin, or no transform: fine
  const auto origin = parse_svg(svg("<path d='M0 0 H1 V1 Z' transform='scale(2)' style='transform-origin: 0 0'/>"
                                    "<path d='M0 0 H1 V1 Z' style='transform-box: fill-box'/>"),
                                "t.svg");
  CHECK(origin.curves.curves.size() == 6);
  CHECK(origin.curves.curves[0].curve.back() == P("2", "0"));
}

TEST_CASE("svg <use>: cycles refused with the line, missing and external targets noted, copies multiply") {
  const std::string cycle = message_of(svg("<g id='a'>\n<use href='#a'/>\n</g><path d='M0 0 H1 V1 Z'/>"));
  CHECK(cycle.find("refers to itself") != std::string::npos);
  CHECK(cycle.find("bad.svg:4") != std::string::npos);
  const auto r = parse_svg(svg("<path id='p' d='M0 0 H1 V1 Z'/><use href='#nowhere'/><use href='other.svg#p'/>"
                               "<use href='#grad'/><linearGradient id='grad'/>"
                               "<use href='#p' x='10' style='display: none'/><use href='#p' x='20'/>"),
                           "t.svg");
  REQUIRE(r.curves.groups.size() == 2);
  CHECK(r.curves.curves[3].curve.front() == P("20", "0"));
  check_notes(r, {"1 <use> with a missing target", "1 <use> of another file",
                  "1 <use> of an element that is never drawn", "1 display:none"});
  // ten levels of doubling: 1024 copies of one square, in order, each its own group
  std::string body = "<defs><path id='u0' d='M0 0 H1 V1 Z'/>";
  for (int k = 1; k <= 10; ++k) {
    const std::string prev = "#u" + std::to_string(k - 1);
    body += "<g id='u" + std::to_string(k) + "'><use href='" + prev + "'/><use href='" + prev + "' x='" +
            std::to_string(1 << (k - 1)) + "'/></g>";
  }
  body += "</defs><use href='#u10'/>";
  const auto many = parse_svg(svg(body), "t.svg");
  REQUIRE(many.curves.groups.size() == 1024);
  for (std::size_t g = 0; g < 1024; ++g)
    CHECK(many.curves.curves[3 * g].curve.front() == Point2(Rational(static_cast<long>(g)), Rational(0)));
  // and twenty levels would be a million: refused
  std::string huge = "<defs><path id='u0' d='M0 0 H1 V1 Z'/>";
  for (int k = 1; k <= 20; ++k)
    huge += "<g id='u" + std::to_string(k) + "'><use href='#u" + std::to_string(k - 1) + "'/><use href='#u" +
            std::to_string(k - 1) + "'/></g>";
  CHECK(message_of(svg(huge + "</defs><use href='#u20'/>")).find("more than 100000") != std::string::npos);
}

TEST_CASE("svg strictness: two roots, text after the root, a trailing comma in transform arguments") {
  auto refusal = [](const std::string& name) {
    try {
      read_data(name);
    } catch (const InputError& e) {
      return std::make_pair(std::string(e.what()), e.site().line);
    }
    return std::make_pair(std::string(), std::size_t{0});
  };
  const auto roots = refusal("bad_two_roots.svg");
  CHECK(roots.first.find("bad_two_roots.svg:5: a second root element <svg>") != std::string::npos);
  CHECK(roots.second == 5);
  const auto text = refusal("bad_trailing_text.svg");
  CHECK(text.first.find("bad_trailing_text.svg:6: text after the root element") != std::string::npos);
  CHECK(text.second == 6);
  const auto comma = refusal("bad_transform_comma.svg");
  CHECK(comma.first.find("<g id=\"moved\"> attribute transform (line 4)") != std::string::npos);
  CHECK(comma.first.find("trailing comma in the arguments of scale") != std::string::npos);
  CHECK(comma.second == 4);
  // comma-wsp between functions is fine; commas before, after or doubled inside are not
  CHECK(curves_of("<line x1='0' y1='0' x2='1' y2='0' transform=' translate(5) , scale(2) '/>")[0] ==
        BezierCurve({P("5", "0"), P("7", "0")}));
  for (const char* t : {"scale(2,)", "scale(,2)", "scale(2,,3)", "translate(5),", ", translate(5)"}) {
    CAPTURE(t);
    const std::string m = message_of(svg(std::string("<path d='M0 0 H1 V1 Z' transform='") + t + "'/>"));
    CHECK(m.find("comma") != std::string::npos);
  }
  CHECK(message_of("<svg><path d='M0 0 H1 V1 Z'/></svg><!-- fine -->\n<?pi fine?>\n  ").empty());
  CHECK(message_of("junk<svg><path d='M0 0 H1 V1 Z'/></svg>").find("text before the root") != std::string::npos);
  CHECK(message_of("\xEF\xBB\xBF<svg><path d='M0 0 H1 V1 Z'/></svg>").empty());  // a byte order mark is fine
}
