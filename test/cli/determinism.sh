#!/usr/bin/env bash
# Determinism: every output format of five inputs, meshed on 1 thread, on 4 threads and once
# more (default threads) under another locale, time zone and working folder, is the same byte
# for byte; --stats files too, except
# their documented "timings" object (the only part that varies). Args: certmesh binary,
# test data dir, project root.
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); data=$(cd "$2" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
inputs="domains/disc4 domains/notched_disc domains/network6 domains/lens_hole bezier-guarding/example1"

run() {  # out dir, --threads value (or "default"), then environment assignments
  local dir=$1 threads=(); [ "$2" = default ] || threads=(--threads "$2"); shift 2
  mkdir -p "$dir"
  for i in $inputs; do
    local b; b=$(basename "$i")
    (cd "$dir" && env "$@" "$bin" mesh "$data/$i.json" -o "$dir/$b.json" -o "$dir/$b.msh" -o "$dir/$b.vtu" \
        --stats "$dir/$b.stats.json" --quiet "${threads[@]}") || fail "mesh $i in $dir"
    (cd "$dir" && env "$@" "$bin" mesh "$data/$i.json" -o "$dir/$b.2.msh" --msh-version 2 -o "$dir/$b.bez.vtu" \
        --vtk-bezier --quiet "${threads[@]}") || fail "mesh $i (MSH 2.2, Bezier VTU) in $dir"
    # the timings object is documented as the only part of --stats that varies
    grep -q '"timings"' "$dir/$b.stats.json" || fail "no timings object in --stats"
    sed -E 's/"timings": \{[^}]*\}/"timings": {}/' "$dir/$b.stats.json" > "$dir/$b.stats.fixed" && rm "$dir/$b.stats.json"
  done
}

run "$tmp/a" 1
run "$tmp/b" 4
mkdir -p "$tmp/elsewhere/deeper"
run "$tmp/elsewhere/deeper" default LC_ALL=C.UTF-8 LANG=C.UTF-8 TZ=Pacific/Kiritimati
for f in "$tmp"/a/*; do
  b=$(basename "$f")
  cmp -s "$f" "$tmp/b/$b" || fail "$b differs between 1 and 4 threads"
  cmp -s "$f" "$tmp/elsewhere/deeper/$b" || fail "$b differs under another locale, time zone and folder"
done
# verify's report (every element's enclosures) does not depend on its thread count either
for n in 1 4; do
  "$bin" verify "$tmp/a/example1.json" --curves "$data/bezier-guarding/example1.json" --json --threads $n \
    > "$tmp/verify.$n.json" || fail "verify --threads $n"
done
cmp -s "$tmp/verify.1.json" "$tmp/verify.4.json" || fail "verify --json differs between 1 and 4 threads"
echo "determinism: $(ls "$tmp/a" | wc -l) files identical in 3 runs"
