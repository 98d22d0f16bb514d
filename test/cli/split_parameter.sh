#!/usr/bin/env bash
# `certmesh mesh --split curvature` end to end (src/pipeline/split_parameter.hpp): the output
# passes `verify --curves`, records the rule in params, bisects off the midpoint somewhere
# (summary), and a bad value is refused (exit 2) before any output exists; batch hands it on.
set -u
bin=$1; data=$2; root=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

in="$data/bezier-guarding/example1.json"
"$bin" mesh "$in" -o "$tmp/c.json" --split curvature > "$tmp/summary.txt" 2>/dev/null || fail "--split curvature: exit $?"
"$bin" verify "$tmp/c.json" --curves "$in" > "$tmp/v.txt" || fail "--split curvature: verify --curves failed: $(tail -3 "$tmp/v.txt")"
grep -q '"split": "curvature"' "$tmp/c.json" || fail "params without split"
off=$(sed -n 's/.*bisections [0-9]* (\([0-9]*\) off the midpoint).*/\1/p' "$tmp/summary.txt")
[ -n "$off" ] && [ "$off" -gt 0 ] || fail "no off-midpoint split on example1: $(grep bisections "$tmp/summary.txt")"

# the default (and --split midpoint) leaves params and bytes as they were
"$bin" mesh "$in" -o "$tmp/d.json" --quiet || fail "default: exit $?"
"$bin" mesh "$in" -o "$tmp/m.json" --split midpoint --quiet || fail "--split midpoint: exit $?"
cmp -s "$tmp/d.json" "$tmp/m.json" || fail "--split midpoint differs from the default"
grep -q '"split"' "$tmp/d.json" && fail "default params name split"
cmp -s "$tmp/c.json" "$tmp/d.json" && fail "--split curvature gave the default mesh"

"$bin" mesh "$in" -o "$tmp/bad.json" --split sideways 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 2 ] && grep -q -- "--split is midpoint or curvature, got 'sideways'" "$tmp/err.txt" || fail "--split sideways: exit $rc, $(cat "$tmp/err.txt")"
[ -e "$tmp/bad.json" ] && fail "--split sideways left an output file"

"$bin" batch "$data/batch/domains.txt" -o "$tmp/batch" -j 2 --split curvature --quiet 2>/dev/null
grep -q '"split": "curvature"' "$tmp/batch/disc4.json" || fail "batch did not hand --split on"
exit 0
