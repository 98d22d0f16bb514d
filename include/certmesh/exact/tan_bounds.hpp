// certmesh/exact/tan_bounds.hpp — proven rational bounds on tan of an angle given in degrees.
//
// Users give angles in decimal degrees (`certmesh pslg --min-angle 28.6`); the
// mesher needs a rational t = tan(phi) on the safe side (DESIGN.md: angles are never
// computed, all tests are "t * max dot <= doubled area"). Where the value is used decides
// the side: a target angle needs t <= tan(deg) (the mesh then meets the user's angle), a
// printed "all angles >= deg" needs tan(deg) <= t_min of the mesh.
//
// How the bounds are proven (all exact rational arithmetic, no floating point):
//   pi      = 16 atan(1/5) - 4 atan(1/239)                 (Machin)
//   atan(y) = sum (-1)^k y^(2k+1) / (2k+1)                 0 < y < 1
//   sin(x)  = sum (-1)^k x^(2k+1) / (2k+1)!                0 < x < pi/2
//   cos(x)  = sum (-1)^k x^(2k) / (2k)!
// Each series alternates with strictly decreasing terms (from the second term on for
// cos, since x^2 < 12), so consecutive partial sums bracket the limit. With
// x_lo <= deg * pi / 180 <= x_hi (x_lo < x_hi strictly, pi is irrational) and sin
// increasing, cos decreasing and positive on (0, pi/2):
//   sin_lo(x_lo) / cos_hi(x_lo)  <  tan(x)  <  sin_hi(x_hi) / cos_lo(x_hi).
//
//      lower          tan(deg)          upper
//   ----|----------------*----------------|----     upper - lower <= 2^-bits * max(1, tan)
// Both bounds are then rounded outward to the dyadic grid 2^-(bits+2) Z (short numbers).
//
// Preconditions (std::invalid_argument, a caller bug): 0 < degrees < 90, bits >= 1.
#pragma once

#include "certmesh/exact/number.hpp"

namespace certmesh {

struct TanBounds {
  Rational lower;  // < tan(degrees)
  Rational upper;  // > tan(degrees)
};

TanBounds tan_degrees_bounds(const Rational& degrees, int bits = 64);

// A short rational strictly below tan(degrees) and within 10^-decimals of it: the bound
// rounded down to `decimals` decimal places (decimals >= 1).
Rational tan_degrees_below(const Rational& degrees, int decimals = 9);

// A short rational strictly above tan(degrees), within 10^-decimals of it.
Rational tan_degrees_above(const Rational& degrees, int decimals = 9);

}  // namespace certmesh
