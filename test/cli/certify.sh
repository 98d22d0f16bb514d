#!/usr/bin/env bash
# test/cli/certify.sh — end-to-end checks of `certmesh certify`.
# Args: certmesh-binary data-dir project-root. Exits non-zero on the first failure.
set -u
bin=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib/expect_rc.sh"

# Bundled cubic: valid, certified enclosures printed, default rho 1/2 and mu 5 hold.
expect_rc 0 "bundled" "$bin" certify
grep -q '^valid (det J>0): holds' "$tmp/out" || fail "bundled: not reported valid"
grep -q '^scaled Jacobian: \[0\.57' "$tmp/out" || fail "bundled: scaled Jacobian enclosure missing"
grep -q '^MIPS: ' "$tmp/out" || fail "bundled: MIPS enclosure missing"
grep -q 'sj_lower = [0-9]*/[0-9]*, mips_upper = [0-9]*/[0-9]*' "$tmp/out" || fail "bundled: exact certificate missing"
# Its scaled Jacobian is about 0.577 and its MIPS about 2.62.
expect_rc 1 "bundled rho 0.6" "$bin" certify --rho 0.6
grep -q 'scaled Jacobian >= 3/5: fails' "$tmp/out" || fail "rho 0.6 should fail"
expect_rc 0 "bundled rho 0.57" "$bin" certify --rho=0.57 --mu 2.62
expect_rc 1 "bundled mu 2.6" "$bin" certify --mu 2.6
grep -q 'MIPS <= 13/5: fails' "$tmp/out" || fail "mu 2.6 should fail"
expect_rc 1 "bundled depth 0" "$bin" certify --rho 0.5772 --depth 0
grep -q 'undecided' "$tmp/out" || fail "depth 0 near the bound should be undecided"

# A linear triangle from a file: scaled Jacobian exactly 1, MIPS^2 of the right isosceles 16/3.
cat >"$tmp/linear.json" <<'JSON'
{"degree": 1, "net": [["0", "0"], [1, 0], ["0", "1"]]}
JSON
expect_rc 0 "linear" "$bin" certify "$tmp/linear.json" --rho 1 --mu 2.31
grep -q 'exact \[1, 1\]' "$tmp/out" || fail "linear: scaled Jacobian not exactly 1"
grep -q 'MIPS^2 exact \[16/3, 16/3\]' "$tmp/out" || fail "linear: MIPS^2 not 16/3"

# A folded quadratic (edge midpoint pulled across the opposite corner): invalid, exit 1.
cat >"$tmp/folded.json" <<'JSON'
{"degree": 2, "net": [[0, 0], [1, 3], [0, 1], [2, 0], [1, 1], [0, 2]]}
JSON
expect_rc 1 "folded" "$bin" certify "$tmp/folded.json"
grep -q '^valid (det J>0): fails' "$tmp/out" || fail "folded: not reported invalid"

# Bad input: exit 2 with a message naming the problem.
echo '{"degree": 2, "net": [[0, 0], [1, 0]]}' >"$tmp/short.json"
expect_rc 2 "short net" "$bin" certify "$tmp/short.json"
grep -q 'needs an array of 6 control points' "$tmp/err" || fail "short net: message"
echo '{"degree": 1, "net": [[0, 0], [1, "x"], [0, 1]]}' >"$tmp/badnum.json"
expect_rc 2 "bad number" "$bin" certify "$tmp/badnum.json"
grep -q 'control point 1 y' "$tmp/err" || fail "bad number: message should name the control point"
expect_rc 2 "missing file" "$bin" certify "$tmp/none.json"
expect_rc 2 "unknown option" "$bin" certify --frobnicate
expect_rc 2 "bad rho" "$bin" certify --rho abc
echo "certify.sh: all checks passed"
