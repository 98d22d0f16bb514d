#!/bin/bash
# CLI checks of `certmesh convert` (exact mesh JSON in; exact JSON, Gmsh MSH, VTU out), above
# all for rational meshes (JSON version 2, per-point weights): the quarter disc of
# test/data/rational/quarter_disc_mesh.json, two rational quadratic triangles whose edges on
# input curve 0 lie exactly on x^2 + y^2 = 1.
#  - convert writes what `mesh` writes (the same writers): JSON back byte for byte, and for a
#    polynomial mesh MSH/VTU identical to `mesh -o`;
#  - bad input (missing file, a curve JSON instead of a mesh, a negative weight, unknown
#    extension, a second output in a missing folder): exit 2 naming it, no output file at all;
#  - meshio (Debian python3-meshio, for /usr/bin/python3) reads the MSH 4.1, MSH 2.2 and
#    Lagrange VTU: node and cell counts, every triangle's nodes are the nearest binary64 of
#    F = X / w at the equispaced points (computed here with Fractions, independently of
#    certmesh), and the nodes of the arc read back with |x^2 + y^2 - 1| <= 4e-16 (exactly
#    1 before rounding); the Bezier VTU's points and RationalWeights are the nearest binary64
#    of the exact poles and weights (xml.etree);
#  - gmsh (the CLI) checks both MSH files without a warning or error.
# Each tool that is absent is skipped with a message. Args: certmesh-binary data-dir
# project-root. Exit non-zero on failure.
set -u
BIN=$1
R=$2/rational
. "$(dirname "$0")/lib/expect.sh"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
Q=$R/quarter_disc_mesh.json

expect 0 "order 2, 2 elements, 9 points, rational (per-point weights)" \
  "$BIN" convert "$Q" -o "$TMP/q.msh" -o "$TMP/q.vtu" -o "$TMP/q.json"
expect 0 "" "$BIN" convert "$Q" --quiet --msh-version 2 --vtk-bezier -o "$TMP/q22.msh" -o "$TMP/qb.vtu"
cmp -s "$Q" "$TMP/q.json" && pass || fail "convert to JSON changed the exact mesh"
sed -n 2p "$TMP/q.msh" | grep -q '^4.1 0 8$' && pass || fail "q.msh is not MSH 4.1"
sed -n 2p "$TMP/q22.msh" | grep -q '^2.2 0 8$' && pass || fail "q22.msh is not MSH 2.2"
grep -q '<PointData RationalWeights="RationalWeights">' "$TMP/qb.vtu" && pass || fail "qb.vtu names no RationalWeights"
# the arc's Lagrange nodes (15/17, 8/17) and (7/25, 24/25), nearest binary64 (shortest decimal)
grep -q '0.8823529411764706 0.47058823529411764 0' "$TMP/q22.msh" && pass || fail "q22.msh lacks the node (15/17, 8/17)"
grep -q '0.28 0.96 0' "$TMP/q.vtu" && pass || fail "q.vtu lacks the node (7/25, 24/25)"
# the weight 9/8 of point 7 and 5/4 of point 2 as written
grep -q '1 1 1.25 2 1 1.5' "$TMP/qb.vtu" && pass || fail "qb.vtu: RationalWeights not the exact weights"
# `-o -`: the exact JSON on stdout, the summary on stderr
out=$("$BIN" convert "$Q" -o - 2>/dev/null)
[ "$out" = "$(cat "$Q")" ] && pass || fail "convert -o - does not print the mesh"

# a polynomial mesh: convert's MSH/VTU are the bytes `certmesh mesh` writes
"$BIN" mesh "$2/domains/disc4.json" --quiet --order 3 -o "$TMP/d.json" -o "$TMP/d.msh" -o "$TMP/d.vtu" \
  >/dev/null 2>&1 || fail "mesh disc4"
"$BIN" mesh "$2/domains/disc4.json" --quiet --order 3 --vtk-bezier -o "$TMP/d_bezier.vtu" >/dev/null 2>&1 ||
  fail "mesh disc4 --vtk-bezier"
expect 0 "" "$BIN" convert "$TMP/d.json" --quiet -o "$TMP/c.msh" -o "$TMP/c.vtu"
expect 0 "" "$BIN" convert "$TMP/d.json" --quiet --vtk-bezier -o "$TMP/c_bezier.vtu"
for f in msh vtu; do cmp -s "$TMP/d.$f" "$TMP/c.$f" && pass || fail "convert .$f differs from mesh .$f"; done
cmp -s "$TMP/d_bezier.vtu" "$TMP/c_bezier.vtu" && pass || fail "convert --vtk-bezier differs from mesh --vtk-bezier"
expect 0 "" "$BIN" convert "$TMP/d.json" --quiet -o "$TMP/c.json"
cmp -s "$TMP/d.json" "$TMP/c.json" && pass || fail "convert to JSON changed mesh's JSON (provenance included)"

# bad input: exit 2 naming it, nothing written (both outputs of one command, or none)
expect 2 "missing.json" "$BIN" convert "$R/missing.json" -o "$TMP/bad1.msh" -o "$TMP/bad1.vtu"
expect 2 "quarter_disc.json:1:1: expected a mesh object, found array" \
  "$BIN" convert "$R/quarter_disc.json" -o "$TMP/bad2.msh" -o "$TMP/bad2.vtu"
expect 2 "quarter_disc_negative_weight.json:13:53: weight of point 7 is -9/8" \
  "$BIN" convert "$R/quarter_disc_negative_weight.json" -o "$TMP/bad3.msh"
expect 2 "output $TMP/bad4.vtk: unknown extension" "$BIN" convert "$Q" -o "$TMP/bad4.vtk"
expect 2 "$TMP/no/such/folder/bad5.vtu" "$BIN" convert "$Q" -o "$TMP/bad5.msh" -o "$TMP/no/such/folder/bad5.vtu"
expect 2 "expected one input mesh file" "$BIN" convert -o "$TMP/bad6.msh"
expect 2 "--msh-version is 2 or 4" "$BIN" convert "$Q" -o "$TMP/bad7.msh" --msh-version 3
if [ -x /usr/bin/python3 ]; then  # one linear triangle as an order-7 net: fine as JSON, too high for MSH/VTU
  /usr/bin/python3 -c '
import json, sys
n = 7
net = [(j, n - i - j) for i in range(n, -1, -1) for j in range(n - i, -1, -1)]
json.dump({"format": "certmesh-mesh", "version": 1, "order": n,
           "points": [[f"{a}/{n}", f"{b}/{n}"] for a, b in net],
           "triangles": [{"nodes": list(range(len(net))), "tag": "free", "region": 0}],
           "curve_edges": [], "params": {}}, open(sys.argv[1], "w"))' "$TMP/order7.json"
  expect 2 "output $TMP/bad8.vtu: VTU triangles go up to order 6" \
    "$BIN" convert "$TMP/order7.json" -o "$TMP/bad8.json" -o "$TMP/bad8.vtu"
  expect 0 "order 7, 1 elements, 36 points" "$BIN" convert "$TMP/order7.json" -o "$TMP/order7_again.json"
fi
left=$(ls "$TMP" | grep '^bad' || true)
[ -z "$left" ] && pass || fail "bad input left output files: $left"
# convert is listed in the usage
"$BIN" --help | grep -q "^  convert " && pass || fail "certmesh --help does not list convert"

if command -v gmsh >/dev/null 2>&1; then
  for f in q.msh q22.msh; do
    if gmsh "$TMP/$f" -check >"$TMP/gmsh.log" 2>&1 && grep -q "Done checking mesh coherence" "$TMP/gmsh.log" &&
       ! grep -qE "^(Warning|Error)" "$TMP/gmsh.log"; then pass; else fail "gmsh -check $f: $(tail -3 "$TMP/gmsh.log")"; fi
  done
else
  echo "skip: gmsh not installed (Debian package gmsh): no gmsh checks"
fi

py=/usr/bin/python3
if [ -x "$py" ] && "$py" -c 'import meshio' 2>/dev/null; then
  if "$py" - "$Q" "$TMP" <<'PY'; then pass; else fail "meshio / exact checks (above)"; fi
import json, sys, warnings
import xml.etree.ElementTree as ET
from fractions import Fraction as F
from math import comb
import meshio
warnings.simplefilter("error")  # a meshio warning is a failure
src, tmp = sys.argv[1], sys.argv[2]
with open(src) as f:
    mesh = json.load(f)
n = mesh["order"]
pts = [(F(x), F(y)) for x, y in mesh["points"]]
wts = [F(w) for w in mesh["weights"]]
net = [(i, j, n - i - j) for i in range(n, -1, -1) for j in range(n - i, -1, -1)]
bad = []
def check(ok, what):
    if not ok: bad.append(what)

def value(tri, a, b, c):
    """F = X / w of element tri at barycentric (a, b, c)/n, exactly."""
    X = Y = W = F(0)
    for q, (i, j, k) in enumerate(net):
        p = tri["nodes"][q]
        B = F(comb(n, i) * comb(n - i, j) * a**i * b**j * c**k, n**n)
        X += B * wts[p] * pts[p][0]; Y += B * wts[p] * pts[p][1]; W += B * wts[p]
    return X / W, Y / W

grid = [(a, b, n - a - b) for a in range(n + 1) for b in range(n + 1 - a)]
tri_nodes = [{value(t, *g) for g in grid} for t in mesh["triangles"]]
exact = set().union(*tri_nodes)
on_circle = {p for p in exact if p[0]**2 + p[1]**2 == 1}
check(len(on_circle) == 2 * n + 1, f"{len(on_circle)} exact nodes on the circle, expected {2 * n + 1}")
rounded = {(float(x), float(y)): (x, y) for x, y in exact}
tri_keys = [frozenset((float(x), float(y)) for x, y in s) for s in tri_nodes]

for name in ["q.msh", "q22.msh", "q.vtu"]:
    m = meshio.read(f"{tmp}/{name}")
    got = [(float(p[0]), float(p[1])) for p in m.points]
    check(len(got) == len(exact) == len(set(got)), f"{name}: {len(got)} nodes, {len(exact)} exact ones")
    check(set(got) == set(rounded), f"{name}: nodes are not the nearest binary64 of the exact F = X / w")
    check(all(float(p[2]) == 0 for p in m.points), f"{name}: z != 0")
    tris = [c for b in m.cells if b.type in ("triangle6", "VTK_LAGRANGE_TRIANGLE") for c in b.data]
    check(len(tris) == len(mesh["triangles"]), f"{name}: {len(tris)} triangles")
    check(sorted(map(sorted, (list(frozenset(got[i] for i in c)) for c in tris))) ==
          sorted(map(sorted, (list(k) for k in tri_keys))), f"{name}: triangles' node sets differ from the exact ones")
    if name.endswith(".msh"):
        lines = [c for b in m.cells if b.type == "line3" for c in b.data]
        check(len(lines) == len(mesh["curve_edges"]), f"{name}: {len(lines)} line elements")
    for x, y in on_circle:
        fx, fy = float(x), float(y)
        check((fx, fy) in set(got), f"{name}: arc node {x}, {y} missing")
        check(abs(fx * fx + fy * fy - 1) <= 4e-16, f"{name}: arc node {fx}, {fy} off the circle")

root = ET.parse(f"{tmp}/qb.vtu").getroot()
arrays = {a.get("Name"): a.text.split() for a in root.iter("DataArray")}
check([float(v) for v in arrays["RationalWeights"]] == [float(w) for w in wts], "qb.vtu: RationalWeights")
xyz = [float(v) for v in arrays["Points"]]
check(xyz[0::3] == [float(p[0]) for p in pts] and xyz[1::3] == [float(p[1]) for p in pts], "qb.vtu: Points are not the poles")
check(set(arrays["types"]) == {"76"}, "qb.vtu: cell types")
for b in bad: print("FAIL:", b)
sys.exit(1 if bad else 0)
PY
else
  echo "skip: meshio not available for /usr/bin/python3 (Debian python3-meshio): no meshio checks"
fi

echo "rational_convert: $passes passed, $failures failed"
[ "$failures" = 0 ]
