#!/usr/bin/env bash
# CLI checks of `certmesh pslg`: Triangle-compatible .poly in, .node/.ele/.poly out.
# Args: certmesh-binary data-dir project-root. Exits non-zero when a check fails.
#
# The output files are checked by an independent exact checker (Python fractions, below):
# triangles counter-clockwise, all angles >= phi by the exact test t * max dot <= doubled
# area except triangles whose three vertices lie on the two segments of a given sharp input
# corner, total area equal to the domain's area, boundary edges = output segments.
set -u
bin=${1:?certmesh binary}
data=${2:?data dir}/pslg
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL (pslg.sh): $*"; fail=$((fail + 1)); }

cat >"$tmp/check.py" <<'PY'
import sys
from fractions import Fraction as F

def records(path):
    out = []
    for line in open(path):
        f = line.split('#')[0].split()
        if f:
            out.append(f)
    return out

def main():
    base, tan = sys.argv[1], F(sys.argv[2])
    opts = dict(a.split('=', 1) for a in sys.argv[3:])
    node, ele, poly = records(base + '.node'), records(base + '.ele'), records(base + '.poly')
    nv, dim, nattr, nmark = map(int, node[0][:4])
    assert dim == 2 and nmark == 1, 'node header'
    first = int(node[1][0])
    assert first in (0, 1)
    pts, attrs = {}, {}
    for k, r in enumerate(node[1:1 + nv]):
        assert int(r[0]) == k + first, 'node numbering'
        pts[int(r[0])] = (F(r[1]), F(r[2]))
        attrs[int(r[0])] = [F(x) for x in r[3:3 + nattr]]
    nt = int(ele[0][0])
    assert int(ele[0][1]) == 3
    assert len(ele) == nt + 1, 'ele count'
    corner = [tuple(map(F, c.split(','))) for c in opts['corner'].split(';')] if 'corner' in opts else None
    def on_corner_segment(p):
        a, b, c = corner
        for e in (b, c):
            cr = (e[0] - a[0]) * (p[1] - a[1]) - (e[1] - a[1]) * (p[0] - a[0])
            inside = min(a[0], e[0]) <= p[0] <= max(a[0], e[0]) and min(a[1], e[1]) <= p[1] <= max(a[1], e[1])
            if cr == 0 and inside:
                return True
        return False
    area2 = F(0)
    small = 0
    edges = {}
    for k, r in enumerate(ele[1:]):
        assert int(r[0]) == k + first, 'ele numbering'
        ids = [int(x) for x in r[1:4]]
        a, b, c = (pts[i] for i in ids)
        d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        assert d > 0, 'triangle %d is not counter-clockwise' % k
        area2 += d
        dots = [(q[0] - p[0]) * (s[0] - p[0]) + (q[1] - p[1]) * (s[1] - p[1])
                for p, q, s in ((a, b, c), (b, c, a), (c, a, b))]
        if tan * max(dots) > d:
            small += 1
            assert corner and all(on_corner_segment(p) for p in (a, b, c)), \
                'triangle %d has an angle < phi away from input corners' % k
        for i in range(3):
            e = tuple(sorted((ids[i], ids[(i + 1) % 3])))
            edges[e] = edges.get(e, 0) + 1
    if 'area' in opts:
        want = F(opts['area'])
        tol = F(0) if opts.get('exact') == '1' else want * F(1, 10**12)
        assert abs(area2 / 2 - want) <= tol, 'area %s != %s' % (area2 / 2, want)
    # .poly: 0 vertices (they are in .node), then segments with markers.
    assert int(poly[0][0]) == 0
    ns = int(poly[1][0])
    segs = {tuple(sorted((int(r[1]), int(r[2])))) for r in poly[2:2 + ns]}
    for e in segs:
        assert e in edges, 'segment %s is not a triangle edge' % (e,)
    for e, count in edges.items():
        if count == 1:
            assert e in segs, 'boundary edge %s is not an output segment' % (e,)
    if opts.get('linear_attribute') == '1':
        for i, (x, y) in pts.items():
            assert attrs[i] == [x + 2 * y], 'vertex %d attribute %s != x + 2y' % (i, attrs[i])
    import math
    smallest = 180.0
    for r in ele[1:]:
        a, b, c = (tuple(map(float, pts[int(x)])) for x in r[1:4])
        for p, q, s in ((a, b, c), (b, c, a), (c, a, b)):
            u, v = (q[0] - p[0], q[1] - p[1]), (s[0] - p[0], s[1] - p[1])
            smallest = min(smallest, math.degrees(math.atan2(abs(u[0] * v[1] - u[1] * v[0]), u[0] * v[0] + u[1] * v[1])))
    if 'printed' in opts:  # the command's certified value must not exceed the true minimum
        assert float(opts['printed']) <= smallest + 1e-9, 'printed %s > true %s' % (opts['printed'], smallest)
    print(nt, small, smallest)

main()
PY

# run NAME EXPECTED_RC ARGS... : runs certmesh pslg, records stdout/stderr in $tmp/NAME.*
run() {
  local name=$1 want=$2
  shift 2
  "$bin" pslg "$@" >"$tmp/$name.out" 2>"$tmp/$name.err"
  local rc=$?
  if [ "$rc" -ne "$want" ]; then
    bad "$name: exit code $rc, expected $want"; cat "$tmp/$name.err"; return 1
  fi
  ok
}
check() {  # NAME BASE TAN OPTIONS...
  local name=$1
  shift
  if out=$(python3 "$tmp/check.py" "$@" 2>&1); then ok; echo "$out"; else bad "$name: $out"; return 1; fi
}

t=109/200
# Good inputs: exact output, independent exact checks.
run square 0 "$data/square.poly" -o "$tmp/square" --exact && check square "$tmp/square.1" $t area=100 exact=1 >/dev/null
run square_hole 0 "$data/square_hole.poly" -o "$tmp/hole" --exact &&
  check square_hole "$tmp/hole.1" $t area=90 exact=1 >/dev/null
run hole_area 0 "$data/square_hole.poly" -o "$tmp/hole_area" --exact --max-area 0.5 &&
  check hole_area "$tmp/hole_area.1" $t area=90 exact=1 >/dev/null
run corner5 0 "$data/corner5.poly" -o "$tmp/c5" --exact &&
  check corner5 "$tmp/c5.1" $t area=100 exact=1 "corner=0,0;10,0;10,0.8749" >/dev/null
run corner1 0 "$data/corner1.poly" -o "$tmp/c1" --exact --max-area 2 &&
  check corner1 "$tmp/c1.1" $t area=100 exact=1 "corner=0,0;10,0;10,0.1746" >/dev/null
run tjunction 0 "$data/tjunction.poly" -o "$tmp/tj" --exact && check tjunction "$tmp/tj.1" $t area=100 exact=1 >/dev/null
# The T-junction vertex (5, 0) splits segment 0: both halves are output segments.
if [ -f "$tmp/tj.1.poly" ]; then
  if grep -Eq '^[0-9]+ (0 4|4 0) ' "$tmp/tj.1.poly" && grep -Eq '^[0-9]+ (1 4|4 1) ' "$tmp/tj.1.poly"; then ok
  else bad "tjunction: segment 0 not split at vertex 4"; fi
fi
# Regional attributes in .ele, vertex attribute x + 2y interpolated exactly at Steiner points.
run regions 0 "$data/regions.poly" -o "$tmp/reg" --exact --max-area 0.5 &&
  check regions "$tmp/reg.1" $t area=50 exact=1 linear_attribute=1 >/dev/null
if [ -f "$tmp/reg.1.ele" ]; then
  vals=$(awk 'NR > 1 && !/^#/ {print $5}' "$tmp/reg.1.ele" | sort -u | tr '\n' ' ')
  [ "$vals" = "1 2 " ] && ok || bad "regions: triangle attributes are '$vals', expected '1 2 '"
fi
# --min-angle in degrees, decimal output (area within rounding).
run degrees 0 "$data/square_hole.poly" -o "$tmp/deg" --min-angle 28.6 --max-area 1 &&
  check degrees "$tmp/deg.1" 545217/1000000 area=90 >/dev/null
grep -q 'tan(phi) 545217699/1000000000' "$tmp/degrees.out" && ok || bad "degrees: tan(phi) line: $(head -2 "$tmp/degrees.out")"
# --exact output reads back: mesh the output .poly (vertices in the .node beside it) again.
if [ -f "$tmp/hole.1.poly" ]; then
  run readback 0 "$tmp/hole.1.poly" -o "$tmp/again" --exact && check readback "$tmp/again.1" $t area=90 exact=1 >/dev/null
fi
# The printed certified smallest angle is a lower bound of the true one (checked in floating
# point by the checker), and >= 28.5 for the default target (no sharp corners there).
for name in hole_area degrees; do
  printed=$(sed -nE 's/.*smallest angle >= ([0-9.]+) deg.*/\1/p' "$tmp/$name.out")
  base=$([ $name = hole_area ] && echo "$tmp/hole_area.1" || echo "$tmp/deg.1")
  if [ -n "$printed" ] && awk -v p="$printed" 'BEGIN {exit !(p >= 28.5)}' &&
    check "printed_$name" "$base" 1/2 printed="$printed" >/dev/null; then ok
  else bad "$name: printed smallest angle '$printed'"; fi
done

# Limits: exit 3 and no output file.
run limit 3 "$data/wavy1000.poly" -o "$tmp/limit" --max-points 10
ls "$tmp"/limit.1.* >/dev/null 2>&1 && bad "limit: output files were written" || ok

# Bad inputs: exit 2, message names file, line and item; no output file.
bad_input() {  # NAME 'POLY TEXT' 'EXPECTED MESSAGE PART'...
  local name=$1 text=$2
  shift 2
  printf '%b' "$text" >"$tmp/$name.poly"
  run "$name" 2 "$tmp/$name.poly" || return
  for part in "$@"; do
    grep -qF -- "$part" "$tmp/$name.err" && ok || bad "$name: message lacks '$part': $(cat "$tmp/$name.err")"
  done
  ls "$tmp/$name".1.* >/dev/null 2>&1 && bad "$name: output file created" || ok
}
bad_input bad_number '4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1.2.3\n0 0\n0\n' 'bad_number.poly:5:' 'vertex 3' 'y coordinate'
bad_input bad_count '4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n' 'bad_count.poly:4:' 'file ends before vertex 3'
bad_input bad_segment_count '3 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0\n0 0 1\n1 1 2\n' 'bad_segment_count.poly:7:' 'segment 2'
bad_input bad_vertex '3 2 0 0\n1 0 0\n2 1 0\n3 1 1\n3 0\n1 1 2\n2 2 3\n3 3 7\n0\n' \
  'bad_vertex.poly:8:' 'segment 3 refers to vertex 7' 'only 3 vertices'
bad_input bad_duplicate '3 2 0 0\n0 0 0\n1 1 0\n2 0.0 0e5\n0 0\n0\n' 'bad_duplicate.poly:4:' 'vertex 2' 'vertex 0'
bad_input bad_zero '3 2 0 0\n0 0 0\n1 1 0\n2 1 1\n1 0\n0 1 1\n0\n' 'bad_zero.poly:6:' 'segment 0' 'zero length'
bad_input bad_crossing '4 2 0 0\n0 0 0\n1 2 2\n2 2 0\n3 0 2\n2 0\n0 0 1\n1 2 3\n0\n' \
  'bad_crossing.poly:8:' 'segment 1 crosses segment 0' '(1, 1)'
bad_input bad_first '3 2 0 0\n5 0 0\n6 1 0\n7 1 1\n0 0\n0\n' 'bad_first.poly:2:' 'numbered 0 or 1'
bad_input bad_dimension '3 3 0 0\n0 0 0\n1 1 0\n2 1 1\n0 0\n0\n' 'bad_dimension.poly:1:' 'dimension'
bad_input bad_trailing '3 2 0 0\n0 0 0\n1 1 0\n2 1 1\n0 0\n0\n0\n1 2\n' 'bad_trailing.poly:8:' 'unexpected content'
bad_input bad_node '0 2 0 0\n0 0\n0\n' 'bad_node.node'
run missing 2 "$tmp/does_not_exist.poly" && grep -q 'does_not_exist.poly' "$tmp/missing.err" && ok
run usage 2 "$data/square.poly" --min-angle 70
run usage2 2 "$data/square.poly" --min-angle 20 --min-angle-tan 1/2

# Comparison with Shewchuk's Triangle, when it is installed (never a dependency).
if command -v triangle >/dev/null 2>&1; then
  for f in wavy1000 square_hole corner5; do
    cp "$data/$f.poly" "$tmp/tri_$f.poly"
    if ! triangle -pq28.6 -Q "$tmp/tri_$f.poly" >/dev/null 2>&1; then bad "triangle failed on $f"; continue; fi
    theirs=$(awk 'NR == 1 {print $1}' "$tmp/tri_$f.1.ele")
    run "ours_$f" 0 "$data/$f.poly" -o "$tmp/ours_$f" --min-angle 28.6 --exact || continue
    ours=$(awk '!/^#/ && NF {print $1; exit}' "$tmp/ours_$f.1.ele")
    # Our angles >= phi, exactly (the exact output; the decimal one is what triangle reads).
    res=$(python3 "$tmp/check.py" "$tmp/ours_$f.1" 545217/1000000 "corner=0,0;10,0;10,0.8749" 2>&1) && ok || bad "$f: $res"
    # Sane count ratio (the benchmark target is <= 1.2 on wavy1000, see bench/README.md).
    if [ "$ours" -le $((theirs * 3 / 2)) ] && [ "$ours" -ge $((theirs / 2)) ]; then ok
    else bad "$f: $ours triangles, triangle -pq28.6 makes $theirs"; fi
    echo "pslg.sh: $f: certmesh $ours triangles, triangle -pq28.6 $theirs"
  done
else
  echo "pslg.sh: triangle is not installed; skipping the comparison with triangle -pq28.6"
fi

echo "pslg.sh: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
