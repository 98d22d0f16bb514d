#include "certmesh/envelope/params.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/sqrt_bounds.hpp"
#include "certmesh/geom/mips.hpp"

#include <algorithm>
#include <stdexcept>

namespace certmesh::envelope {

namespace {

// Bounded bit lengths: thresholds end up in every termwise test of (2c).
constexpr long kResultGrid = 40;

}  // namespace

Rational mu_phi_upper(const Rational& tan_phi) {
  // mu_phi > 0, so sqrt_upper of its exact square is an upper bound of it.
  return sqrt_upper(worst_mips_squared_for_min_angle(tan_phi), 44);
}

std::optional<Rational> mu_g_lower(const Rational& mu, const Rational& tan_phi) {
  const Rational mu_phi_sq = worst_mips_squared_for_min_angle(tan_phi);
  if (mu.sign() <= 0 || mu * mu <= mu_phi_sq) return std::nullopt;  // mu <= mu_phi exactly
  for (int bits = 44; bits <= 44 * 8; bits *= 2) {
    // mu_phi <= phi_up and S increasing: S(mu_phi) <= phi_up + sqrt_upper(phi_up^2 - 4).
    // (phi_up >= mu_phi >= 2 by AM-GM on 3 + t^2 >= 2 sqrt3 t, so phi_up^2 - 4 >= 0.)
    const Rational phi_up = sqrt_upper(mu_phi_sq, bits);
    if (mu <= phi_up) continue;
    const Rational s_mu_low = mu + sqrt_lower(mu * mu - 4, bits);
    const Rational s_phi_up = phi_up + sqrt_upper(phi_up * phi_up - 4, bits);
    // x_low <= x = S(mu) / S(mu_phi); x + 1/x increases on [1, inf), so with
    // 1 < x_low <= x the value x_low + 1/x_low is <= mu_g.
    const Rational x_low = s_mu_low / s_phi_up;
    if (x_low <= 1) continue;
    const Rational g = x_low + 1 / x_low;  // > 2
    const Rational rounded = floor_to_dyadic(g, kResultGrid);
    Rational low = rounded > 2 ? rounded : g;
    // Keep the pipeline's per-element bound composed_mips_upper(low, lin^2) below mu for
    // every linear triangle (lin <= mu_phi), despite its own upward rounding: shrink low
    // towards 2 until the worst composite is below mu by a relative 2^-32.
    const Rational target = mu - mu * power_of_two(-32);
    // Geometrically growing steps 2^-34, 2^-33, ... of the distance to 2.
    for (long i = 0; i < 34 && composed_mips_upper(low, mu_phi_sq) > target; ++i)
      low -= (low - 2) * power_of_two(i - 34);
    if (const Rational shorter = floor_to_dyadic(low, kResultGrid); shorter > 2) low = shorter;
    if (composed_mips_upper(low, mu_phi_sq) > target) continue;
    return low;
  }
  return std::nullopt;
}

Rational composed_mips_upper(const Rational& warp_mips_upper, const Rational& linear_mips_squared) {
  // s(m) = (m + sqrt(m^2 - 4)) / 2 is increasing in m >= 2, so an upper bound of m gives
  // one of s; MIPS is >= 2 always, so clamping to 2 keeps every bound an upper bound.
  const Rational mg = std::max(warp_mips_upper, Rational(2));
  const Rational ml_sq = std::max(linear_mips_squared, Rational(4));
  constexpr int bits = 44;
  // s_g once per warp bound and thread: step 4 asks with one bound (mu_g) for most elements
  thread_local Rational last_mg{-1}, s_g;
  if (mg != last_mg) {
    s_g = (mg + sqrt_upper(mg * mg - 4, bits)) / 2;
    last_mg = mg;
  }
  const Rational s_l = (sqrt_upper(ml_sq, bits) + sqrt_upper(ml_sq - 4, bits)) / 2;
  // sigma1(AB) <= sigma1(A) sigma1(B), sigma2(AB) >= sigma2(A) sigma2(B): s(g o l) <= s_g s_l,
  // and s + 1/s increases for s >= 1 (s_g, s_l >= 1).
  const Rational s = s_g * s_l;
  return ceil_to_dyadic(s + 1 / s, kResultGrid);
}

std::optional<Rational> warp_mips_for_angle(const Rational& tan_tau, const Rational& tan_target_upper,
                                            const Rational& cap) {
  if (tan_tau <= 0 || tan_target_upper <= 0 || cap <= 2)
    throw std::invalid_argument("warp_mips_for_angle: needs tan_tau > 0, tan_target_upper > 0, cap > 2");
  constexpr int bits = 44;
  const Rational r = sqrt_upper(1 + tan_tau * tan_tau, bits);
  // cot tau' <= 1 / tan_target_upper, multiplied by 2 t tan_target_upper > 0.
  const auto fits = [&](const Rational& m) {
    const Rational s = (m + sqrt_upper(m * m - 4, bits)) / 2;
    return (s * (r + 1) - (r - 1) / s) * tan_target_upper <= 2 * tan_tau;
  };
  if (fits(cap)) return cap;
  // Bisection on the grid: lo = 2 stands for "nothing yet", hi does not fit.
  Rational lo{2}, hi = ceil_to_dyadic(cap, kResultGrid);
  while (hi - lo > power_of_two(-kResultGrid)) {
    const Rational mid = floor_to_dyadic((lo + hi) / 2, kResultGrid);
    if (mid <= lo || mid >= hi) break;
    (fits(mid) ? lo : hi) = mid;
  }
  if (lo <= 2) return std::nullopt;
  return lo;
}

}  // namespace certmesh::envelope
