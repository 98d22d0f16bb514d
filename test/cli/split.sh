#!/usr/bin/env bash
# test/cli/split.sh — `certmesh mesh` splits crossing straight segments and still
# refuses curved crossings. Args: certmesh-binary data-dir project-root.
set -u
bin=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "split.sh: FAIL: $*" >&2; exit 1; }

# a square with both diagonals (crossing at the centre) and a segment ending on a
# side (T-junction) that crosses a diagonal at a non-dyadic point
cat > "$tmp/cross.json" <<'J'
[{"type": "Line", "start": [0,0], "end": [3,0], "curve_id": 1},
 {"type": "Line", "start": [3,0], "end": [3,3], "curve_id": 2},
 {"type": "Line", "start": [3,3], "end": [0,3], "curve_id": 3},
 {"type": "Line", "start": [0,3], "end": [0,0], "curve_id": 4},
 {"type": "Line", "start": [0,0], "end": [3,3], "curve_id": 5},
 {"type": "Line", "start": [3,0], "end": [0,3], "curve_id": 6},
 {"type": "Line", "start": [0,"1/3"], "end": ["1/2","1/3"], "curve_id": 7}]
J
"$bin" mesh "$tmp/cross.json" -o "$tmp/out.json" --stats "$tmp/s.json" > "$tmp/summary.txt" 2> "$tmp/err.txt"
rc=$?
[ $rc -eq 0 ] || { cat "$tmp/err.txt" >&2; fail "crossing lines: exit $rc, expected 0"; }
grep -q '"split_points": 3' "$tmp/s.json" || fail "stats: expected split_points 3"
grep -q 'crossings split 3' "$tmp/summary.txt" || fail "summary: expected 'crossings split 3'"
"$bin" verify "$tmp/out.json" > "$tmp/verify.txt" 2>&1 || { cat "$tmp/verify.txt" >&2; fail "verify exited $?"; }
grep -q '^PASS' "$tmp/verify.txt" || fail "verify does not say PASS"

# a straight segment through a curved arc: still an input error naming both curves
cat > "$tmp/curved.json" <<'J'
[{"type": "BezierCurve", "curve_id": 20, "degree": 2, "poles": [[0,0],[1,2],[2,0]]},
 {"type": "Line", "start": [0,"1/2"], "end": [2,"1/2"], "curve_id": 21}]
J
"$bin" mesh "$tmp/curved.json" -o "$tmp/out2.json" 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 2 ] || fail "curved crossing: exit $rc, expected 2"
grep -q "curve_id 20" "$tmp/err.txt" && grep -q "curve_id 21" "$tmp/err.txt" || fail "curved crossing: curves not named"
[ ! -e "$tmp/out2.json" ] || fail "curved crossing: output written"
echo "split CLI ok"
