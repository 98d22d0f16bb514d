#!/usr/bin/env bash
# Determinism: every output format of five inputs, meshed twice and once more under another
# locale, time zone and working folder, is the same byte for byte; --stats files too, except
# their documented "timings" object (the only part that varies). Args: certmesh binary,
# test data dir, project root.
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); data=$(cd "$2" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
inputs="domains/disc4 domains/notched_disc domains/network6 domains/lens_hole bezier-guarding/example1"

run() {  # out dir, then environment assignments
  local dir=$1; shift
  mkdir -p "$dir"
  for i in $inputs; do
    local b; b=$(basename "$i")
    (cd "$dir" && env "$@" "$bin" mesh "$data/$i.json" -o "$dir/$b.json" -o "$dir/$b.msh" -o "$dir/$b.vtu" \
        --stats "$dir/$b.stats.json" --quiet) || fail "mesh $i in $dir"
    (cd "$dir" && env "$@" "$bin" mesh "$data/$i.json" -o "$dir/$b.2.msh" --msh-version 2 -o "$dir/$b.bez.vtu" \
        --vtk-bezier --quiet) || fail "mesh $i (MSH 2.2, Bezier VTU) in $dir"
    # the timings object is documented as the only part of --stats that varies
    grep -q '"timings"' "$dir/$b.stats.json" || fail "no timings object in --stats"
    sed -E 's/"timings": \{[^}]*\}/"timings": {}/' "$dir/$b.stats.json" > "$dir/$b.stats.fixed" && rm "$dir/$b.stats.json"
  done
}

run "$tmp/a"
run "$tmp/b"
mkdir -p "$tmp/elsewhere/deeper"
run "$tmp/elsewhere/deeper" LC_ALL=C.UTF-8 LANG=C.UTF-8 TZ=Pacific/Kiritimati
for f in "$tmp"/a/*; do
  b=$(basename "$f")
  cmp -s "$f" "$tmp/b/$b" || fail "$b differs between two runs"
  cmp -s "$f" "$tmp/elsewhere/deeper/$b" || fail "$b differs under another locale, time zone and folder"
done
echo "determinism: $(ls "$tmp/a" | wc -l) files identical in 3 runs"
