// The parameters of one run (src/pipeline/mesh_params.hpp).
#include "mesh_params.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/tan_bounds.hpp"
#include "certmesh/geom/angle_degrees.hpp"

#include <algorithm>

namespace certmesh::pipeline {

namespace {

[[noreturn]] void refuse(const std::string& option, const std::string& why) {
  throw InputError(why, item_site(option));
}

// What mu_phi(phi_l) must stay below so that a free element's own certificate (the exact
// linear MIPS rounded up by 2^-32 relative, step 4) is at most mu.
Rational free_mips_limit(const Rational& mu) { return mu * (1 - power_of_two(-24)); }

// The smallest tan = k 2^-24 in (0, kMaxTanLinear] with mu_phi(tan) below free_mips_limit(mu)
// (mu_phi falls as the angle grows towards 60 degrees), kMaxTanLinear when none is.
Rational smallest_linear_tan(const Rational& mu) {
  const Rational limit = free_mips_limit(mu), grid = power_of_two(-24);
  const auto fits = [&](const Integer& k) { return envelope::mu_phi_upper(Rational(k) * grid) < limit; };
  Integer lo = 0, hi = floor_to_integer(kMaxTanLinear / grid);  // fits(hi) or nothing does
  if (!fits(hi)) return kMaxTanLinear;
  while (hi - lo > 1) {
    const Integer mid = (lo + hi) / 2;
    (fits(mid) ? hi : lo) = mid;
  }
  return Rational(hi) * grid;
}

std::string degrees_text(const Rational& deg) { return to_decimal(deg, 6) + " degrees"; }

// --min-angle (mesh_params.hpp): refuses what the bounds cannot guarantee, else tightens.
void apply_min_angle(MeshParams& p, const Rational& deg) {
  if (deg <= 0 || deg >= 90) refuse("--min-angle", "--min-angle must be in (0, 90) degrees, got " + to_decimal(deg, 8));
  const Rational t_up = tan_degrees_above(deg, 12);
  const std::string phi_in = "atan(" + to_fraction_string(p.tan_inside) + ") = " +
                             to_decimal(cot_angle_degrees_below(1 / p.tan_inside, 100), 5) + " degrees";
  if (t_up >= p.tan_inside || t_up > kMaxTanLinear)
    refuse("--min-angle", "--min-angle " + degrees_text(deg) + " is not below phi = " + phi_in +
                              " (--tan-phi, at most 28.59 degrees): the linear triangles are only known to"
                              " have angles >= phi (Chew's refinement terminates up to 28.6 degrees) and a warp"
                              " can only lower an angle (Appendix E); give a smaller --min-angle");
  if (p.options.tan_phi_linear && *p.options.tan_phi_linear < t_up)
    refuse("--min-angle", "--min-angle " + degrees_text(deg) + " needs the linear elements outside the envelopes to"
                              " have angles >= it, but --tan-phi-linear " + to_fraction_string(*p.options.tan_phi_linear) +
                              " allows smaller ones; give a larger --tan-phi-linear, or none");
  p.tan_linear = std::max(p.tan_linear, t_up);
  const auto m = envelope::warp_mips_for_angle(p.tan_inside, t_up, p.mu_g);
  if (!m)
    refuse("--min-angle", "--min-angle " + degrees_text(deg) + " is too close to phi = " + phi_in +
                              ": no warp limit above 2 keeps it (Appendix E); give a smaller --min-angle");
  p.mu_g = *m;
}

}  // namespace

bool net_within_size(const BezierTriangle& net, const MeshOptions& options) {
  if (!options.max_edge) return true;
  const Rational h2 = *options.max_edge * *options.max_edge;
  for (std::size_t i = 0; i < net.net.size(); ++i)
    for (std::size_t j = i + 1; j < net.net.size(); ++j)
      if (squared_distance(net.net[i], net.net[j]) > h2) return false;
  return true;
}

void check_bits(std::size_t bits, const MeshParams& params, const std::string& where) {
  if (bits > params.options.max_bits)
    throw LimitError(where + " needs coordinates of " + std::to_string(bits) + " bits, above --max-bits " +
                         std::to_string(params.options.max_bits),
                     "--max-bits");
}

MeshParams derive_params(const MeshOptions& o, bool projective_free) {
  MeshParams p;
  p.options = o;
  p.free_mu = projective_free ? o.mu * Rational(15, 16) : o.mu;
  if (o.rho < 0 || o.rho >= 1) refuse("--rho", "rho must be in [0, 1), got " + to_decimal(o.rho, 8));
  if (o.tan_phi <= 0) refuse("--tan-phi", "tan(phi) must be positive");
  p.tan_phi = o.tan_phi;
  p.tan_outer = o.tan_phi_outer.value_or(o.tan_phi);
  p.tan_linear = o.tan_phi_linear ? *o.tan_phi_linear : smallest_linear_tan(p.free_mu);
  if (o.tan_phi_outer && (p.tan_outer <= 0 || p.tan_outer > o.tan_phi))
    refuse("--tan-phi-outer", "--tan-phi-outer must be in (0, tan(phi)] = (0, " + to_decimal(o.tan_phi, 8) +
                                  "]: bisection only drives the outer angles towards phi and above (Sec. 4.1)");
  if (p.tan_linear <= 0) refuse("--tan-phi-linear", "--tan-phi-linear must be positive");
  if (p.tan_linear > kMaxTanLinear)
    refuse("--tan-phi-linear", "the linear mesh angle tan = " + to_decimal(p.tan_linear, 8) + " is above " +
                                   to_fraction_string(kMaxTanLinear) +
                                   " (28.6 degrees), where Chew's refinement (step 3) is no longer known to"
                                   " terminate; give --tan-phi-linear " +
                                   to_fraction_string(kMaxTanLinear) + " or less (Fig. 26 angles)");
  // Envelopes two apart along a curve are about one envelope apart: a margin of more than
  // one element could never be met, and the bisections would multiply without end.
  if (o.lambda < 0 || o.lambda > 1)
    refuse("--lambda", "lambda must be in [0, 1] (the margin in element sizes), got " + to_decimal(o.lambda, 8));
  if (o.max_edge && *o.max_edge <= 0)
    refuse("--max-edge", "--max-edge must be positive, got " + to_decimal(*o.max_edge, 8));
  p.tan_inside = std::min(p.tan_phi, kMaxTanLinear);
  const auto mu_g = envelope::mu_g_lower(o.mu, p.tan_inside);
  if (!mu_g)
    refuse("--mu", "mu = " + to_decimal(o.mu, 8) + " is not above mu_phi = " +
                       to_decimal(envelope::mu_phi_upper(p.tan_inside), 8) +
                       " (the worst linear triangle with angles >= phi, Appendix B): no mesh can guarantee"
                       " it; choose a larger --mu or a larger angle (--tan-phi)");
  if (!(envelope::mu_phi_upper(p.tan_linear) < free_mips_limit(o.mu)))
    refuse("--tan-phi-linear", "the linear mesh angle tan = " + to_decimal(p.tan_linear, 8) +
                                   " allows free elements of MIPS up to mu_phi = " +
                                   to_decimal(envelope::mu_phi_upper(p.tan_linear), 8) + ", not below mu = " +
                                   to_decimal(o.mu, 8) + " (Appendix B); give a larger --tan-phi-linear, or none");
  p.mu_g = *mu_g;
  if (o.min_angle_degrees) apply_min_angle(p, *o.min_angle_degrees);
  p.phi = angle_from_tan(p.tan_phi);
  p.phi_outer = angle_from_tan(p.tan_outer);
  p.four_phi = multiply_angle(p.phi, 4);
  p.quality.tan_phi = o.tan_phi;
  p.quality.rho = o.rho;
  p.quality.mu = o.mu;
  p.quality.quality_depth = o.quality_depth;
  p.quality.rounding_k = o.rounding_k;
  return p;
}

}  // namespace certmesh::pipeline
