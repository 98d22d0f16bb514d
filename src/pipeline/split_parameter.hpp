// src/pipeline/split_parameter.hpp — (internal) where step 2 bisects a curve piece (paper
// Sec. 5.2, step 2: "split the curve"; the paper splits at the parameter midpoint).
//
// SplitRule::Midpoint (default): t = 1/2 of the piece's own parameter [0, 1].
// SplitRule::Curvature (`mesh --split curvature`): t is the candidate of
//
//     1/2, 3/8, 5/8, 1/4, 3/4        (dyadic: the poles' bit lengths grow by at most 3 per split)
//
// whose two halves' control polygons have the most equal total turning; ties go to the
// candidate listed first (1/2, then the one nearer 1/2, then the smaller). The turning of a
// control polygon is the sum over its interior vertices of a rational proxy of the exterior
// angle theta between consecutive non-zero edges a, b, compared exactly without trigonometry:
//
//     w(a, b) = S           if a . b >= 0      S = sqrt_lower(cross(a,b)^2 / (|a|^2 |b|^2), 12)
//             = 2 - S       otherwise          (a 2^-12-accurate lower bound of sin theta)
//
// w is monotone in theta on [0, pi] (w = sin theta up to 90 degrees, 2 - sin theta after),
// w(0) = 0, and w is within a factor pi/2 of theta, so the sum ranks turning like the total
// exterior angle does. Straight pieces (zero turning) split at 1/2. Any t in (0, 1) keeps
// step 2 correct (the halves are exact restrictions of the curve); the rule only aims at
// fewer bisections where the curvature is concentrated near one end of a piece.
#pragma once

#include "certmesh/bezier/curve.hpp"
#include "certmesh/pipeline/options.hpp"

namespace certmesh::pipeline {

// The control polygon's total turning, in units of the proxy w above.
Rational control_polygon_turning(const BezierCurve& c);

// The split parameter of `c` (its own [0, 1]) under `rule`.
Rational split_parameter(const BezierCurve& c, SplitRule rule);

}  // namespace certmesh::pipeline
