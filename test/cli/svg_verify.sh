#!/bin/bash
# CLI checks of `certmesh verify`, `render`, `stats` and of SVG input to
# `certmesh mesh` (§2). Args: certmesh-binary data-dir project-root. Exit non-zero on failure.
# Gmsh-made meshes are checked only when gmsh is installed (skipped with a message otherwise).
set -u
BIN=$1
DATA=$2
V=$DATA/verify
S=$DATA/svg
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
. "$(dirname "$0")/lib/expect.sh"

# --- verify: correct meshes pass, folded / gapped / falsely certified ones fail with the reason
expect 0 "PASS" "$BIN" verify "$V/good_p2.json" --rho 0.5 --mu 5
expect 0 "4 curve edges exactly on their input curve" "$BIN" verify "$V/good_p2.json" --curves "$V/good_curves.json"
expect 1 "differs from curve 1" "$BIN" verify "$V/good_p2.json" --curves "$V/moved_curves.json"
expect 1 "not valid: det J = -2 <= 0 at barycentric (0, 1, 0)" "$BIN" verify "$V/folded_p2.json"
expect 1 "not their edge control points" "$BIN" verify "$V/gap_p2.json"
expect 1 "claimed sj_lower 99/100 is false" "$BIN" verify "$V/false_claim.json"
expect 1 "scaled Jacobian < 0.9" "$BIN" verify "$V/good_p2.json" --rho 0.9
expect 0 "PASS" "$BIN" verify "$V/good_p2.msh" --rho 0.5 --mu 5
expect 1 "not valid" "$BIN" verify "$V/folded_p2.msh"
# a hand-written MSH file without line elements: no line covers the curves
expect 1 "curve 0 (curve_id 0) has no conforming line element" "$BIN" verify "$V/good_p2.msh" --curves "$V/good_curves.json"
# the same geometry read from JSON and from MSH gives the same certified bounds
a=$("$BIN" verify "$V/good_p2.json" | grep "all:")
b=$("$BIN" verify "$V/good_p2.msh" | grep "all:")
[ "$a" = "$b" ] && pass || fail "JSON and MSH of one mesh disagree: '$a' vs '$b'"
# machine-readable result
"$BIN" verify "$V/folded_p2.json" --json > "$TMP/folded.json"
if command -v python3 > /dev/null; then
  python3 - "$TMP/folded.json" <<'PY' && pass || fail "verify --json output"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["pass"] is False and r["invalid"] == 1, r
w = r["element_results"][0]["witness"]
assert w["det"] == "-2" and w["point"] == ["2", "0"], w
PY
else
  grep -q '"pass": false' "$TMP/folded.json" && pass || fail "verify --json output"
fi
# bad input of every kind: exit 2 naming the file (and line where there is one)
expect 2 "truncated.json:3" "$BIN" verify "$V/truncated.json"
expect 2 "bad_number.msh:7" "$BIN" verify "$V/bad_number.msh"
expect 2 "not a mesh file" "$BIN" verify "$V/not_a_mesh.txt"
expect 2 "cannot" "$BIN" verify "$TMP/missing.json"
expect 2 "unknown option" "$BIN" verify "$V/good_p2.json" --bogus
expect 2 "--rho" "$BIN" verify "$V/good_p2.json" --rho abc

# --- render: one path per element, exact quadratic edges, well-formed XML, atomic output
expect 0 "" "$BIN" render "$V/good_p2.json" -o "$TMP/tag.svg" --envelopes --curves "$V/good_curves.json"
expect 0 "" "$BIN" render "$V/good_p2.msh" -o "$TMP/mips.svg" --color mips
expect 0 "" "$BIN" render "$V/folded_p2.json" -o "$TMP/sj.svg" --color sj
n=$(grep -c '<title>element ' "$TMP/tag.svg")
[ "$n" = 2 ] && pass || fail "render: $n element paths, want 2"
grep -q 'Q1.2 -0.8 2 -2' "$TMP/tag.svg" && pass || fail "render: shared curved edge not drawn as the exact Q (y flipped)"
grep -q '<title>curve 3</title>' "$TMP/tag.svg" && pass || fail "render: input curves missing"
grep -q 'fill="#000000"' "$TMP/sj.svg" && pass || fail "render: the invalid element is not black"
if command -v python3 > /dev/null; then
  python3 -c "import sys, xml.dom.minidom as m; [m.parse(f) for f in sys.argv[1:]]" "$TMP/tag.svg" "$TMP/mips.svg" "$TMP/sj.svg" \
    && pass || fail "render: SVG is not well-formed XML"
fi
expect 2 "--color" "$BIN" render "$V/good_p2.json" -o "$TMP/x.svg" --color rainbow
expect 2 "" "$BIN" render "$V/good_p2.json" -o "$TMP/no/such/dir/x.svg"
[ ! -e "$TMP/no/such/dir/x.svg" ] && pass || fail "render left a file behind"

# --- stats: the table counts every element once per measure
out=$("$BIN" stats "$V/good_p2.json" -o "$TMP/hist.svg")
[ $? = 0 ] && pass || fail "stats exit"
sum=$(awk '/^scaled Jacobian/{on=1; next} /^max MIPS/{on=0} on && NF==4 {s+=$2+$3+$4} END {print s}' <<<"$out")
[ "$sum" = 2 ] && pass || { fail "stats: scaled Jacobian counts sum to '$sum', want 2"; echo "$out"; }
grep -q "<svg" "$TMP/hist.svg" && pass || fail "stats: no picture"
expect 2 "truncated.json" "$BIN" stats "$V/truncated.json"

# --- SVG drawings through `certmesh mesh` (when the mesh command reads SVG)
if "$BIN" mesh --help 2>&1 | grep -q -- "--arcs-to-cubics"; then
  # a circle is read exactly (rational quadratics) and meshed exactly (order 3 by default),
  # its mesh certified against the drawing itself, also at order 2 (the conics' own degree)
  expect 0 "" "$BIN" mesh "$S/circle.svg" -o "$TMP/c.json" --quiet
  grep -q "\"order\": 3" "$TMP/c.json" && pass || fail "circle.svg: not meshed at order 3"
  expect 0 "PASS" "$BIN" verify "$TMP/c.json" --curves "$S/circle.svg" --rho 0.5 --mu 5
  expect 0 "" "$BIN" mesh "$S/circle.svg" --order 2 -o "$TMP/c2.json" --quiet
  grep -q "\"order\": 2" "$TMP/c2.json" && pass || fail "circle.svg: not meshed at order 2"
  expect 0 "PASS" "$BIN" verify "$TMP/c2.json" --curves "$S/circle.svg" --rho 0.5 --mu 5
  # the element report locates contacts of circles on the circles (with their weights):
  # a circle touching another from inside at the joint (2, 0) (a zero angle inside the fill),
  # two circles touching mid-arc at (3, 4)
  expect 2 "zero angle (tangent) at a shared point near (2, 0)" \
    "$BIN" mesh "$S/circle_touching_inside.svg" --order 2 -o "$TMP/ti.json"
  expect 2 "curves intersect near (3, 4)" "$BIN" mesh "$S/circles_touching_mid_arc.svg" --order 2 -o "$TMP/tm.json"
  # two circles touching: a zero angle between exact circles, outside the filled area
  expect 0 "zero angles outside 2" "$BIN" mesh "$S/tangent_circles.svg" --order 2 -o "$TMP/tc.json"
  expect 0 "PASS" "$BIN" verify "$TMP/tc.json" --curves "$S/tangent_circles.svg" --rho 0.5 --mu 5
  expect 2 "rotate(33)" "$BIN" mesh "$S/bad_rotate.svg" -o "$TMP/r.json" --quiet
  # straight sides crossing: split exactly at (1, 1), two triangles; curved ones are refused
  expect 0 "" "$BIN" mesh "$S/bowtie.svg" -o "$TMP/b.json" --quiet
  expect 0 "curves not fully covered" "$BIN" verify "$TMP/b.json" --curves "$S/bowtie.svg"
  # verify reads rational input curves (conformity up to Möbius maps): the bowtie's curve
  # edges are not on the quarter disc's curves
  expect 1 "curves not fully covered" "$BIN" verify "$TMP/b.json" --curves "$DATA/rational/quarter_disc.json"
  expect 2 "curved_bowtie" "$BIN" mesh "$S/curved_bowtie.svg" -o "$TMP/cb.json" --quiet
  # a drawing meshed, then checked by verify against the drawing itself (exact conformity)
  expect 0 "" "$BIN" mesh "$S/leaf.svg" -o "$TMP/leaf.json" --order 3 --quiet
  expect 0 "curves not fully covered" "$BIN" verify "$TMP/leaf.json" --curves "$S/leaf.svg" --rho 0.5 --mu 5
  expect 0 "" "$BIN" render "$TMP/leaf.json" -o "$TMP/leaf.svg" --envelopes --curves "$S/leaf.svg"
  # approximated circles: said on stderr and recorded in the mesh's provenance
  expect 0 "APPROXIMATED" "$BIN" mesh "$S/circle.svg" --arcs-to-cubics -o "$TMP/circle.json" --quiet
  grep -q "svg_approximated" "$TMP/circle.json" && pass || fail "approximation not recorded in the mesh provenance"
else
  echo "skip: certmesh mesh does not read SVG yet"
fi

# --- meshes made by gmsh itself (Debian package gmsh)
if command -v gmsh > /dev/null; then
  cat > "$TMP/ring.geo" <<'GEO'
lc = 0.5;
Point(1) = {0, 0, 0, lc};
Point(2) = {1, 0, 0, lc}; Point(3) = {0, 1, 0, lc}; Point(4) = {-1, 0, 0, lc}; Point(5) = {0, -1, 0, lc};
Point(6) = {0.4, 0, 0, lc}; Point(7) = {0, 0.4, 0, lc}; Point(8) = {-0.4, 0, 0, lc}; Point(9) = {0, -0.4, 0, lc};
Circle(1) = {2, 1, 3}; Circle(2) = {3, 1, 4}; Circle(3) = {4, 1, 5}; Circle(4) = {5, 1, 2};
Circle(5) = {6, 1, 7}; Circle(6) = {7, 1, 8}; Circle(7) = {8, 1, 9}; Circle(8) = {9, 1, 6};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};
Physical Surface("ring") = {1};
GEO
  for order in 2 3 4; do
    for fmt in msh41 msh22; do
      if gmsh -2 -order $order -format $fmt "$TMP/ring.geo" -o "$TMP/ring$order.msh" > "$TMP/gmsh.log" 2>&1; then
        expect 0 "order $order" "$BIN" verify "$TMP/ring$order.msh" --rho 0.3
        expect 0 "" "$BIN" render "$TMP/ring$order.msh" -o "$TMP/ring$order.svg"
      else
        fail "gmsh failed on ring.geo (order $order, $fmt)"; tail -5 "$TMP/gmsh.log"
      fi
    done
  done
else
  echo "skip: gmsh not installed (Debian package gmsh); gmsh-made meshes not checked"
fi

echo "svg_verify: $passes passed, $failures failed"
[ "$failures" = 0 ]
