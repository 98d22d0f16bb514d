#!/usr/bin/env bash
# test/cli/angles.sh — certified curved angles end to end: the summary line, angle_lower in
# the exact JSON, `verify` re-proving it (a forged value refused) with its histogram,
# `stats`, and `mesh --min-angle` met or refused before any work.
# Args: certmesh-binary data-dir project-root. Exits non-zero on the first failure.
set -u
bin=$1
data=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib/expect_rc.sh"
# The certified degrees printed by verify (rounded down, one decimal).
verified_degrees() { sed -n 's/.*smallest certified angle away from sharp corners >= \([0-9.]*\) degrees.*/\1/p' "$tmp/out"; }
at_least() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 >= b + 0) }'; }

disc=$data/domains/notched_disc.json

# Default run: the summary prints the smallest certified angle; every element has its
# exact angle_lower; verify re-proves all three claims per element and prints the histogram.
expect_rc 0 "mesh" "$bin" mesh "$disc" -o "$tmp/m.json" --mu 5 --rho 0.5
grep -q 'smallest certified angle away from sharp corners >= [0-9.]* degrees' "$tmp/out" || fail "no angle line in the summary"
summary_deg=$(verified_degrees)
elements=$(grep -c '"nodes"' "$tmp/m.json")
[ "$(grep -c '"angle_lower": "' "$tmp/m.json")" -eq "$elements" ] || fail "not every element has an exact angle_lower"
expect_rc 0 "verify" "$bin" verify "$tmp/m.json" --mu 5 --rho 0.5
grep -q "(sj_lower, mips_upper, angle_lower): $((3 * elements)) verified, 0 refuted" "$tmp/out" || fail "angle claims not all verified"
[ "$(verified_degrees)" = "$summary_deg" ] || fail "verify's angle $(verified_degrees) differs from the summary's $summary_deg"
grep -q 'smallest corner angle per element (certified, degrees): .*20-25: ' "$tmp/out" || fail "no angle histogram"
hist_total=$(grep 'smallest corner angle per element' "$tmp/out" | grep -o ': [0-9]*' | tail -n +2 | awk '{s += $2} END {print s}')
[ "$hist_total" -eq "$elements" ] || fail "histogram counts $hist_total elements, the mesh has $elements"
expect_rc 0 "verify --json" "$bin" verify "$tmp/m.json" --json
grep -q '"min_angle_degrees_away_from_corners": "'"$summary_deg"'"' "$tmp/out" || fail "verify --json: no min angle"
grep -q '"angle_cot": "' "$tmp/out" || fail "verify --json: no per-element angle_cot"
expect_rc 0 "stats" "$bin" stats "$tmp/m.json"
grep -q '^smallest corner angle (certified lower bound per element, degrees)' "$tmp/out" || fail "stats: no angle table"

# A forged angle_lower (cot -1000: an angle of 179.9 degrees) is refused as a false claim.
sed '0,/"angle_lower": "[^"]*"/s//"angle_lower": "-1000"/' "$tmp/m.json" >"$tmp/forged.json"
cmp -s "$tmp/m.json" "$tmp/forged.json" && fail "forging changed nothing"
expect_rc 1 "verify forged" "$bin" verify "$tmp/forged.json"
grep -q 'element 0: claimed angle_lower -1000 is false (the cot of the smallest corner angle is ' "$tmp/out" || fail "forged claim not named"
grep -q '^FAIL' "$tmp/out" || fail "forged file passes"
# A file of an older writer (no angle_lower keys) still verifies, angles recomputed.
sed 's/, "angle_lower": [^}]*//' "$tmp/m.json" >"$tmp/old.json"
grep -q angle_lower "$tmp/old.json" && fail "old file still has angle_lower"
expect_rc 0 "verify old file" "$bin" verify "$tmp/old.json" --mu 5 --rho 0.5
[ "$(verified_degrees)" = "$summary_deg" ] || fail "old file: angle differs"

# --min-angle DEG is met: the independently verified smallest angle is >= DEG.
for f in notched_disc corner30 network6; do
  expect_rc 0 "mesh $f --min-angle 25" "$bin" mesh "$data/domains/$f.json" -o "$tmp/a.json" --mu 5 --rho 0.5 --min-angle 25
  grep -q '"min_angle": "25"' "$tmp/a.json" || fail "$f: min_angle not in params"
  expect_rc 0 "verify $f" "$bin" verify "$tmp/a.json" --mu 5 --rho 0.5
  d=$(verified_degrees)
  at_least "$d" 25 || fail "$f: certified smallest angle $d < 25"
done

# Refused before any work (exit 2, no output file): at or above phi, out of range, against
# a smaller --tan-phi or --tan-phi-linear.
for args in "--min-angle 28.6" "--min-angle 40" "--min-angle 0" "--min-angle -3" \
            "--min-angle 20 --mu 10 --tan-phi 1/3" "--min-angle 20 --mu 50 --tan-phi-linear 1/10"; do
  # shellcheck disable=SC2086
  expect_rc 2 "refuse $args" "$bin" mesh "$disc" -o "$tmp/r.json" $args
  [ -e "$tmp/r.json" ] && fail "$args: output written"
  grep -q -- '--min-angle' "$tmp/err" || fail "$args: reason does not name --min-angle"
  grep -q 'step 1' "$tmp/err" && fail "$args: refused only after work started"
done
# A 10-degree corner that mu 50 compensates (not sharp) cannot reach 15 degrees: exit 2 in
# step 1, the corner named, nothing written.
expect_rc 2 "corner10 mu 50 min-angle 15" "$bin" mesh "$data/domains/corner10.json" -o "$tmp/c.json" --mu 50 --min-angle 15
grep -q 'min-angle 15 cannot be met: the corner at the joint (.*) is narrower (10 degrees)' "$tmp/err" || fail "corner10: reason missing"
[ -e "$tmp/c.json" ] && fail "corner10: output written"
# --help explains the phi relation.
expect_rc 0 "help" "$bin" mesh --help
grep -q 'Appendix E' "$tmp/out" || fail "--help does not explain the phi relation"
exit 0
