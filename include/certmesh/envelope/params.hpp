// certmesh/envelope/params.hpp — the quality parameters of the mesher and the rational
// bounds derived from them (paper Sec. 5.1, Sec. 5.4.1, Appendix B).
//
//   tan_phi  t = tan(phi): minimal inner/outer envelope angle and linear-mesh angle
//   rho      scaled Jacobian lower bound (step (2d))
//   mu       MIPS upper bound on the output (relative to the equilateral triangle)
//
// MIPS m = s + 1/s with s = sigma1/sigma2 >= 1, so s(m) = (m + sqrt(m^2 - 4)) / 2 and
// S(m) = 2 s(m) = m + sqrt(m^2 - 4). The warp limit of Sec. 5.4.1 is
//     mu_g = x + 1/x,   x = S(mu) / S(mu_phi) = s(mu) / s(mu_phi),
// mu_phi = (3 + t^2) / (sqrt3 t) (worst linear triangle with angles >= phi, Appendix B).
// All three are irrational; here they are replaced by rationals on the safe side:
//   mu_phi_upper >= mu_phi,  mu_g_lower <= mu_g,  composed_mips_upper >= the composite.
//
//   s ^                  s + 1/s is increasing for s >= 1, and S, s are increasing in m:
//     |        /         so lower bounds of s (x) give lower bounds of MIPS (mu_g) and
//     |      /           upper bounds of s give upper bounds of MIPS, as long as every
//     |____/             bound used stays >= 1 (checked).
//     +--------> m
#pragma once

#include "certmesh/exact/number.hpp"

#include <optional>

namespace certmesh::envelope {

struct QualityParams {
  Rational tan_phi{109, 200};  // phi = 28.59 degrees (geom/angle.hpp kDefaultTanPhi)
  Rational rho{1, 2};
  Rational mu{5};
  int quality_depth = 10;  // adaptive subdivision levels of the certified tests (Sec. 5.2.1)
  int rounding_k = 20;     // apex rounding: moved by <= 2^-k |pn - p0| (geom/circumcenter.hpp)
};

// Rational U >= mu_phi = (3 + t^2) / (sqrt3 t), within about 2^-40 relative; t > 0
// (std::invalid_argument otherwise).
Rational mu_phi_upper(const Rational& tan_phi);

// Rational L <= mu_g(mu, phi) (Sec. 5.4.1), within about 2^-30 relative, L > 2, and
// such that composed_mips_upper(L, mu_phi^2) < mu - 2^-32 mu (the per-element bound of an
// output element stays below mu despite that function's own rounding).
// nullopt when mu <= mu_phi (no warp limit can guarantee mu: the termination guard; the
// pipeline rejects such mu) and also when mu exceeds mu_phi by so little (< ~2^-40) that
// no rational lower bound above 2 was found.
std::optional<Rational> mu_g_lower(const Rational& mu, const Rational& tan_phi);

// Rational upper bound of the MIPS of g o l, where g has MIPS <= warp_mips_upper (relative
// to its domain) and the linear map l has MIPS^2 = linear_mips_squared (geom/mips.hpp:
// linear_mips_squared): s(g o l) <= s(g) s(l), result s + 1/s rounded up. Arguments below
// the minimum 2 (resp. 4) are treated as 2 (4): MIPS is never below 2.
Rational composed_mips_upper(const Rational& warp_mips_upper, const Rational& linear_mips_squared);

// Appendix E: a corner of angle tau >= atan(tan_tau) warped by a map g of MIPS s + 1/s
// (s = sigma1 / sigma2) keeps an angle of at least
//     tau' = cot^-1((s cos^2(tau/2) - s^-1 sin^2(tau/2)) / sin tau)
//          = cot^-1((s (r + 1) - (r - 1) / s) / (2 t)),   t = tan tau, r = sqrt(1 + t^2),
// increasing in r and in s, so upper bounds of both give an upper bound of cot tau'.
// The largest warp limit m in (2, cap], on a 2^-40 grid (cap itself when it fits), whose
// s(m) is proven to keep cot tau' <= 1 / tan_target_upper, i.e. tau' >= the target angle
// when tan_target_upper >= tan(target); nullopt when no m > 2 is proven to (the target is
// not below tau). tan_tau, tan_target_upper > 0 and cap > 2 (std::invalid_argument).
std::optional<Rational> warp_mips_for_angle(const Rational& tan_tau, const Rational& tan_target_upper,
                                            const Rational& cap);

}  // namespace certmesh::envelope
