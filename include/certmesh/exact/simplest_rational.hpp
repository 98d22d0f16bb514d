// certmesh/exact/simplest_rational.hpp — the simplest rational in an interval: the one of
// smallest denominator (and, among those, smallest numerator) in [lo, hi], from the
// continued fractions of the two ends (the Stern-Brocot tree's first node inside).
//
// Where a free rational parameter only has to lie near an irrational target (a Möbius factor
// near a fourth root, domain/network.hpp), the simplest one in a bracket around it keeps the
// bit lengths of everything computed from it small.
//
// Preconditions (InputError): 0 < lo <= hi.
#pragma once

#include "certmesh/exact/number.hpp"

namespace certmesh {

Rational simplest_rational_in(const Rational& lo, const Rational& hi);

}  // namespace certmesh
