#!/usr/bin/env python3
"""bench/coarsen_compare.py — element counts and times of `certmesh mesh` without and with
--coarsen (src/pipeline/step3_coarsen.hpp) in one run, every output re-certified; any other
pair of option sets with --base/--variant (e.g. --base "" --variant "--split curvature").

For each dataset kind (bench/datasets, build/bench/gen_dataset) it generates COUNT instances
of CURVES curves (seed SEED) and meshes each one at every setting (mu 5 / rho 0.5 and
mu 50 / rho 0 by default) twice, plain (--base, default --no-coarsen) and with --variant (default --coarsen), one process at a time in the same
loop (so both variants see the same machine load); every mesh is then checked with
`certmesh verify MESH --curves IN --mu M --rho R` (exit 0 required). Extra inputs (--extra
FILE ...) are meshed the same way. Prints a Markdown table: median elements of each variant,
the median per-instance ratio, the same for step 2's bisections (from --stats), the ratio of
summed mesh wall times, and the verify failures. --settings 0 keeps only mu 5 / rho 0.5.

Usage: bench/coarsen_compare.py [--kinds ABCD] [--count 20] [--curves 10] [--seed 1]
                                [--build build] [--out /tmp/coarsen_bench] [--extra FILE ...]
                                [--base OPTS] [--variant OPTS] [--settings 0,1]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

SETTINGS = [("mu 5 / rho 0.5", ["--mu", "5", "--rho", "0.5"]), ("mu 50 / rho 0", ["--mu", "50", "--rho", "0"])]


def mesh(certmesh, inp, out, options):
    t0 = time.monotonic()
    p = subprocess.run([certmesh, "mesh", inp, "-o", out, "--quiet", "--threads", "1", "--stats", out + ".stats"] +
                       options, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall = time.monotonic() - t0
    if p.returncode != 0:
        return None, None, wall, p.stderr.strip().splitlines()[-1:]
    return len(json.load(open(out))["triangles"]), json.load(open(out + ".stats"))["bisections"], wall, None


def verify(certmesh, out, inp, options):
    p = subprocess.run([certmesh, "verify", out, "--curves", inp] + options,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return p.returncode == 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--kinds", default="ABCD")
    ap.add_argument("--count", type=int, default=20)
    ap.add_argument("--curves", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default="/tmp/coarsen_bench")
    ap.add_argument("--extra", nargs="*", default=[])
    ap.add_argument("--base", default="--no-coarsen")
    ap.add_argument("--variant", default="--coarsen")
    ap.add_argument("--settings", default="0,1")
    a = ap.parse_args()
    base_opts, variant_opts = a.base.split(), a.variant.split()
    settings = [SETTINGS[int(i)] for i in a.settings.split(",")]
    certmesh = os.path.join(a.build, "src", "cli", "certmesh")
    groups = []
    for k in a.kinds:
        folder = os.path.join(a.out, "data", k)
        if not os.path.exists(os.path.join(folder, "manifest.txt")):
            subprocess.run([os.path.join(a.build, "bench", "gen_dataset"), k, str(a.count), folder, "--curves",
                            str(a.curves), "--seed", str(a.seed)], check=True, stdout=subprocess.DEVNULL)
        names = [n for n in open(os.path.join(folder, "manifest.txt")).read().split() if n.endswith(".json")]
        groups.append((k, [os.path.join(folder, n) for n in names]))
    for e in a.extra:
        groups.append((os.path.basename(e), [e]))
    print("| input | setting | instances | median elements | median elements, %s | median ratio | "
          "median bisections | median bisections, %s | median ratio | time ratio (sum) | verify failures |"
          % (a.variant, a.variant))
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for label, opts in settings:
        for name, inputs in groups:
            plain, coarse, ratios, t_plain, t_coarse, bad, failed = [], [], [], 0.0, 0.0, 0, 0
            bis0, bis1, bis_ratios = [], [], []
            for inp in inputs:
                base = os.path.join(a.out, "mesh", name + "_" + os.path.basename(inp)[:-5] + "_" + opts[1] + "_" + opts[3])
                os.makedirs(os.path.dirname(base), exist_ok=True)
                n0, b0, w0, err0 = mesh(certmesh, inp, base + ".json", opts + base_opts)
                n1, b1, w1, err1 = mesh(certmesh, inp, base + ".variant.json", opts + variant_opts)
                if n0 is None or n1 is None:
                    failed += 1
                    print("  %s %s: mesh failed: %s / %s" % (inp, label, err0, err1), file=sys.stderr)
                    continue
                bad += not verify(certmesh, base + ".json", inp, opts)
                bad += not verify(certmesh, base + ".variant.json", inp, opts)
                plain.append(n0)
                coarse.append(n1)
                ratios.append(n1 / n0)
                bis0.append(b0)
                bis1.append(b1)
                bis_ratios.append(b1 / b0 if b0 else (1.0 if b1 == 0 else float("inf")))
                t_plain += w0
                t_coarse += w1
            if not plain:
                continue
            print("| %s | %s | %d%s | %g | %g | %.3f | %g | %g | %.3f | %.2f | %d |" % (
                name, label, len(plain), " (%d failed)" % failed if failed else "", statistics.median(plain),
                statistics.median(coarse), statistics.median(ratios), statistics.median(bis0),
                statistics.median(bis1), statistics.median(bis_ratios), t_coarse / t_plain, bad), flush=True)


if __name__ == "__main__":
    main()
