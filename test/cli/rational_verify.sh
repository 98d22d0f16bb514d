#!/bin/bash
# CLI checks of `certmesh verify` on rational elements (exact mesh JSON version 2, per-point
# weights): a quarter disc of two rational quadratic triangles whose curved edges lie on
# x^2 + y^2 = 1 (poles (1,0),(1,1/2),(3/5,4/5) weights 1,1,5/4 and (3/5,4/5),(1/3,1),(0,1)
# weights 5/4,3/2,2: w1^2 / (w0 w2) = cos^2 of half the arc angle). Args: certmesh-binary
# data-dir project-root. Exit non-zero on failure.
set -u
BIN=$1
R=$2/rational
. "$(dirname "$0")/lib/expect.sh"

# the file's own claims (sj_lower 1/3, mips_upper 13/5, angle_lower 4/3) re-proved
expect 0 "6 verified, 0 refuted, 0 undecided" "$BIN" verify "$R/quarter_disc_mesh.json"
expect 0 "PASS" "$BIN" verify "$R/quarter_disc_mesh.json" --rho 1/3 --mu 13/5
# element 1's scaled Jacobian is exactly 10/27 (its D / w^3 enclosure is tight)
expect 1 "scaled Jacobian < 0.4" "$BIN" verify "$R/quarter_disc_mesh.json" --rho 2/5
expect 1 "claimed sj_lower 1/2 is false" "$BIN" verify "$R/quarter_disc_false_claim.json"
# the arc's middle pole pulled across the chord with weight 50: det J < 0 between the corners
expect 1 "element 0: not valid: det J = -66912/68417929 <= 0 at barycentric (0, 1/2, 1/2)" \
  "$BIN" verify "$R/quarter_disc_folded.json"
# the shared straight edge's middle pole stored twice with different weights
expect 1 "share their edge control points but not their weights" "$BIN" verify "$R/quarter_disc_weight_gap.json"
# bad weights: input errors (exit 2) naming file, line and point
expect 2 "quarter_disc_negative_weight.json:13:53: weight of point 7 is -9/8" \
  "$BIN" verify "$R/quarter_disc_negative_weight.json"
expect 2 "quarter_disc_weight_count.json:13:13: \"weights\": expected one per point (9), found 8" \
  "$BIN" verify "$R/quarter_disc_weight_count.json"
expect 2 "\"weights\" in a version 1 mesh file" "$BIN" verify "$R/quarter_disc_weights_v1.json"
# conformity to rational input curves: every curve_edge is its input curve piece up to a
# Möbius reparametrisation (bezier/rational_curve.hpp same_rational_curve). The straight side
# of quarter_disc_mesh.json from (0,1) (weight 2) to (0,0) has its middle pole at (0,1/2):
# the same segment, but not a reparametrised line, so not conforming; with the projective
# line's middle pole (0,2/3) (quarter_disc_projective_sides.json) every edge conforms.
expect 1 "3 curve edges exactly on their input curve, 1 not" \
  "$BIN" verify "$R/quarter_disc_mesh.json" --curves "$R/quarter_disc.json"
expect 0 "4 curve edges exactly on their input curve, 0 not; 0 curves not fully covered" \
  "$BIN" verify "$R/quarter_disc_projective_sides.json" --curves "$R/quarter_disc.json" --rho 1/6 --mu 3
# --repair-handles looks at the poles alone: rational input curves refused with it
expect 2 "is a rational Bézier curve" \
  "$BIN" verify "$R/quarter_disc_projective_sides.json" --curves "$R/quarter_disc.json" --repair-handles
# the JSON report has no polynomial area for rational elements
expect 0 '"area": null' "$BIN" verify "$R/quarter_disc_mesh.json" --json
# render draws rational edges and input curves as cubics through their exact eighth points
# with their exact tangents: every drawn point of the arc lies on the unit circle to 1e-4
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
expect 0 "" "$BIN" render "$R/quarter_disc_mesh.json" -o "$TMP/q.svg" --curves "$R/quarter_disc.json"
python3 - "$TMP/q.svg" "$R/quarter_disc_mesh.json" <<'PY' && pass || fail "render: the drawn arc leaves the circle"
import json, re, sys
svg = open(sys.argv[1]).read()
elements = len(json.load(open(sys.argv[2]))["triangles"])
assert svg.count("<title>element ") == elements
curves = re.findall(r'<path d="([^"]*)"><title>curve', svg)
cubics = 0
for d in curves:
    nums = [float(v) for v in re.findall(r"-?[0-9.]+(?:e-?[0-9]+)?", d)]
    if "C" not in d:
        continue
    pts = [(nums[i], nums[i + 1]) for i in range(0, len(nums), 2)]
    for k in range(1, len(pts) - 1, 3):
        p0, p1, p2, p3 = pts[k - 1], pts[k], pts[k + 1], pts[k + 2]
        for t in (0.25, 0.5, 0.75):
            b = [(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3]
            x = sum(c * q[0] for c, q in zip(b, (p0, p1, p2, p3)))
            y = sum(c * q[1] for c, q in zip(b, (p0, p1, p2, p3)))
            assert abs((x * x + y * y) ** 0.5 - 1) < 1e-4, (x, y)
        cubics += 1
assert cubics == 8, cubics
PY
# MSH line elements are compared with polynomial curves' points: rational curves refused there
expect 0 "" "$BIN" convert "$R/quarter_disc_projective_sides.json" -o "$TMP/q.msh"
expect 2 "is a rational Bézier curve" "$BIN" verify "$TMP/q.msh" --curves "$R/quarter_disc.json"

echo "rational_verify: $passes passed, $failures failed"
[ "$failures" = 0 ]
