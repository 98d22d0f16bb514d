#!/usr/bin/env bash
# VTU files of `certmesh mesh` read by ParaView's pvbatch (Debian paraview + python3-paraview),
# as a ParaView user would open them. For notched_disc (cubic curves, order 3) and network6
# (quadratic interfaces, order 5), with Lagrange cells (default) and Bezier cells (--vtk-bezier):
#  - the reader yields as many cells and points as the exact JSON has elements and nodes,
#    every cell of type 69 (Lagrange triangle) or 76 (Bezier triangle), and the cell data
#    tag, region, sj_lower, mips_upper;
#  - ParaView's Tessellate + IntegrateVariables gives the same area for the Lagrange and the
#    Bezier file (to 1e-12 relative: both describe the one exact map), within 1e-3 of the exact
#    area that `certmesh verify --json` computes from the exact JSON (Tessellate's own error).
# Args: certmesh-binary data-dir project-root. Skips with a message when pvbatch or its Python
# module is absent.
set -u
bin=${1:?certmesh binary}
data=${2:?data dir}
fail() { echo "FAIL (paraview.sh): $*"; exit 1; }
if ! command -v pvbatch >/dev/null 2>&1; then
  echo "skip: pvbatch not installed (Debian paraview, python3-paraview): no ParaView checks"; exit 0
fi
if ! pvbatch -c 'import paraview.simple' >/dev/null 2>&1; then
  echo "skip: pvbatch has no paraview.simple (Debian python3-paraview): no ParaView checks"; exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cases=()
for spec in notched_disc:3 network6:5; do
  dom=${spec%%:*} n=${spec##*:}
  "$bin" mesh "$data/domains/$dom.json" --order "$n" --quiet -o "$tmp/$dom.json" \
    -o "$tmp/$dom.vtu" || fail "mesh $dom"
  "$bin" mesh "$data/domains/$dom.json" --order "$n" --quiet --vtk-bezier \
    -o "$tmp/${dom}_bezier.vtu" || fail "mesh $dom --vtk-bezier"
  "$bin" verify "$tmp/$dom.json" --json > "$tmp/$dom.verify.json" || fail "verify $dom"
  cases+=("$dom")
done

cat > "$tmp/check.py" <<'PY'
import json, sys
from fractions import Fraction
from paraview.simple import XMLUnstructuredGridReader, Tessellate, IntegrateVariables
from paraview import servermanager as sm

tmp, cases = sys.argv[1], sys.argv[2:]
failures = []

def tessellated_area(reader):
    t = Tessellate(Input=reader)
    t.ChordError = 1e-4
    t.MaximumNumberofSubdivisions = 3
    iv = IntegrateVariables(Input=t)
    iv.UpdatePipeline()
    return sm.Fetch(iv).GetCellData().GetArray("Area").GetValue(0)

for dom in cases:
    mesh = json.load(open(f"{tmp}/{dom}.json"))
    exact_area = float(Fraction(json.load(open(f"{tmp}/{dom}.verify.json"))["area"]))
    areas = {}
    for kind, cell_type in (("", 69), ("_bezier", 76)):
        name = f"{dom}{kind}.vtu"
        reader = XMLUnstructuredGridReader(FileName=[f"{tmp}/{name}"])
        reader.UpdatePipeline()
        grid = sm.Fetch(reader)
        if grid.GetNumberOfCells() != len(mesh["triangles"]):
            failures.append(f"{name}: {grid.GetNumberOfCells()} cells, JSON has {len(mesh['triangles'])}")
        if grid.GetNumberOfPoints() != len(mesh["points"]):
            failures.append(f"{name}: {grid.GetNumberOfPoints()} points, JSON has {len(mesh['points'])}")
        types = {grid.GetCellType(i) for i in range(grid.GetNumberOfCells())}
        if types != {cell_type}:
            failures.append(f"{name}: cell types {sorted(types)}, expected {cell_type}")
        cd = grid.GetCellData()
        arrays = {cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays())}
        missing = {"tag", "region", "sj_lower", "mips_upper"} - arrays
        if missing:
            failures.append(f"{name}: cell data {sorted(missing)} missing")
        areas[kind] = tessellated_area(reader)
    if abs(areas[""] - areas["_bezier"]) > 1e-12 * exact_area:
        failures.append(f"{dom}: Lagrange area {areas['']!r} != Bezier area {areas['_bezier']!r}")
    if abs(areas[""] - exact_area) > 1e-3 * exact_area:
        failures.append(f"{dom}: tessellated area {areas['']!r} far from exact {exact_area!r}")
    print(f"{dom}: tessellated area {areas['']!r} (exact {exact_area!r})")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
PY
pvbatch "$tmp/check.py" "$tmp" "${cases[@]}" > "$tmp/pv.log" 2>&1 || { cat "$tmp/pv.log"; fail "pvbatch checks"; }
grep -v "^$" "$tmp/pv.log"
