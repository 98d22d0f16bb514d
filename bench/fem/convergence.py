#!/usr/bin/env python3
"""Convergence study on certmesh meshes (bench/fem; not part of CI).

Domain: bench/fem/disc_cubic.json, a disc bounded by four cubic Bezier arcs (the exact
domain is that polynomial disc, not the circle). Poisson problem -lap u = f with the
manufactured solution u = exp(x) sin(2y), defined everywhere, so f = 3 exp(x) sin(2y) and
the Dirichlet data g = u on the boundary (interpolated at the Lagrange nodes).

Meshes:
  certmesh mesh --max-edge H for H = H0, H0/2, H0/4, H0/8 (size control, certified);
  certmesh mesh --refine K for K = 0..KMAX (exact 1-to-4 splits of the default graded mesh);
  gmsh -2 -order N -clmax H on bench/fem/disc_cubic.geo (the same Bezier arcs), no
  high-order optimisation, for errors per degree of freedom.
Solver: getfem (python3-getfem), classical P_k Lagrange elements on the file's geometric
transformation. certmesh meshes are written at order 3 (the order of the curves, so the
boundary is the exact cubic): P3 is isoparametric, P2 on them is subparametric in the
geometry (exact boundary). gmsh's order-2 meshes approximate the arcs by quadratics
(isoparametric P2), its order-3 meshes interpolate them (isoparametric P3).
Printed: L2 and H1-seminorm errors, observed rates (log2 of successive ratios; for the
gmsh series, per sqrt(dof)), dofs and elements. Markdown tables, for bench/README.md.

Second study, the true unit disc (README "Rational curves"): -lap u = f with
u = (1 - x^2 - y^2) exp(x), so u = 0 on the circle, f = exp(x) (x^2 + y^2 + 4x + 3), and the
Dirichlet data is 0 at every boundary node, as an analyst poses it. Meshes: certmesh of
test/data/rational/unit_disc.json (4 rational quadratic arcs: the exact circle; order 3, the
MSH Lagrange nodes interpolate it) against certmesh of disc_cubic.json (4 cubic arcs,
|r - 1| <= 2.7e-4: the boundary condition is imposed on the wrong curve, so the error stalls
near that distance), both --order 3 --max-edge H; and the rational arcs at --order 2, where
the mesh's own quadratic rational elements carry the circle (isoparametric P2).

Usage: /usr/bin/python3 bench/fem/convergence.py [--certmesh build/src/cli/certmesh] [--h0 0.4]
       [--kmax 4] [--only true-disc]
Skips (exit 0, with a message) when getfem or gmsh is absent.
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


class Problem:
    """A manufactured solution: u and its gradient as getfem expressions, f = -lap u, and
    the Dirichlet data at the boundary nodes (u itself, or 0 on the true circle)."""

    def __init__(self, u, grad_u, f, data):
        self.u, self.grad_u, self.f, self.data = u, grad_u, f, data


SMOOTH = Problem("exp(X(1))*sin(2*X(2))", "[exp(X(1))*sin(2*X(2)); 2*exp(X(1))*cos(2*X(2))]",
                 "3*exp(X(1))*sin(2*X(2))", lambda x, y, np: np.exp(x) * np.sin(2 * y))
TRUE_DISC = Problem("(1-X(1)*X(1)-X(2)*X(2))*exp(X(1))",
                    "[(1-X(1)*X(1)-X(2)*X(2)-2*X(1))*exp(X(1)); -2*X(2)*exp(X(1))]",
                    "(X(1)*X(1)+X(2)*X(2)+4*X(1)+3)*exp(X(1))", lambda x, y, np: 0 * x)


def solve(gf, np, path, k, problem=SMOOTH):
    """L2 and H1-seminorm errors of P_k on the mesh file, its dofs and elements."""
    m = gf.Mesh('import', 'gmsh', path)
    mf = gf.MeshFem(m, 1)
    mf.set_classical_fem(k)
    mim = gf.MeshIm(m, gf.Integ('IM_TRIANGLE(13)'))
    boundary = 1000
    m.set_region(boundary, m.outer_faces())
    md = gf.Model('real')
    md.add_fem_variable('u', mf)
    md.add_Laplacian_brick(mim, 'u')
    md.add_source_term_generic_assembly_brick(mim, problem.f + '*Test_u')
    xy = mf.basic_dof_nodes()
    md.add_initialized_fem_data('g', mf, problem.data(xy[0], xy[1], np))
    md.add_Dirichlet_condition_with_multipliers(mim, 'u', mf, boundary, 'g')
    md.solve()
    l2 = math.sqrt(gf.asm_generic(mim, 0, f'sqr(u - {problem.u})', -1, md))
    h1 = math.sqrt(gf.asm_generic(mim, 0, f'Norm_sqr(Grad_u - {problem.grad_u})', -1, md))
    return l2, h1, mf.nbdof(), m.nbcvs()


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stdout[-500:]}{r.stderr[-500:]}")


def rate(e0, e1, ratio):
    return math.log(e0 / e1) / math.log(ratio) if e0 > 0 and e1 > 0 else float('nan')


def table(title, label, rows, per_dof=False):
    """rows: (label value, {k: (l2, h1, dofs, elements)}), successive meshes."""
    print(f"\n{title}\n")
    ks = sorted(rows[0][1])
    head = f"| {label} | elements |" + "".join(f" P{k} dofs | P{k} L2 | rate | P{k} H1 | rate |" for k in ks)
    print(head)
    print("|" + "---|" * (2 + 5 * len(ks)))
    for i, (lab, res) in enumerate(rows):
        cells = [str(lab), str(res[ks[0]][3])]
        for k in ks:
            l2, h1, dofs, _ = res[k]
            if i == 0:
                r2 = r1 = "-"
            else:
                p = rows[i - 1][1][k]
                ratio = math.sqrt(dofs / p[2]) if per_dof else 2.0
                r2, r1 = f"{rate(p[0], l2, ratio):.2f}", f"{rate(p[1], h1, ratio):.2f}"
            cells += [str(dofs), f"{l2:.3e}", r2, f"{h1:.3e}", r1]
        print("| " + " | ".join(cells) + " |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--certmesh", default=os.path.join(ROOT, "build", "src", "cli", "certmesh"))
    ap.add_argument("--h0", type=float, default=0.4)
    ap.add_argument("--kmax", type=int, default=4)
    ap.add_argument("--only", choices=["true-disc"], help="run only the true-disc study")
    args = ap.parse_args()
    try:
        import numpy as np
        import getfem as gf
    except ImportError:
        print("skip: getfem (Debian python3-getfem) is not available to this python3")
        return 0
    gf.util_trace_level(0)
    gf.util_warning_level(0)
    have_gmsh = subprocess.run(["sh", "-c", "command -v gmsh"], capture_output=True).returncode == 0
    disc = os.path.join(HERE, "disc_cubic.json")
    geo = os.path.join(HERE, "disc_cubic.geo")
    t_start = time.time()
    hs = [args.h0 / 2 ** j for j in range(4)]
    with tempfile.TemporaryDirectory() as tmp:
        circle = os.path.join(ROOT, "test", "data", "rational", "unit_disc.json")
        for name, src in (("rational arcs (the exact circle)", circle), ("cubic arcs", disc)):
            rows = []
            for h in hs:
                out = os.path.join(tmp, f"true_{os.path.basename(src)}_{h}.msh")
                run([args.certmesh, "mesh", src, "--order", "3", "--max-edge", repr(h), "--quiet", "-o", out])
                rows.append((f"{h:g}", {k: solve(gf, np, out, k, TRUE_DISC) for k in (2, 3)}))
            table(f"true unit disc, u = 0 on the boundary nodes: certmesh --max-edge H, {name}", "H", rows)
        rows = []
        for h in hs:
            out = os.path.join(tmp, f"true_order2_{h}.msh")
            run([args.certmesh, "mesh", circle, "--order", "2", "--max-edge", repr(h), "--quiet", "-o", out])
            rows.append((f"{h:g}", {2: solve(gf, np, out, 2, TRUE_DISC)}))
        table("true unit disc: certmesh --order 2 --max-edge H, rational arcs (isoparametric P2)", "H", rows)
        if args.only == "true-disc":
            print(f"\ntotal {time.time() - t_start:.0f} s")
            return 0
        rows = []
        for h in hs:
            out = os.path.join(tmp, f"edge_{h}.msh")
            run([args.certmesh, "mesh", disc, "--order", "3", "--max-edge", repr(h), "--quiet", "-o", out])
            rows.append((f"{h:g}", {k: solve(gf, np, out, k) for k in (2, 3)}))
        table("certmesh --max-edge H (order-3 geometry)", "H", rows)
        rows = []
        for k_ref in range(args.kmax + 1):
            out = os.path.join(tmp, f"refine_{k_ref}.msh")
            run([args.certmesh, "mesh", disc, "--order", "3", "--refine", str(k_ref), "--quiet", "-o", out])
            rows.append((str(k_ref), {k: solve(gf, np, out, k) for k in (2, 3)}))
        table("certmesh --refine K (order-3 geometry)", "K", rows)
        if not have_gmsh:
            print("\nskip: gmsh not installed: no gmsh -order 2/3 comparison")
        else:
            for n in (2, 3):
                rows = []
                for h in hs:
                    out = os.path.join(tmp, f"gmsh{n}_{h}.msh")
                    run(["gmsh", "-2", "-order", str(n), "-clmax", repr(h), geo, "-o", out])
                    rows.append((f"{h:g}", {n: solve(gf, np, out, n)}))
                table(f"gmsh -2 -order {n} -clmax H (rates per sqrt(dof))", "H", rows, per_dof=True)
    print(f"\ntotal {time.time() - t_start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
