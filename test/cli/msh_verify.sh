#!/usr/bin/env bash
# `certmesh verify MESH.msh --curves IN.json`: the line elements of Gmsh files written by
# `certmesh mesh` lie on their input curves by the half-ulp rule of
# verify/line_conformity.hpp (orders 2 and 3, MSH 4.1 and 2.2), and a file with one node
# moved off its curve by a few ulps, or with one line element dropped, fails naming the
# curve and the line element. Args: certmesh-binary data-dir project-root.
# The edits are made by python3 (skipped with a message when absent).
set -u
bin=${1:?certmesh binary}
data=${2:?data dir}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib/expect.sh"

D=$data/domains
for case in "disc4 3" "network6 2" "network6 3"; do
  set -- $case
  dom=$1 n=$2
  for v in 4 2; do
    f=$tmp/${dom}_$n.v$v.msh
    "$bin" mesh "$D/$dom.json" --order "$n" --msh-version "$v" --quiet -o "$f" || { fail "mesh $dom order $n"; continue; }
    expect 0 "PASS" "$bin" verify "$f" --curves "$D/$dom.json"
    expect 0 " 0 neither" "$bin" verify "$f" --curves "$D/$dom.json"
  done
done
# Adjacent squares listing their common side twice (opposite directions): one line element
# per edge, in 2.2 only in the lower curve's group; the other curve is covered all the same.
cat > "$tmp/two_squares.json" <<'JSON'
[{"type": "Line", "start": [0, 0], "end": [4, 0]}, {"type": "Line", "start": [4, 0], "end": [4, 4]},
 {"type": "Line", "start": [4, 4], "end": [0, 4]}, {"type": "Line", "start": [0, 4], "end": [0, 0]},
 {"type": "Line", "start": [4, 0], "end": [8, 0]}, {"type": "Line", "start": [8, 0], "end": [8, 4]},
 {"type": "Line", "start": [8, 4], "end": [4, 4]}, {"type": "Line", "start": [4, 4], "end": [4, 0]}]
JSON
for v in 4 2; do
  "$bin" mesh "$tmp/two_squares.json" --order 2 --msh-version "$v" --quiet -o "$tmp/two_squares.v$v.msh" || fail "mesh two_squares"
  expect 0 "curves: 8 of 8 covered" "$bin" verify "$tmp/two_squares.v$v.msh" --curves "$tmp/two_squares.json"
done
# The JSON report carries the per-curve results.
out=$("$bin" verify "$tmp/network6_2.v4.msh" --curves "$D/network6.json" --json)
grep -q '"per_curve": \[{"curve": 0, "lines": [1-9]' <<<"$out" || fail "no per-curve results in --json"
grep -q '"covered": false' <<<"$out" && fail "--json reports an uncovered curve on a good mesh"
# Curves of another domain: nodes are not on them.
expect 1 "not within half an ulp" "$bin" verify "$tmp/disc4_3.v4.msh" --curves "$D/network6.json"

if ! command -v python3 > /dev/null; then
  echo "skip: python3 not available: no edited MSH files"
  [ $failures = 0 ] || exit 1
  exit 0
fi

# edit.py MODE IN OUT: MODE "move" moves the line-element node with the largest y (not an
# end node: the curves are nearly horizontal there) up by 4 ulps; "drop" removes the
# line element after the middle one (counts in the headers adjusted). Prints the tag of what it changed.
cat > "$tmp/edit.py" <<'PY'
import math, sys
mode, src, dst = sys.argv[1:4]
lines = open(src).read().split("\n")
v4 = lines[1].startswith("4.1")
sec = {l: i for i, l in enumerate(lines) if l.startswith("$")}
LINE_TYPES = {1, 8, 26, 27, 28, 62}

# Element lines: (index in lines, element tag, node tags), and for 4.1 the block header index.
elems = []
i = sec["$Elements"] + 1
if v4:
    nblocks = int(lines[i].split()[0]); i += 1
    for _ in range(nblocks):
        dim, ent, typ, cnt = map(int, lines[i].split()); head = i; i += 1
        for _ in range(cnt):
            w = lines[i].split()
            if typ in LINE_TYPES: elems.append((i, int(w[0]), w[1:], head))
            i += 1
else:
    cnt = int(lines[i]); i += 1
    for _ in range(cnt):
        w = lines[i].split()
        if int(w[1]) in LINE_TYPES: elems.append((i, int(w[0]), w[3 + int(w[2]):], None))
        i += 1

# Coordinate line of each node tag.
coord = {}
i = sec["$Nodes"] + 1
if v4:
    nblocks = int(lines[i].split()[0]); i += 1
    for _ in range(nblocks):
        cnt = int(lines[i].split()[3]); i += 1
        tags = [int(lines[i + k]) for k in range(cnt)]
        for k, t in enumerate(tags): coord[t] = i + cnt + k
        i += 2 * cnt
else:
    cnt = int(lines[i]); i += 1
    for k in range(cnt):
        coord[int(lines[i + k].split()[0])] = i + k

def xyz(t):
    w = lines[coord[t]].split()
    return [float(s) for s in (w if v4 else w[1:])]

if mode == "move":
    best = max(((xyz(int(t))[1], int(t), e[1]) for e in elems for t in e[2][2:]))
    _, t, etag = best
    x, y, z = xyz(t)
    for _ in range(4): y = math.nextafter(y, math.inf)
    lines[coord[t]] = (f"{x!r} {y!r} {z!r}" if v4 else f"{t} {x!r} {y!r} {z!r}")
    print(etag)
else:
    idx, etag, _, head = elems[len(elems) // 2 + 1]
    del lines[idx]
    if v4:
        h = lines[head].split(); h[3] = str(int(h[3]) - 1); lines[head] = " ".join(h)
        s = lines[sec["$Elements"] + 1].split(); s[1] = str(int(s[1]) - 1); lines[sec["$Elements"] + 1] = " ".join(s)
    else:
        lines[sec["$Elements"] + 1] = str(int(lines[sec["$Elements"] + 1]) - 1)
    print(etag)
open(dst, "w").write("\n".join(lines))
PY

for v in 4 2; do
  f=$tmp/disc4_3.v$v.msh
  tag=$(python3 "$tmp/edit.py" move "$f" "$tmp/moved.v$v.msh") || { fail "edit.py move v$v"; continue; }
  expect 1 "line element $tag (line [0-9]*) on curve [0-9] (curve_id [0-9]): node [0-9] (.*) is not within half an ulp of the curve" \
    "$bin" verify "$tmp/moved.v$v.msh" --curves "$D/disc4.json"
  expect 1 "FAIL" "$bin" verify "$tmp/moved.v$v.msh" --curves "$D/disc4.json"
  tag=$(python3 "$tmp/edit.py" drop "$f" "$tmp/dropped.v$v.msh") || { fail "edit.py drop v$v"; continue; }
  "$bin" verify "$tmp/dropped.v$v.msh" > "$tmp/dropped.log" 2>&1 || fail "dropped.v$v.msh without --curves should pass"
  expect 1 "curve [0-9] (curve_id [0-9]) is not covered" "$bin" verify "$tmp/dropped.v$v.msh" --curves "$D/disc4.json"
  expect 1 "is on the boundary but is no line element" "$bin" verify "$tmp/dropped.v$v.msh" --curves "$D/disc4.json"
done
[ $failures = 0 ] || exit 1
echo "msh_verify: all checks passed"
