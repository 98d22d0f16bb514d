#!/usr/bin/env bash
# `certmesh batch` end to end (src/cli/cmd_batch.cpp): a bad manifest is refused before any
# work; a good one gives one row per input with the right exit codes and meshes that verify;
# a second run resumes (meshes nothing again, except an input whose bytes changed); -j 2 gives
# the same meshes byte for byte as -j 1; shards merged equal the whole table (save the
# columns of times and memory, the last eleven of each CSV line); a limit in one input
# leaves the others meshed. Exit codes: 0 all inputs meshed, 1 some input failed, 2 bad usage.
set -u
bin=$1; data=$2; root=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
stable() { sed -E 's/(,[0-9]*){11}$//' "$1"; }   # a summary.csv without times and memory
column() { cut -d, -f"$2" "$1" | tail -n +2 | tr '\n' ' '; }  # fields before the message only

# a line naming a missing file: exit 2, that line named, nothing done
"$bin" batch "$data/batch/missing_line.txt" -o "$tmp/none" 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 2 ] || fail "missing line: exit $rc, want 2"
grep -q "missing_line.txt:5: no such file" "$tmp/err.txt" || fail "missing line not named: $(cat "$tmp/err.txt")"
[ ! -e "$tmp/none" ] || fail "missing line: the output folder was created"

# usage: -j 0 and negative refused, no manifest, an output folder that cannot be made
"$bin" batch "$data/batch/domains.txt" -o "$tmp/x" -j 0 2>/dev/null; [ $? -eq 2 ] || fail "-j 0 not refused"
"$bin" batch "$data/batch/domains.txt" -o "$tmp/x" -j -2 2>/dev/null; [ $? -eq 2 ] || fail "-j -2 not refused"
"$bin" batch -o "$tmp/x" 2>/dev/null; [ $? -eq 2 ] || fail "no manifest not refused"
touch "$tmp/file"
"$bin" batch "$data/batch/domains.txt" -o "$tmp/file/out" 2> "$tmp/err.txt"; [ $? -eq 2 ] || fail "unusable -o not refused"
grep -q "cannot create the output folder" "$tmp/err.txt" || fail "unusable -o: $(cat "$tmp/err.txt")"
[ ! -e "$tmp/x" ] || fail "a refused batch created its output folder"

# the good manifest: 3 meshed, 1 refused (exit 2) -> exit 1, a complete table
"$bin" batch "$data/batch/domains.txt" -o "$tmp/j1" -j 1 > "$tmp/out.txt" 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 1 ] || fail "domains.txt: exit $rc, want 1 (one input refused)"
grep -q "3 meshed (0 resumed), 1 failed (exit 2: 1)" "$tmp/out.txt" || fail "tally: $(cat "$tmp/out.txt")"
grep -q "curved_crossing.json: exit 2: .*intersect" "$tmp/err.txt" || fail "refusal not reported: $(cat "$tmp/err.txt")"
[ "$(tail -n +2 "$tmp/j1/summary.csv" | wc -l)" -eq 4 ] || fail "summary.csv has not 4 rows"
[ "$(column "$tmp/j1/summary.csv" 3,4)" = "disc4,0 corner30,0 notched_disc,0 curved_crossing,2 " ] \
  || fail "names/exit codes: $(column "$tmp/j1/summary.csv" 3,4)"
grep -q '"exit": 2, "message": "[^"]*intersect' "$tmp/j1/summary.json" || fail "summary.json lacks the refusal message"
grep -q '"min_sj": "1/2"' "$tmp/j1/summary.json" || fail "summary.json lacks exact bounds"
[ ! -e "$tmp/j1/curved_crossing.json" ] || fail "a mesh was written for the refused input"
for n in disc4 corner30 notched_disc; do
  "$bin" verify "$tmp/j1/$n.json" --curves "$data/domains/$n.json" | grep -q PASS || fail "$n: verify does not PASS"
done

# resume: nothing meshed again (same files, same timestamps), rows marked resumed
stat -c '%y %n' "$tmp"/j1/*.json | grep -v summary > "$tmp/times_before"
"$bin" batch "$data/batch/domains.txt" -o "$tmp/j1" > "$tmp/out.txt" 2>/dev/null; rc=$?
[ $rc -eq 1 ] || fail "resume: exit $rc"
grep -q "3 meshed (3 resumed)" "$tmp/out.txt" || fail "resume tally: $(cat "$tmp/out.txt")"
stat -c '%y %n' "$tmp"/j1/*.json | grep -v summary > "$tmp/times_after"
cmp -s "$tmp/times_before" "$tmp/times_after" || fail "resume rewrote meshes"
[ "$(column "$tmp/j1/summary.csv" 6 | cut -c1-12)" = "yes yes yes " ] || fail "resumed column: $(column "$tmp/j1/summary.csv" 6)"
# other options: everything meshed again
"$bin" batch "$data/batch/domains.txt" -o "$tmp/j1" --mu 10 > "$tmp/out.txt" 2>/dev/null
grep -q "3 meshed (0 resumed)" "$tmp/out.txt" || fail "other options resumed: $(cat "$tmp/out.txt")"
# an input whose bytes changed is meshed again, the others are not
mkdir -p "$tmp/copy"
cp "$data/domains/disc4.json" "$data/domains/corner30.json" "$tmp/copy/"
"$bin" batch "$tmp/copy" -o "$tmp/c" --quiet || fail "folder manifest: exit $?"
echo " " >> "$tmp/copy/corner30.json"
"$bin" batch "$tmp/copy" -o "$tmp/c" > "$tmp/out.txt" || fail "folder manifest again: exit $?"
grep -q "2 meshed (1 resumed)" "$tmp/out.txt" || fail "changed input: $(cat "$tmp/out.txt")"
[ "$(column "$tmp/c/summary.csv" 3,6)" = "corner30,no disc4,yes " ] || fail "changed input rows: $(column "$tmp/c/summary.csv" 3,6)"

# -j 2: the same meshes, byte for byte, and the same table
"$bin" batch "$data/batch/domains.txt" -o "$tmp/j1b" -j 1 --quiet
"$bin" batch "$data/batch/domains.txt" -o "$tmp/j2" -j 2 --quiet; rc=$?
[ $rc -eq 1 ] || fail "-j 2: exit $rc"
for n in disc4 corner30 notched_disc; do cmp -s "$tmp/j1b/$n.json" "$tmp/j2/$n.json" || fail "-j 2: $n.json differs"; done
[ "$(stable "$tmp/j1b/summary.csv")" = "$(stable "$tmp/j2/summary.csv")" ] || fail "-j 2: the table differs"

# shards into one folder, merged: the whole table
"$bin" batch "$data/batch/domains.txt" -o "$tmp/sh" --shard 1/2 --quiet
"$bin" batch "$data/batch/domains.txt" -o "$tmp/sh" --shard 2/2 --quiet
[ "$(tail -n +2 "$tmp/sh/summary-shard-1-of-2.csv" | wc -l)" -eq 2 ] || fail "shard 1/2 has not 2 rows"
"$bin" batch --merge "$tmp/sh" -o "$tmp/sh" --quiet; rc=$?
[ $rc -eq 1 ] || fail "merge: exit $rc, want 1 as for the whole"
[ "$(stable "$tmp/sh/summary.csv")" = "$(stable "$tmp/j1b/summary.csv")" ] || fail "merged shards differ from the whole"
# shards in folders of their own (as from other hosts): outputs relative to the merged folder
"$bin" batch "$data/batch/domains.txt" -o "$tmp/h1" --shard 1/2 --quiet
"$bin" batch "$data/batch/domains.txt" -o "$tmp/h2" --shard 2/2 --quiet
"$bin" batch --merge "$tmp/h1" "$tmp/h2" -o "$tmp/m" --quiet
outputs=$(grep -o '"output": "[^"]*"' "$tmp/m/summary.json" | tr '\n' ' ')
[ "$outputs" = '"output": "../h1/disc4.json" "output": "../h2/corner30.json" "output": "../h1/notched_disc.json" "output": "" ' ] \
  || fail "merged outputs: $outputs"
cmp -s "$tmp/m/../h2/corner30.json" "$tmp/j1b/corner30.json" || fail "merged output path does not lead to the mesh"
"$bin" batch --merge "$tmp/h1" "$tmp/sh" -o "$tmp/m2" 2> "$tmp/err.txt"; [ $? -eq 2 ] || fail "merge with an input twice"
grep -q "input 1 .* is in both" "$tmp/err.txt" || fail "merge twice: $(cat "$tmp/err.txt")"

# a limit in one input: exit 3 in its row, the other input meshed
mkdir -p "$tmp/lim"; cp "$data/domains/corner1.json" "$data/domains/disc4.json" "$tmp/lim/"
"$bin" batch "$tmp/lim" -o "$tmp/limout" --max-bisections 20 --quiet; rc=$?
[ $rc -eq 1 ] || fail "limit: exit $rc"
[ "$(column "$tmp/limout/summary.csv" 3,4)" = "corner1,3 disc4,0 " ] || fail "limit rows: $(column "$tmp/limout/summary.csv" 3,4)"
grep -q '"exit": 3, "message": "limit reached' "$tmp/limout/summary.json" || fail "limit message"
echo "batch CLI ok"
