// The oracle (verify/verify_mesh.hpp).
#include "certmesh/verify/verify_mesh.hpp"

#include "certmesh/bezier/jacobian.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/parallel.hpp"

#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace certmesh::verify {

namespace {

std::string frac(const Rational& r) { return to_fraction_string(r); }
std::string dec(const Rational& r) { return to_decimal(r, 6); }
std::string bary_text(const Bary& b) { return "(" + frac(b[0]) + ", " + frac(b[1]) + ", " + frac(b[2]) + ")"; }

// What the control net says against a refuted angle_lower (a cot: larger is a smaller angle).
std::string angle_truth(const ElementCheck& e) {
  return e.angle_cot ? " (the cot of the smallest corner angle is " + frac(*e.angle_cot) + ")"
                     : " (some corner has no interior angle)";
}

// The counters and findings of one element's check.
void record(VerifyReport& r, std::size_t t, const ElementCheck& e, const MeshElement& me, const VerifyOptions& o) {
  auto fail = [&](const std::string& s) { r.findings.push_back({t, s}); };
  if (e.valid == Certainty::Fails) {
    ++r.invalid;
    std::string s = "not valid: det J = " + (e.witness_det ? frac(*e.witness_det) : std::string("?")) +
                    " <= 0 at barycentric " + (e.witness ? bary_text(*e.witness) : std::string("?"));
    if (e.witness_point) s += " = point (" + dec(e.witness_point->x) + ", " + dec(e.witness_point->y) + ")";
    fail(s);
  } else if (e.valid == Certainty::Undecided) {
    ++r.validity_undecided;
    fail("validity undecided at depth " + std::to_string(o.depth));
  }
  if (e.rho == Certainty::Fails) ++r.rho_failed, fail("scaled Jacobian < " + dec(*o.rho));
  if (e.rho == Certainty::Undecided) ++r.rho_undecided, fail("scaled Jacobian >= " + dec(*o.rho) + " undecided");
  if (e.mu == Certainty::Fails) ++r.mu_failed, fail("MIPS > " + dec(*o.mu));
  if (e.mu == Certainty::Undecided) ++r.mu_undecided, fail("MIPS <= " + dec(*o.mu) + " undecided");
  for (const auto& [claim, name, value] : {std::tuple{e.sj_claim, "sj_lower", me.sj_lower},
                                           std::tuple{e.mips_claim, "mips_upper", me.mips_upper},
                                           std::tuple{e.angle_claim, "angle_lower", me.angle_lower}}) {
    if (!claim) continue;
    if (*claim == Certainty::Holds) ++r.claims_verified;
    else if (*claim == Certainty::Fails)
      ++r.claims_refuted, fail(std::string("claimed ") + name + " " + frac(*value) + " is false" +
                               (value == me.angle_lower ? angle_truth(e) : std::string()));
    else ++r.claims_undecided, fail(std::string("claimed ") + name + " " + frac(*value) + " undecided");
  }
}

// Corners of element t farther apart than max_edge, exactly: the first such pair, if any.
std::optional<std::string> too_wide(const Mesh& mesh, std::size_t t, const Rational& max_edge) {
  const BezierTriangle b = mesh.element(t);
  const Rational h2 = max_edge * max_edge;
  for (int l = 0; l < 3; ++l) {
    const Point2& p = b.net[triangle_corner_index(mesh.order, l)];
    const Point2& q = b.net[triangle_corner_index(mesh.order, (l + 1) % 3)];
    if (squared_distance(p, q) > h2)
      return "corners " + std::to_string(l) + " and " + std::to_string((l + 1) % 3) + " are more than " + dec(max_edge) +
             " apart (squared distance " + dec(squared_distance(p, q)) + ")";
  }
  return std::nullopt;
}

}  // namespace

void QualitySummary::add(const ElementCheck& e) {
  ++elements;
  if (e.valid != Certainty::Holds) ++not_valid;
  const Rational sj = e.cert.sj_lower ? *e.cert.sj_lower : Rational(0);
  if (!min_sj || sj < *min_sj) min_sj = sj;
  if (!e.cert.mips_upper) mips_unbounded = true;
  else if (!max_mips || *e.cert.mips_upper > *max_mips) max_mips = *e.cert.mips_upper;
}

bool VerifyReport::pass() const {
  return all.not_valid == 0 && size_failed == 0 && rho_failed + rho_undecided + mu_failed + mu_undecided == 0 &&
         claims_refuted + claims_undecided == 0 && edges.conforming() && (!curves || curves->conforming()) &&
         (!lines || lines->conforming_all());
}

VerifyReport verify_mesh(const Mesh& mesh, const VerifyOptions& options) {
  if (mesh.triangles.empty()) throw InputError("the mesh has no triangles: nothing to verify");
  ElementRequest request;
  request.rho = options.rho;
  request.mu = options.mu;
  request.check_claims = options.check_claims;
  request.tags_known = options.tags_known;
  request.depth = options.depth;
  // Elements are certified independently (on options.threads threads) and recorded in
  // element order: the report does not depend on the thread count.
  struct Checked {
    ElementCheck e;
    std::optional<std::string> too_wide;
    std::optional<Rational> area;
  };
  const bool rational = mesh.is_rational();
  std::vector<Checked> checked(mesh.triangles.size());
  parallel_for(options.threads, mesh.triangles.size(), [&](std::size_t t) {
    Checked& c = checked[t];
    c.e = check_element(mesh, t, request);
    if (options.max_edge) c.too_wide = too_wide(mesh, t, *options.max_edge);
    if (!rational) c.area = signed_area(mesh.element(t));
  });
  VerifyReport r;
  if (!rational) r.area = Rational(0);
  r.elements.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    ElementCheck& e = checked[t].e;
    const MeshElement& me = mesh.triangles[t];
    r.all.add(e);
    r.per_tag[options.tags_known ? to_string(me.tag) : "all"].add(e);
    record(r, t, e, me, options);
    if (checked[t].too_wide) ++r.size_failed, r.findings.push_back({t, *checked[t].too_wide});
    if (r.area) *r.area += *checked[t].area;
    r.elements.push_back(std::move(e));
  }
  r.edges = check_shared_edges(mesh);
  if (options.curves && options.lines)
    r.lines = check_line_elements(mesh, r.edges.boundary_edges, *options.lines, *options.curves,
                                  options.curves_not_required, options.line_depth);
  else if (options.curves) r.curves = check_curve_edges(mesh, *options.curves, options.curves_not_required);
  return r;
}

}  // namespace certmesh::verify
