#!/bin/bash
# CLI checks of `certmesh mesh` on domains bounded by rational curves (exact circles, README
# "Rational curves"): each domain of test/data/rational/ meshed at mu 5, rho 0.5, orders 2,
# 3 and 4, and every output certified by `verify --curves` against the input (exact
# conformity up to Möbius maps); --refine of a rational mesh; order 2 refused by name where
# the joints cannot share weights; zero angles at rational curves outside the domain;
# threads 1 and 4 byte-identical.
# Args: certmesh-binary data-dir project-root. Exit non-zero on failure.
set -u
BIN=$1
R=$2/rational
. "$(dirname "$0")/lib/expect.sh"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

for domain in quarter_disc unit_disc annulus plate_3_holes rounded_rectangle; do
  for order in 2 3 4; do
    out="$TMP/$domain-$order.json"
    expect 0 "certified: min scaled Jacobian >= 0.5" "$BIN" mesh "$R/$domain.json" --order "$order" --mu 5 --rho 0.5 -o "$out"
    grep -q '"weights"' "$out" && pass || fail "$domain order $order: no per-point weights in the mesh"
    expect 0 "0 curves not fully covered" "$BIN" verify "$out" --curves "$R/$domain.json" --rho 0.5 --mu 5
    expect 0 "PASS" "$BIN" verify "$out" --curves "$R/$domain.json" --rho 0.5 --mu 5
  done
done

# zero angles at rational curves: two discs touching at (1, 0), and a disc standing on a
# square at (0, 0) (a circle tangent to a segment), meshed with the cusps outside the
# domain at orders 2-4; a hole touching its disc from inside puts the zero angle inside
# the domain: refused by name
for domain in tangent_discs disc_on_square; do
  for order in 2 3 4; do
    expect 0 "zero angles outside 2" "$BIN" mesh "$R/$domain.json" --order "$order" -o "$TMP/$domain-$order.json"
    expect 0 "PASS" "$BIN" verify "$TMP/$domain-$order.json" --curves "$R/$domain.json" --rho 0.5 --mu 5
  done
done
# an island disc touching its hole from inside (radii 1 : 2, zero angle outside): bisected
# alike, the island's chord end was the midpoint of the hole's chord, a T-junction step 2e
# did not see (no margin at a cusp) and step 3 refused as a bug (exit 4); the same with
# cubic arcs (test/data/regressions)
for input in "$R/island_in_tangent_hole.json" "$2/regressions/island_in_tangent_hole_cubic.json"; do
  expect 0 "zero angles outside 2" "$BIN" mesh "$input" --rho 0.8 -o "$TMP/island.json"
  expect 0 "PASS" "$BIN" verify "$TMP/island.json" --curves "$input" --rho 0.8
done
expect 0 "" "$BIN" mesh "$R/island_in_tangent_hole.json" --order 2 --rho 0.8 --quiet -o "$TMP/island2.json"
expect 0 "PASS" "$BIN" verify "$TMP/island2.json" --curves "$R/island_in_tangent_hole.json" --rho 0.8
expect 2 "form a zero angle at the joint (2, 0) inside the domain" \
  "$BIN" mesh "$R/inner_tangent_hole.json" --order 2 -o "$TMP/it.json"
[ ! -e "$TMP/it.json" ] && pass || fail "a refused zero angle left $TMP/it.json"

# --hole in a face that shares its joints with another face of the same component (a lens
# cut from a disc by a second arc): the hole's face is found without rays from the shared
# joints (exit 4 before). Inside a larger disc the lens becomes a hole (its 2 sides and the
# outer circle's 4 outer sides are outside); alone, the lens's outer arc would border no
# domain: exit 2 naming it
expect 0 "curve sides outside the domain (no envelope) 6;" \
  "$BIN" mesh "$R/lens_hole_in_disc.json" --order 2 --hole 0.6,0.6 -o "$TMP/lh.json"
expect 0 "PASS" "$BIN" verify "$TMP/lh.json" --curves "$R/lens_hole_in_disc.json" --rho 0.5 --mu 5
expect 2 "curve 0 (curve_id 0) lies outside the domain (in a hole)" \
  "$BIN" mesh "$R/lens_hole.json" --order 2 --hole 0.6,0.6 -o "$TMP/lh2.json"

# a circle cut into 62 arcs at rational points, at order 2: the joint weights grow long
# (points of over 1,000 bits), but the claims are written as short bounds (at most 1024
# bits, exact/bits.hpp), so verify reads the file at its default --max-bits; a lower
# --max-bits is a limit (exit 3) that names the option
expect 0 "" "$BIN" mesh "$R/circle_62_arcs.json" --order 2 --quiet -o "$TMP/c62.json"
python3 - "$TMP/c62.json" <<'PY' && pass || fail "circle_62_arcs: a claim longer than 1024 bits"
import json, sys
from fractions import Fraction
m = json.load(open(sys.argv[1]))
bits = lambda v: max(Fraction(v).numerator.bit_length(), Fraction(v).denominator.bit_length())
longest = max(bits(t[k]) for t in m["triangles"] for k in ("sj_lower", "mips_upper", "angle_lower") if t.get(k))
points = max(bits(c) for p in m["points"] for c in p)
sys.exit(0 if longest <= 1024 < points else 1)
PY
expect 0 "PASS" "$BIN" verify "$TMP/c62.json" --curves "$R/circle_62_arcs.json" --rho 0.5 --mu 5
expect 3 "(--max-bits)" "$BIN" verify "$TMP/c62.json" --max-bits 512
expect 3 "(--max-bits)" "$BIN" render "$TMP/c62.json" -o "$TMP/c62.svg" --max-bits 512
expect 0 "" "$BIN" render "$TMP/c62.json" -o "$TMP/c62.svg" --curves "$R/circle_62_arcs.json"

# order = degree: two arcs of different circles whose end-weight ratios multiply to no
# square cannot share joint weights (exit 2, nothing written); order 3 meshes them
expect 2 "cannot share one weight at the joint (0, 1) at order 2" \
  "$BIN" mesh "$R/crescent.json" --order 2 -o "$TMP/o2.json"
[ ! -e "$TMP/o2.json" ] && pass || fail "a refused order left $TMP/o2.json"
expect 0 "" "$BIN" mesh "$R/crescent.json" --order 3 --quiet -o "$TMP/c3.json"
expect 0 "PASS" "$BIN" verify "$TMP/c3.json" --curves "$R/crescent.json" --rho 0.5 --mu 5
# a rational cubic at order 3 (its own degree): joint weights near 1 as for the conics
expect 0 "certified: min scaled Jacobian >= 0.5" "$BIN" mesh "$R/quarter_disc_cubic.json" --order 3 -o "$TMP/qc3.json"
expect 0 "PASS" "$BIN" verify "$TMP/qc3.json" --curves "$R/quarter_disc_cubic.json" --rho 0.5 --mu 5
# a circle of 4 conics written as rational cubics, at order 3: each is the elevation of a
# quadratic, so it takes any end weights (a linear weight factor) and 16, no cube, does not
# matter
expect 0 "certified: min scaled Jacobian >= 0.5" "$BIN" mesh "$R/unit_disc_cubic_arcs.json" --order 3 -o "$TMP/dc3.json"
expect 0 "PASS" "$BIN" verify "$TMP/dc3.json" --curves "$R/unit_disc_cubic_arcs.json" --rho 0.5 --mu 5
# order 2 at a tight mu: the point weights are smooth along the circle and the apexes blend
# the end weights, so small pieces tend to affine warps and bisection converges (a stall
# before: weights jumping by 2^-8 from point to point kept every warp projective)
expect 0 "certified: min scaled Jacobian >= 0.8" "$BIN" mesh "$R/quarter_disc.json" --order 2 --mu 3.5 --rho 0.8 -o "$TMP/q35.json"
expect 0 "PASS" "$BIN" verify "$TMP/q35.json" --curves "$R/quarter_disc.json" --rho 0.8 --mu 3.5
# a joint with a virtual bisector whose arc end has weight != 1 above the curves' degree:
# the bisector stays a polynomial segment of the order (it was made rational, one degree up)
expect 0 "" "$BIN" mesh "$R/wide_corner_arc.json" --order 4 --tan-phi 13/20 --mu 10 --quiet -o "$TMP/vb4.json"
expect 0 "PASS" "$BIN" verify "$TMP/vb4.json" --curves "$R/wide_corner_arc.json"
# order 2 --refine: the projective free elements split too, all still certified and exact
expect 0 "--refine 1: " "$BIN" mesh "$R/plate_3_holes.json" --order 2 --refine 1 -o "$TMP/p2.json" -o "$TMP/p2.msh"
expect 0 "PASS" "$BIN" verify "$TMP/p2.json" --curves "$R/plate_3_holes.json" --rho 0.5 --mu 5
# the default order counts the rational degree one up
expect 0 "order 3" "$BIN" mesh "$R/quarter_disc.json" -o "$TMP/default.json"
# --refine splits the homogeneous nets: 4^K times the elements, still exactly on the circles
expect 0 "certified: min scaled Jacobian >= 0.5" "$BIN" mesh "$R/annulus.json" --mu 5 --rho 0.5 -o "$TMP/a0.json"
expect 0 "--refine 2: " "$BIN" mesh "$R/annulus.json" --mu 5 --rho 0.5 --refine 2 -o "$TMP/a2.json" -o "$TMP/a2.msh"
count() { python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['triangles']))" "$1"; }
[ "$(count "$TMP/a2.json")" = "$(( 16 * $(count "$TMP/a0.json") ))" ] && pass || fail "annulus --refine 2: not 16 times the elements"
expect 0 "PASS" "$BIN" verify "$TMP/a2.json" --curves "$R/annulus.json" --rho 0.5 --mu 5
expect 0 "0 curves not fully covered" "$BIN" verify "$TMP/a2.json" --curves "$R/annulus.json"
# refusals that still apply
expect 2 "crossings of rational curves are not split yet" "$BIN" mesh "$R/crossing_arcs.json" -o "$TMP/x.json"
[ ! -e "$TMP/x.json" ] && pass || fail "a refused input left an output file"

# the output does not depend on the thread count
expect 0 "" "$BIN" mesh "$R/unit_disc.json" --threads 1 -o "$TMP/t1.json" --quiet
expect 0 "" "$BIN" mesh "$R/unit_disc.json" --threads 4 -o "$TMP/t4.json" --quiet
cmp -s "$TMP/t1.json" "$TMP/t4.json" && pass || fail "unit disc: --threads 1 and 4 differ"
expect 0 "" "$BIN" mesh "$R/plate_3_holes.json" --order 2 --threads 1 -o "$TMP/p1.json" --quiet
expect 0 "" "$BIN" mesh "$R/plate_3_holes.json" --order 2 --threads 4 -o "$TMP/p4.json" --quiet
cmp -s "$TMP/p1.json" "$TMP/p4.json" && pass || fail "plate, order 2: --threads 1 and 4 differ"

echo "rational_mesh: $passes passed, $failures failed"
[ "$failures" = 0 ]
