// certmesh/quality/enclosures.hpp — certified intervals for the extreme values of det J,
// the scaled Jacobian and MIPS^2 of a Bézier triangle map (paper Sec. 3.3, 5.2.1).
//
// Branch and bound over the 1-to-4 sub-nets of quality/jacobian_subnet.hpp: the bound side
// of each interval comes from coefficients (convex hull property), the other side is an
// exact value (a corner coefficient, i.e. the value at a known point). The sub-net holding
// the weakest bound is split first, until the interval is within tolerance
//     upper - lower <= absolute  or  upper - lower <= relative * max(|lower|, |upper|)
// or the limits are reached (converged = false; the interval is still certified).
//
// MIPS is enclosed squared, MIPS^2 = (4/3) Q^2 / det^2, so the bounds stay rational
// (no sqrt3). Per sub-net, with all Det_g > 0: Q <= r det with r = max_g Q_g / Det_g
// (termwise), so MIPS^2 <= (4/3) r^2 there. Measures and reference: certified_tests.hpp.
#pragma once

#include "certmesh/quality/certified_tests.hpp"

#include <functional>

namespace certmesh {

struct EnclosureOptions {
  SubdivisionLimits limits{10, 20000};
  Rational relative_tolerance{1, 1000};
  Rational absolute_tolerance{0};
};

struct Enclosure {
  Rational lower, upper;  // lower <= true value <= upper
  bool converged = false;
  int depth = 0;
  std::size_t subnets = 1;
};

Enclosure min_det_enclosure(const IntegerJacobianNets& nets, const EnclosureOptions& options = {});
Enclosure max_det_enclosure(const IntegerJacobianNets& nets, const EnclosureOptions& options = {});

// From the two det enclosures: [min.lower / max.upper, min.upper / max.lower], lower
// clamped at 0; exactly [0, 0] when some det value is <= 0 (not valid).
Enclosure scaled_jacobian_enclosure(const IntegerJacobianNets& nets, const EnclosureOptions& options = {});

struct MipsSquaredEnclosure {
  bool valid_corners = true;     // false: some exact det value is <= 0, MIPS is unbounded
  Rational lower;                // an exact MIPS^2 value (attained), when valid_corners
  std::optional<Rational> upper;  // certified upper bound; nullopt when none was found
  bool converged = false;
  int depth = 0;
  std::size_t subnets = 1;
};

MipsSquaredEnclosure max_mips_squared_enclosure(const IntegerJacobianNets& nets, const EnclosureOptions& options = {});

// The branch and bound behind max_mips_squared_enclosure, on the quotient r = Q / det itself
// (any Q in the nets' q slot that is >= 0 where det > 0, e.g. the MIPS numerator relative
// to a general domain, envelope/warp_quality.hpp): lower = the largest exact corner value,
// upper from max_g max(0, Q_g / Det_g) over sub-nets with all Det_g > 0. The worst sub-net is
// split until close_enough(lower, upper) or the limits. Fields as in MipsSquaredEnclosure.
using QuotientTolerance = std::function<bool(const Rational& lower, const Rational& upper)>;
struct QuotientEnclosure {
  bool valid_corners = true;
  Rational lower;
  std::optional<Rational> upper;
  bool converged = false;
  int depth = 0;
  std::size_t subnets = 1;
};
QuotientEnclosure max_quotient_enclosure(const IntegerJacobianNets& nets, const QuotientTolerance& close_enough,
                                         const SubdivisionLimits& limits);

}  // namespace certmesh
