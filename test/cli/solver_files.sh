#!/usr/bin/env bash
# Solver-facing files of `certmesh mesh`: Gmsh MSH 4.1 and 2.2, VTU with Lagrange cells
# (default) and Bezier cells (--vtk-bezier), read by the tools solver users use.
# Args: certmesh-binary data-dir project-root. Exits non-zero when a check fails.
#
# For orders 3..5 of notched_disc (cubic curves: one region, a hole, a notch) and 2..5 of
# network6 (quadratic spokes: regions and curved interfaces), an independent Python checker
# (exact Fractions where the question is exact) verifies:
#  - meshio reads every MSH and Lagrange VTU file, with the right cell types;
#  - every node coordinate is the binary64 nearest to the exact value (float(Fraction) is
#    correctly rounded): each element's nodes, in Gmsh/VTK order, equal those computed
#    here from the exact mesh JSON (Bernstein evaluation with Fractions);
#  - every mesh edge on an input curve is one line element, physical groups follow the
#    documented rule (io/gmsh_msh.hpp): "curve c KIND" tag c+1, "region R" tag C+1+R,
#    edge kinds from the exact edge adjacency, tags unique across dimensions;
#  - the area of every region group (P_n Lagrange quadrature of det J over the group's
#    elements in the file) equals the exact area of that region of the JSON mesh (Green's
#    formula on the Bezier edges, Fractions) to 1e-12, and the length of every curve group
#    (Gauss quadrature on its line elements) equals the length of the exact JSON edge
#    curves (24-point Gauss on the exact control points) to 1e-12: no edge counted twice;
#  - Bezier VTU points are the nearest binary64 of the exact control points;
#  - gmsh (the CLI, `gmsh FILE -check`) opens every MSH file without a warning or error;
#  - getfem (python3-getfem) imports every MSH file of order <= 4 (the orders its Gmsh
#    import knows) without a warning, with one region per physical group (it numbers 4.1
#    regions by entity tag, which is why ours equal the physical tags) and the exact region
#    areas and curve lengths (getfem puts both faces of an inner edge in a region, so
#    interface and embedded lengths count twice there).
# Each tool that is absent is skipped with a message.
set -u
bin=${1:?certmesh binary}
data=${2:?data dir}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL (solver_files.sh): $*"; exit 1; }
py=/usr/bin/python3

have_meshio=0
if [ -x "$py" ] && "$py" -c 'import meshio, numpy' 2>/dev/null; then have_meshio=1; else
  echo "skip: meshio/numpy not available for /usr/bin/python3 (Debian python3-meshio): no meshio checks"; fi
have_gmsh=0
if command -v gmsh >/dev/null 2>&1; then have_gmsh=1; else echo "skip: gmsh not installed: no gmsh checks"; fi

orders() { if [ "$1" = notched_disc ]; then echo 3 4 5; else echo 2 3 4 5; fi; }
for dom in notched_disc network6; do
  for n in $(orders $dom); do
    "$bin" mesh "$data/domains/$dom.json" --order "$n" --quiet \
      -o "$tmp/$dom$n.json" -o "$tmp/$dom$n.msh" -o "$tmp/$dom$n.vtu" || fail "mesh $dom order $n"
    "$bin" mesh "$data/domains/$dom.json" --order "$n" --quiet --msh-version 2 --vtk-bezier \
      -o "$tmp/${dom}${n}_22.msh" -o "$tmp/${dom}${n}_bezier.vtu" || fail "mesh $dom order $n (2.2, Bezier)"
    sed -n 2p "$tmp/$dom$n.msh" | grep -q '^4.1 0 8$' || fail "$dom$n.msh is not MSH 4.1"
    sed -n 2p "$tmp/${dom}${n}_22.msh" | grep -q '^2.2 0 8$' || fail "${dom}${n}_22.msh is not MSH 2.2"
    grep -q '<DataArray type="UInt8" Name="types"' "$tmp/$dom$n.vtu" || fail "$dom$n.vtu has no cell types"
  done
done

if [ $have_gmsh = 1 ]; then
  for f in "$tmp"/*.msh; do
    gmsh "$f" -check > "$tmp/gmsh.log" 2>&1 || fail "gmsh -check $(basename "$f") exited $?: $(tail -3 "$tmp/gmsh.log")"
    grep -q "Done checking mesh coherence" "$tmp/gmsh.log" || fail "gmsh did not check $(basename "$f")"
    if grep -E "^(Warning|Error)" "$tmp/gmsh.log"; then fail "gmsh warns about $(basename "$f")"; fi
  done
fi

[ $have_meshio = 1 ] || exit 0
have_getfem=0
if "$py" -c 'import getfem' 2>/dev/null; then have_getfem=1; else echo "skip: getfem not available (Debian python3-getfem): no getfem checks"; fi

cat > "$tmp/check.py" <<'PY'
import json, sys
from fractions import Fraction as F
from math import comb
import warnings
import numpy as np
import meshio

warnings.simplefilter("error")  # a meshio warning (unknown cells, ...) is a failure
tmp = sys.argv[1]
have_getfem = sys.argv[2] == "1"
failures = []

def check(cond, what):
    if not cond:
        failures.append(what)

def gmsh_order(n):
    """Multi-indices (a, b) of the reference points (a/n, b/n), Gmsh/VTK triangle order."""
    def rec(m, s):
        if m == 0:
            return [(s, s)]
        out = [(s, s), (m + s, s), (s, m + s)]
        out += [(t + s, s) for t in range(1, m)]              # edge v0 -> v1
        out += [(m - t + s, t + s) for t in range(1, m)]      # edge v1 -> v2
        out += [(s, m - t + s) for t in range(1, m)]          # edge v2 -> v0
        if m >= 3:
            out += rec(m - 3, s + 1)
        return out
    return rec(n, 0)

def net_index(n):
    idx = {}
    for i in range(n, -1, -1):
        for j in range(n - i, -1, -1):
            idx[(i, j, n - i - j)] = len(idx)
    return idx

def lagrange_nodes(net, n, nidx):
    """Exact values of the Bezier triangle at the Gmsh-ordered points."""
    out = []
    for a, b in gmsh_order(n):
        l = (F(n - a - b, n), F(a, n), F(b, n))
        x = y = F(0)
        for (i, j, k), q in nidx.items():
            w = F(comb(n, i) * comb(n - i, j)) * l[0] ** i * l[1] ** j * l[2] ** k
            if w:
                x += w * net[q][0]
                y += w * net[q][1]
        out.append((x, y))
    return out

def edge_net(net, n, nidx, l):
    if l == 0: keys = [(n - s, s, 0) for s in range(n + 1)]
    elif l == 1: keys = [(0, n - s, s) for s in range(n + 1)]
    else: keys = [(s, 0, n - s) for s in range(n + 1)]
    return [net[nidx[k]] for k in keys]

def exact_twice_area(net, n, nidx):
    """Green: sum over edges of int (x y' - y x') dt, exact Bernstein integrals."""
    tot = F(0)
    for l in range(3):
        p = edge_net(net, n, nidx, l)
        for i in range(n + 1):
            for j in range(n):
                w = F(comb(n, i) * comb(n - 1, j), comb(2 * n - 1, i + j) * 2 * n)
                dx, dy = n * (p[j + 1][0] - p[j][0]), n * (p[j + 1][1] - p[j][1])
                tot += w * (p[i][0] * dy - p[i][1] * dx)
    return tot

GL = np.polynomial.legendre.leggauss(24)
GL_T, GL_W = (GL[0] + 1) / 2, GL[1] / 2

def bezier_length(ctrl):
    n = len(ctrl) - 1
    c = np.array([[float(x), float(y)] for x, y in ctrl])
    d = n * (c[1:] - c[:-1])
    B = np.array([[comb(n - 1, j) * t ** j * (1 - t) ** (n - 1 - j) for j in range(n)] for t in GL_T])
    v = B @ d
    return float(np.sum(GL_W * np.hypot(v[:, 0], v[:, 1])))

def lagrange_line_length(pts):
    """Gmsh line order: end points, then inner nodes; nodes at t = 0, 1, 1/n, ..."""
    n = len(pts) - 1
    ts = np.array([0.0, 1.0] + [s / n for s in range(1, n)])
    V = np.vander(ts, n + 1, increasing=True)
    coef = np.linalg.solve(V, pts)          # monomial coefficients of x(t), y(t)
    D = np.array([[p * t ** (p - 1) if p else 0.0 for p in range(n + 1)] for t in GL_T])
    v = D @ coef
    return float(np.sum(GL_W * np.hypot(v[:, 0], v[:, 1])))

def tri_rule(m=7):
    x, w = np.polynomial.legendre.leggauss(m)
    x, w = (x + 1) / 2, w / 2
    pts, wts = [], []
    for xi, wi in zip(x, w):
        for eta, we in zip(x, w):
            pts.append((xi, eta * (1 - xi)))
            wts.append(wi * we * (1 - xi))
    return np.array(pts), np.array(wts)

TRI_P, TRI_W = tri_rule()

def area_operator(n):
    """Matrices giving d/du and d/dv of the P_n Lagrange interpolant at the quadrature points."""
    ref = [(a / n, b / n) for a, b in gmsh_order(n)]
    mons = [(p, q) for p in range(n + 1) for q in range(n + 1 - p)]
    V = np.array([[u ** p * v ** q for p, q in mons] for u, v in ref])
    Vi = np.linalg.inv(V)
    Du = np.array([[p * u ** (p - 1) * v ** q if p else 0.0 for p, q in mons] for u, v in TRI_P])
    Dv = np.array([[q * u ** p * v ** (q - 1) if q else 0.0 for p, q in mons] for u, v in TRI_P])
    return Du @ Vi, Dv @ Vi

def lagrange_area(pts, ops):
    Du, Dv = ops
    xu, xv = Du @ pts, Dv @ pts
    return float(np.sum(TRI_W * (xu[:, 0] * xv[:, 1] - xu[:, 1] * xv[:, 0])))

def fkey(points):
    return tuple((float(x), float(y)) for x, y in points)

GETFEM = r"""
import sys, getfem as gf
m = gf.Mesh('import', 'gmsh', sys.argv[1])
mim = gf.MeshIm(m, gf.Integ('IM_TRIANGLE(13)'))
for r in m.regions():
    print(int(r), repr(gf.asm_generic(mim, 0, '1', int(r))))
"""

def getfem_check(path, groups, region_area, group_length, regions):
    import subprocess
    r = subprocess.run([sys.executable, "-c", GETFEM, f"{tmp}/{path}"], capture_output=True, text=True)
    check(r.returncode == 0, f"getfem {path}: exit {r.returncode}: {r.stderr[-300:]}")
    check("Warning" not in r.stderr and "Warning" not in r.stdout, f"getfem {path}: {r.stderr.strip()[:300]}")
    measure = {int(a): float(b) for a, b in (l.split() for l in r.stdout.split("\n") if l.strip())}
    check(sorted(measure) == sorted(t for t, d in groups.values()), f"getfem {path}: regions {sorted(measure)}")
    for g, (tag, dim) in groups.items():
        if dim == 2:
            exact = float(region_area[int(g.split()[1])])
        else:
            exact = group_length[g] * (1 if g.endswith(" boundary") else 2)
        check(abs(measure.get(tag, 0.0) - exact) <= 1e-12, f"getfem {path}: '{g}' measures {measure.get(tag)!r}, exact {exact!r}")

TRI = {1: "triangle", 2: "triangle6", 3: "triangle10", 4: "triangle15", 5: "triangle21"}
LIN = {1: "line", 2: "line3", 3: "line4", 4: "line5", 5: "line6"}

for dom, orders in [("notched_disc", [3, 4, 5]), ("network6", [2, 3, 4, 5])]:
    for n in orders:
        name = f"{dom}{n}"
        with open(f"{tmp}/{name}.json") as f:
            js = json.load(f)
        check(js["order"] == n, f"{name}: order")
        P = [(F(x), F(y)) for x, y in js["points"]]
        nidx = net_index(n)
        tris = js["triangles"]
        nets = [[P[i] for i in t["nodes"]] for t in tris]
        regions = sorted({t["region"] for t in tris})
        exact_nodes = [lagrange_nodes(net, n, nidx) for net in nets]
        tri_keys = {}
        for t, nodes in enumerate(exact_nodes):
            tri_keys[fkey(nodes)] = t
        region_area = {r: F(0) for r in regions}
        for t, net in enumerate(nets):
            region_area[tris[t]["region"]] += exact_twice_area(net, n, nidx) / 2

        # Mesh edges on curves, each once, with kinds from the exact edge adjacency.
        def ekey(ctrl):
            return min(tuple(ctrl), tuple(reversed(ctrl)))
        adjacency = {}
        for t, net in enumerate(nets):
            for l in range(3):
                adjacency.setdefault(ekey(edge_net(net, n, nidx, l)), []).append(t)
        edges = {}  # key -> {curve: control points along the curve}
        for ce in js["curve_edges"]:
            ctrl = edge_net(nets[ce["triangle"]], n, nidx, ce["edge"])
            if F(ce["t1"]) < F(ce["t0"]):
                ctrl = ctrl[::-1]
            edges.setdefault(ekey(ctrl), {})[ce["curve"]] = ctrl
        def kind(key):
            side = adjacency[key]
            if len(side) < 2: return "boundary"
            return "interface" if tris[side[0]]["region"] != tris[side[1]]["region"] else "embedded"
        C = 1 + max(ce["curve"] for ce in js["curve_edges"])
        K = len(regions)
        group_length = {}
        kinds_of = {}
        for key, on in edges.items():
            check(len(on) == 1, f"{name}: coinciding curves (not expected in this domain)")
            for c, ctrl in on.items():
                g = f"curve {c} {kind(key)}"
                group_length[g] = group_length.get(g, 0.0) + bezier_length(ctrl)
                kinds_of.setdefault(c, set()).add(kind(key))
        expected_groups = {f"region {r}": (C + 1 + s, 2) for s, r in enumerate(regions)}
        extra = C + K
        for c in sorted(kinds_of):
            for i, k in enumerate(sorted(kinds_of[c], key=["boundary", "interface", "embedded"].index)):
                if i == 0:
                    expected_groups[f"curve {c} {k}"] = (c + 1, 1)
                else:
                    extra += 1
                    expected_groups[f"curve {c} {k}"] = (extra, 1)

        def curve_values(ctrl):
            out = []
            for s in [0, n] + list(range(1, n)):
                t = F(s, n)
                x = sum(F(comb(n, i)) * t ** i * (1 - t) ** (n - i) * ctrl[i][0] for i in range(n + 1))
                y = sum(F(comb(n, i)) * t ** i * (1 - t) ** (n - i) * ctrl[i][1] for i in range(n + 1))
                out.append((float(x), float(y)))
            return tuple(out)
        expected_lines = {curve_values(on[min(on)]) for on in edges.values()}
        ops = area_operator(n)
        for path in [f"{name}.msh", f"{name}_22.msh"]:
            m = meshio.read(f"{tmp}/{path}")
            types = sorted({b.type for b in m.cells})
            check(types == sorted([TRI[n], LIN[n]]), f"{path}: cell types {types}")
            groups = {k: (int(v[0]), int(v[1])) for k, v in m.field_data.items()}
            check(groups == expected_groups, f"{path}: physical groups {groups} != {expected_groups}")
            tags = [t for t, d in groups.values()]
            check(len(tags) == len(set(tags)), f"{path}: physical tags repeat across dimensions")
            seen = set()
            for block in m.cells:
                if block.type != TRI[n]: continue
                for cell in block.data:
                    t = tri_keys.get(tuple((float(x), float(y)) for x, y in m.points[cell][:, :2]))
                    check(t is not None, f"{path}: a triangle whose nodes are not the nearest binary64 of the exact ones")
                    check(t not in seen, f"{path}: triangle {t} twice")
                    seen.add(t)
            check(len(seen) == len(tris), f"{path}: {len(seen)} of {len(tris)} triangles")
            lines = sum(len(b.data) for b in m.cells if b.type == LIN[n])
            check(lines == len(edges), f"{path}: {lines} line elements for {len(edges)} curve edges")
            def group_cells(tag, g):
                """The cells of a physical group: by name (4.1: meshio's cell sets), else
                by the element's physical tag (2.2: meshio's gmsh:physical)."""
                if path.endswith("_22.msh"):
                    for b, phys in zip(m.cells, m.cell_data["gmsh:physical"]):
                        yield from b.data[phys == tag]
                else:
                    for ctype, idx in m.cell_sets_dict.get(g, {}).items():
                        data = np.concatenate([b.data for b in m.cells if b.type == ctype])
                        yield from data[idx]
            for g, (tag, dim) in groups.items():
                total = 0.0
                for c in group_cells(tag, g):
                    pts = m.points[c][:, :2]
                    if dim == 1:
                        total += lagrange_line_length(pts)
                        continue
                    t = tri_keys.get(tuple((float(x), float(y)) for x, y in pts))
                    check(t is not None and f"region {tris[t]['region']}" == g, f"{path}: a triangle in '{g}' of another region")
                    total += lagrange_area(pts, ops)
                exact = group_length[g] if dim == 1 else float(region_area[int(g.split()[1])])
                check(abs(total - exact) <= 1e-12, f"{path}: measure of '{g}' {total!r} != exact {exact!r}")
            # line nodes: the nearest binary64 of the exact edge values, Gmsh line order,
            # in the direction of the (lowest-index) curve
            got_lines = {tuple(map(tuple, m.points[cell][:, :2].tolist())) for b in m.cells if b.type == LIN[n] for cell in b.data}
            check(got_lines == expected_lines, f"{path}: line element nodes differ from the exact edges")
            if have_getfem and n <= 4:  # getfem 5.4 knows Gmsh triangles up to order 4
                getfem_check(path, groups, region_area, group_length, regions)
        # Lagrange VTU
        path = f"{name}.vtu"
        v = meshio.read(f"{tmp}/{path}")
        check([b.type for b in v.cells] == ["VTK_LAGRANGE_TRIANGLE"], f"{path}: cell types {[b.type for b in v.cells]}")
        got = set()
        area = {r: 0.0 for r in regions}
        region_data = v.cell_data["region"][0]
        for c, cell in enumerate(v.cells[0].data):
            pts = v.points[cell][:, :2]
            t = tri_keys.get(tuple((float(x), float(y)) for x, y in pts))
            check(t is not None, f"{path}: cell {c} is not the nearest binary64 of an exact element")
            if t is None: continue
            got.add(t)
            check(int(region_data[c]) == tris[t]["region"], f"{path}: region of cell {c}")
            area[tris[t]["region"]] += lagrange_area(pts, ops)
        check(len(got) == len(tris), f"{path}: {len(got)} of {len(tris)} elements")
        for key in ["tag", "region", "sj_lower", "mips_upper"]:
            check(key in v.cell_data, f"{path}: no cell data {key}")
        for r in regions:
            check(abs(area[r] - float(region_area[r])) <= 1e-12, f"{path}: area of region {r}")
        # Bezier VTU: the points are the exact control points, rounded to nearest.
        import xml.etree.ElementTree as ET
        root = ET.parse(f"{tmp}/{name}_bezier.vtu").getroot()
        arrays = {a.get("Name"): a.text.split() for a in root.iter("DataArray")}
        pts = [float(s) for s in arrays["Points"]]  # float(str) is correctly rounded
        xy = set(zip(pts[0::3], pts[1::3]))
        check(xy == {(float(x), float(y)) for x, y in P}, f"{name}_bezier.vtu: points are not the nearest binary64 of the control points")
        check(len(pts) == 3 * len(P), f"{name}_bezier.vtu: {len(pts) // 3} points for {len(P)} control points")
        check(set(arrays["types"]) == {"76"}, f"{name}_bezier.vtu: cell types")

if failures:
    for f in failures[:20]:
        print("FAIL:", f)
    sys.exit(1)
print("solver files ok")
PY
"$py" "$tmp/check.py" "$tmp" "$have_getfem" || fail "checker"
