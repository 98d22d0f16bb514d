#!/usr/bin/env bash
# `certmesh mesh` end to end: outputs, determinism, exit codes, no partial files.
set -u
bin=$1; data=$2; root=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# the README example: a notched disc with a hole
"$bin" mesh "$data/domains/notched_disc.json" -o "$tmp/a.json" -o "$tmp/a.msh" --stats "$tmp/s.json" --quiet \
  || fail "mesh notched_disc exited $?"
[ -s "$tmp/a.json" ] && [ -s "$tmp/a.msh" ] && [ -s "$tmp/s.json" ] || fail "missing outputs"
grep -q '"format": "certmesh-mesh"' "$tmp/a.json" || fail "not a certmesh mesh"
grep -q '"elements"' "$tmp/s.json" || fail "stats without elements"

# VTK and MSH 2.2 writers picked by extension
"$bin" mesh "$data/domains/notched_disc.json" -o "$tmp/checked.json" --check --quiet || fail "mesh --check: the oracle disagrees with the mesher"
"$bin" mesh "$data/domains/disc4.json" -o "$tmp/d.vtu" -o "$tmp/d22.msh" --msh-version 2 --quiet || fail "vtu/msh2"
grep -q 'NumberOfCells=' "$tmp/d.vtu" || fail "vtu has no cells"
cell_types() { grep -A1 'Name="types"' "$1" | tail -1 | tr ' ' '\n' | grep -v '^$' | sort -u | tr '\n' ' '; }
[ "$(cell_types "$tmp/d.vtu")" = "69 " ] || fail "default vtu cells are not Lagrange triangles (69): $(cell_types "$tmp/d.vtu")"
"$bin" mesh "$data/domains/disc4.json" -o "$tmp/db.vtu" --vtk-bezier --quiet || fail "vtu --vtk-bezier"
[ "$(cell_types "$tmp/db.vtu")" = "76 " ] || fail "--vtk-bezier cells are not Bezier triangles (76)"
sed -n 2p "$tmp/d22.msh" | grep -q '^2.2 ' || fail "not MSH 2.2"

# byte-identical across runs, also to stdout
"$bin" mesh "$data/domains/notched_disc.json" -o - --quiet > "$tmp/b.json" || fail "mesh to stdout"
cmp -s "$tmp/a.json" "$tmp/b.json" || fail "output differs between runs"

# summary printed without --quiet
"$bin" mesh "$data/domains/disc4.json" -o "$tmp/d.json" > "$tmp/summary.txt" 2>/dev/null || fail "disc4"
grep -q "certified: min scaled Jacobian" "$tmp/summary.txt" || fail "no summary"

# coarsening is the default; --no-coarsen keeps every Steiner point (more elements); both
# verify, and the two switches together are a usage error (exit 2, no output)
ex1="$data/bezier-guarding/example1.json"
"$bin" mesh "$ex1" -o "$tmp/c1.json" --quiet || fail "example1"
"$bin" mesh "$ex1" -o "$tmp/c0.json" --no-coarsen --quiet || fail "example1 --no-coarsen"
n1=$(grep -o '"sharp_corner"' "$tmp/c1.json" | wc -l); n0=$(grep -o '"sharp_corner"' "$tmp/c0.json" | wc -l)
[ "$n1" -lt "$n0" ] || fail "coarsening did not reduce example1: $n1 elements against $n0"
for f in c1 c0; do "$bin" verify "$tmp/$f.json" --curves "$ex1" --mu 5 --rho 0.5 > /dev/null || fail "verify $f"; done
"$bin" mesh "$ex1" -o "$tmp/cc.json" --coarsen --no-coarsen 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 2 ] && grep -q "exclude each other" "$tmp/err.txt" && [ ! -e "$tmp/cc.json" ] || fail "--coarsen --no-coarsen: exit $rc"

# bad input: exit 2, message names the problem, no output file
echo '[{"type": "BezierCurve", "degree": 2, "poles": [[0,0],[1,1]]}]' > "$tmp/bad.json"
"$bin" mesh "$tmp/bad.json" -o "$tmp/out.json" 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 2 ] || fail "bad degree: exit $rc, expected 2"
grep -qi "degree" "$tmp/err.txt" || fail "bad degree: message does not name the degree"
[ ! -e "$tmp/out.json" ] || fail "partial output written for bad input"

# crossing curves are reported, not meshed (straight ones are split: test/cli/split.sh)
cat > "$tmp/cross.json" <<'J'
[{"type": "BezierCurve", "degree": 2, "poles": [[0,0],[1,0.5],[2,2]], "curve_id": 10},
 {"type": "BezierCurve", "degree": 2, "poles": [[0,2],[1,1.5],[2,0]], "curve_id": 11}]
J
"$bin" mesh "$tmp/cross.json" -o "$tmp/out.json" 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 2 ] || fail "crossing: exit $rc"
grep -q "curve_id 10" "$tmp/err.txt" && grep -q "curve_id 11" "$tmp/err.txt" || fail "crossing: curves not named"
[ ! -e "$tmp/out.json" ] || fail "partial output written for crossing curves"

# a zero angle at a joint: meshed outside the domain, refused inside it
"$bin" mesh "$data/domains/cusp_outside.json" -o "$tmp/cusp.json" > "$tmp/cusp.txt" 2>&1 || fail "cusp outside: exit $?"
grep -q "zero angles outside 1" "$tmp/cusp.txt" || fail "cusp outside: summary does not count the zero angle"
"$bin" verify "$tmp/cusp.json" --curves "$data/domains/cusp_outside.json" > /dev/null || fail "cusp outside: verify failed"
"$bin" mesh "$data/domains/cusp_inside.json" -o "$tmp/cusp_in.json" 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 2 ] || fail "cusp inside: exit $rc"
grep -q "zero angle at the joint (0, 0) inside the domain" "$tmp/err.txt" || fail "cusp inside: message: $(cat "$tmp/err.txt")"
[ ! -e "$tmp/cusp_in.json" ] || fail "partial output written for a zero angle inside"

# mu below mu_phi: refused (termination guard)
"$bin" mesh "$data/domains/disc4.json" -o "$tmp/out.json" --mu 3.4 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 2 ] || fail "mu 3.4: exit $rc"
grep -q "mu_phi" "$tmp/err.txt" || fail "mu 3.4: message"

# a limit: exit 3
"$bin" mesh "$data/domains/disc4.json" -o "$tmp/out.json" --max-elements 3 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 3 ] || fail "limit: exit $rc"
[ ! -e "$tmp/out.json" ] || fail "partial output written at a limit"

# usage errors
"$bin" mesh 2>/dev/null; [ $? -eq 2 ] || fail "no args should exit 2"
"$bin" mesh "$data/domains/disc4.json" -o x.txt 2>/dev/null; [ $? -eq 2 ] || fail "unknown extension should exit 2"
echo "mesh CLI ok"

# a reached limit: exit 3, no output, a failure dump beside it that re-runs to the same mesh
# as the original input
"$bin" mesh "$data/domains/corner1.json" -o "$tmp/lim.json" --max-bisections 20 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 3 ] || fail "limit: exit $rc, want 3"
[ ! -e "$tmp/lim.json" ] || fail "limit: output written"
grep -q "failure dump" "$tmp/err.txt" || fail "limit: no failure dump named"
grep -q "<svg" "$tmp/lim.failure.svg" || fail "limit: no failure picture"
grep -q "steps 1-2" "$tmp/lim.failure.svg" || fail "limit: the picture does not say the step"
"$bin" mesh "$tmp/lim.failure.json" -o "$tmp/rerun.json" --quiet || fail "limit: the dump does not re-run"
"$bin" mesh "$data/domains/corner1.json" -o "$tmp/orig.json" --quiet
# the meshes agree except for the provenance (input name and hash)
grep -v '"input' "$tmp/rerun.json" > "$tmp/a.txt"; grep -v '"input' "$tmp/orig.json" > "$tmp/b.txt"
cmp -s "$tmp/a.txt" "$tmp/b.txt" || fail "limit: the re-run dump does not give the same mesh"

# inclusions: --all-faces meshes the inner loops as regions; a hole point on a curve is refused
"$bin" mesh "$data/domains/notched_disc.json" -o "$tmp/incl.json" --all-faces --quiet || fail "--all-faces: exit $?"
"$bin" verify "$tmp/incl.json" --curves "$data/domains/notched_disc.json" > /dev/null || fail "--all-faces: verify failed"
"$bin" mesh "$data/domains/disc4.json" -o "$tmp/h.json" --hole 1,0 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 2 ] && grep -q "hole point (1, 0) lies on curve" "$tmp/err.txt" || fail "--hole on a curve: exit $rc, $(cat "$tmp/err.txt")"
