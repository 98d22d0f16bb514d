// src/cli/cmd_certify.cpp — `certmesh certify`: certified quality of one Bézier triangle.
//
//   certmesh certify [FILE.json] [--rho R] [--mu M] [--depth D]
//
// FILE.json is {"degree": n, "net": [["x", "y"], ...]} with the (n+1)(n+2)/2 control
// points in FORMATS.md order (numbers or "p/q" strings, read exactly). Without a file a
// bundled cubic is certified: one curved (cubic) edge and two straight edges, inner
// control point by barycentric extension (Construction 3.1) — a warp-map-like element.
// Prints certified enclosures of the scaled Jacobian and of the maximal MIPS (decimals
// and the exact rational bounds) and whether scaled Jacobian >= rho and MIPS <= mu hold.
// Exit: 0 both hold, 1 a bound fails or is undecided at the depth limit, 2 bad input.
// Defaults rho = 1/2, mu = 5 (the parameters of FORMATS.md's example), depth 10 (Sec. 5.2.1).
#include "args.hpp"
#include "command.hpp"
#include "guarded.hpp"

#include "certmesh/bezier/barycentric_extension.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/io/json.hpp"
#include "certmesh/quality/element_certificate.hpp"

#include <iostream>

namespace certmesh::cli {

namespace {

constexpr int kMaxDegree = 40;
const char* kUsage = "usage: certmesh certify [FILE.json] [--rho R] [--mu M] [--depth D]\n";

BezierTriangle bundled_triangle() {
  const Point2 v0(0, 0), v1(4, 0), apex(2, 3);
  const BezierCurve arc({v0, Point2(1, -1), Point2(3, Rational(-1, 4)), v1});  // asymmetric bulge
  return from_edges(arc, BezierCurve({v1, apex}), BezierCurve({apex, v0}));
}

BezierTriangle read_triangle(const std::string& path) {
  const io::JsonValue doc = io::read_json_file(path);
  if (!doc.is_object()) throw InputError(io::json_location(path, doc) + "expected an object {\"degree\": n, \"net\": [...]}");
  const int n = static_cast<int>(io::json_integer(io::json_required(doc, "degree", path, "the triangle"), path,
                                                  "degree", 1, kMaxDegree));
  const io::JsonValue& net = io::json_required(doc, "net", path, "the triangle");
  if (!net.is_array() || net.items.size() != triangle_net_size(n))
    throw InputError(io::json_location(path, net) + "net: degree " + std::to_string(n) + " needs an array of " +
                     std::to_string(triangle_net_size(n)) + " control points");
  BezierTriangle t{n, {}};
  for (std::size_t m = 0; m < net.items.size(); ++m) {
    const io::JsonValue& p = net.items[m];
    const std::string what = "control point " + std::to_string(m);
    if (!p.is_array() || p.items.size() != 2)
      throw InputError(io::json_location(path, p) + what + ": expected [x, y]");
    t.net.push_back({io::json_rational(p.items[0], path, what + " x"), io::json_rational(p.items[1], path, what + " y")});
  }
  return t;
}

std::string interval(const Rational& lo, const Rational& hi) {
  return "[" + to_decimal(lo, 8) + ", " + to_decimal(hi, 8) + "]";
}

int run(const std::vector<std::string>& argv) {
  return run_guarded("certify", kUsage, [&]() -> int {
    const Args args(argv, {"--rho", "--mu", "--depth"}, {});
    if (args.positional().size() > 1) throw UsageError("expected at most one input file");
    const Rational rho = args.rational("--rho").value_or(Rational(1, 2));
    const Rational mu = args.rational("--mu").value_or(Rational(5));
    const int depth = static_cast<int>(args.integer("--depth", 0, 20).value_or(10));
    const bool bundled = args.positional().empty();
    const BezierTriangle t = bundled ? bundled_triangle() : read_triangle(args.positional()[0]);

    const IntegerJacobianNets nets = integer_jacobian_nets(t);
    EnclosureOptions options;
    options.limits.max_depth = depth;
    const ElementCertificate c = certify_element(nets, options);
    const CertifiedAnswer sj = scaled_jacobian_at_least(nets, rho, options.limits);
    const CertifiedAnswer mips = mips_at_most(nets, mu, options.limits);

    std::cout << "triangle:        " << (bundled ? "bundled cubic (one cubic edge, two straight, barycentric extension)"
                                                 : args.positional()[0])
              << "\ndegree:          " << t.degree << " (" << t.net.size() << " control points)"
              << "\nvalid (det J>0): " << to_string(c.valid)
              << "\nscaled Jacobian: " << interval(c.scaled_jacobian.lower, c.scaled_jacobian.upper)
              << "  exact [" << to_fraction_string(c.scaled_jacobian.lower) << ", "
              << to_fraction_string(c.scaled_jacobian.upper) << "]\n";
    if (c.mips_squared.valid_corners && c.mips_squared.upper) {
      std::cout << "MIPS:            " << interval(sqrt_lower(c.mips_squared.lower, 40), sqrt_upper(*c.mips_squared.upper, 40))
                << "  MIPS^2 exact [" << to_fraction_string(c.mips_squared.lower) << ", "
                << to_fraction_string(*c.mips_squared.upper) << "]\n";
    } else {
      std::cout << "MIPS:            unbounded (det J <= 0 somewhere or not certified at depth " << depth << ")\n";
    }
    std::cout << "certificate:     sj_lower = " << (c.sj_lower ? to_fraction_string(*c.sj_lower) : "null")
              << ", mips_upper = " << (c.mips_upper ? to_fraction_string(*c.mips_upper) : "null") << '\n'
              << "scaled Jacobian >= " << to_fraction_string(rho) << ": " << to_string(sj.answer) << '\n'
              << "MIPS <= " << to_fraction_string(mu) << ": " << to_string(mips.answer) << '\n';
    return sj.answer == Certainty::Holds && mips.answer == Certainty::Holds ? kOk : kCheckFailed;
  }, "");
}

const Registration reg{"certify", "certified scaled Jacobian / MIPS bounds of one Bézier triangle", &run};

}  // namespace

}  // namespace certmesh::cli
