"""bench/run_paper_report.py — the tables and pictures of bench/run_paper (see there).

Times come from the batch rows (pipeline::StepTimes, integer milliseconds per instance) and
are averaged over the instances that were meshed; the paper's Table 2 has the same rows
(its 2a-d includes the outer angles, ours 2a-d + 2b; its total is steps 1-3). Histograms use
the certified per-element bounds of `certmesh verify --json`: lower bounds of the scaled
Jacobian, upper bounds of MIPS (true values lie on the good side of each).
"""
import math
import os
from fractions import Fraction

# The paper's Table 2 (dataset A, seconds per instance, 1000 instances).
PAPER_TABLE2 = {"4": [0.1, 91.4, 24.6, 5.4, 121.5], "4.5": [0.1, 16.9, 29.4, 1.3, 47.7],
                "5": [0.1, 8.7, 5.7, 0.8, 15.3], "10": [0.1, 0.7, 2.4, 0.2, 3.4],
                "20": [0.1, 0.3, 2.2, 0.1, 2.7], "50": [0.1, 0.1, 2.4, 0.1, 2.7]}
PAPER_TABLE1 = {10: (20.8, 4.0), 100: (411.3, 61.7), 1000: (6010.6, 400.7)}  # (AABB tree, CDT) ms
STEPS = [("3.1 prep", ["validate"]), ("1", ["1"]), ("2a-d", ["2a_d", "2b"]), ("2e", ["2e"]),
         ("3", ["3_cdt", "3_refine"]), ("4", ["4_warp"]), ("total", ["total"])]
COLORS = {"corner": "#d62728", "curve": "#1f77b4", "free": "#2ca02c"}


def meshed(rows):
    return [r for r in rows if r["exit"] == 0]


def mean(values):
    values = list(values)
    return sum(values) / len(values) if values else float("nan")


def seconds(x):
    return "-" if math.isnan(x) else "%.3f" % (x / 1000.0)


def step_means(rows):
    ok = meshed(rows)
    out = {name: mean(sum(r["timings"][k] for k in keys) for r in ok) for name, keys in STEPS}
    out["1-3"] = mean(sum(r["timings"][k] for k in ("1", "2a_d", "2b", "2e", "3_cdt", "3_refine")) for r in ok)
    return out


def table2(kind, runs, labels):
    heads = [runs[l]["mu"] if l.startswith("mu-") else "rho " + runs[l]["rho"] for l in labels]
    lines = ["| step (s per instance) | " + " | ".join(heads) + " |", "|---" * (len(labels) + 1) + "|"]
    means = [step_means(runs[l]["rows"]) for l in labels]
    for name in [s for s, _ in STEPS] + ["1-3"]:
        label = "1-3 (the paper's total)" if name == "1-3" else name
        lines.append("| %s | %s |" % (label, " | ".join(seconds(m[name]) for m in means)))
    lines.append("| meshed / instances | %s |" % " | ".join(
        "%d / %d" % (len(meshed(runs[l]["rows"])), len(runs[l]["rows"])) for l in labels))
    return "\n".join(lines)


def guarantees(runs):
    """Markdown lines: per run, the instances whose row bounds break the requested ones."""
    parts, details = [], []
    for label, run in runs.items():
        bad = run.get("violations", [])
        parts.append("%s: %d meshed, %d beyond" % (label, len(meshed(run["rows"])), len(bad)))
        for v in bad:
            details.append("- %s, %s: the mesher's certificate says min sj >= %s, max MIPS away from sharp corners <= %s "
                           "(%.4g); `certmesh verify --mu %s --rho %s`: %s (its bounds: min sj >= %s, max MIPS <= %s)"
                           % (label, v["name"], v["min_sj"], v["max_mips"], float(Fraction(v["max_mips"] or 0)), run["mu"],
                              run["rho"], "PASS" if v["verify_pass"] else "FAIL", short(v["verify_min_sj"]),
                              short(v["verify_max_mips"])))
    return ["Guarantees (the certified bounds of each row against the requested ones): " + "; ".join(parts) + "."] + details


def short(x):
    return "-" if x is None else "%.6g" % float(Fraction(x))


def fig18_numbers(runs, labels):
    pts = []
    for l in labels:
        ok = meshed(runs[l]["rows"])
        pts.append((runs[l]["mu"], mean(r["curve_envelopes"] + r["corner_envelopes"] for r in ok),
                    mean(r["curve"] + r["corner"] for r in ok), mean(r["elements"] for r in ok)))
    return pts


# ---- SVG ------------------------------------------------------------------------------

def svg_histogram(path, title, labels, series, bound_at=None, bound_label=""):
    """Grouped bars, log-scale counts. series: [(name, color, counts per bin)]."""
    W, H, L, R, T, B = 900, 360, 60, 20, 40, 70
    top = max([c for _, _, cs in series for c in cs] + [1])
    decades = max(1, math.ceil(math.log10(top + 1)))
    pw, ph = W - L - R, H - T - B
    bw = pw / len(labels)
    base = math.log10(0.5)  # a count of 1 still shows as a bar

    def y(c):
        return T + ph - ph * (math.log10(c) - base) / (decades - base) if c > 0 else T + ph
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="11">' % (W, H),
           '<rect width="100%" height="100%" fill="white"/>',
           '<text x="%d" y="20" font-size="14">%s</text>' % (L, title)]
    for d in range(decades + 1):
        yy = T + ph - ph * (d - base) / (decades - base)
        out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (L, yy, W - R, yy))
        out.append('<text x="%d" y="%.1f" text-anchor="end">%s</text>' % (L - 4, yy + 4, "1e%d" % d if d > 3 else 10 ** d))
    for s, (name, color, counts) in enumerate(series):
        for b, c in enumerate(counts):
            if c > 0:
                x = L + b * bw + s * bw / len(series)
                out.append('<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" fill="%s"/>' % (x, y(c), bw / len(series), T + ph - y(c), color))
        out.append('<rect x="%d" y="%d" width="10" height="10" fill="%s"/><text x="%d" y="%d">%s</text>' % (W - R - 120, T + 14 * s, color, W - R - 105, T + 14 * s + 9, name))
    step = max(1, len(labels) // 20)
    for b in range(0, len(labels), step):
        out.append('<text x="%.1f" y="%d" text-anchor="end" transform="rotate(-60 %.1f %d)">%s</text>' % (L + b * bw + bw / 2, T + ph + 12, L + b * bw + bw / 2, T + ph + 12, labels[b]))
    if bound_at is not None:
        x = L + bound_at * bw
        out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="black" stroke-dasharray="4 3"/>' % (x, T, x, T + ph))
        out.append('<text x="%.1f" y="%d">%s</text>' % (x + 3, T + 10, bound_label))
    out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (L, T + ph, W - R, T + ph))
    out.append("</svg>")
    open(path, "w").write("\n".join(out))


def svg_lines(path, title, xlabels, series):
    """Log-scale y, categorical x. series: [(name, color, values)]."""
    W, H, L, R, T, B = 640, 360, 70, 170, 40, 50
    vals = [v for _, _, vs in series for v in vs if v > 0 and not math.isnan(v)] or [1]
    lo, hi = math.floor(math.log10(min(vals))), math.ceil(math.log10(max(vals)))
    hi = max(hi, lo + 1)
    pw, ph = W - L - R, H - T - B
    def xy(i, v):
        return L + pw * i / max(1, len(xlabels) - 1), T + ph - ph * (math.log10(v) - lo) / (hi - lo)
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="11">' % (W, H),
           '<rect width="100%" height="100%" fill="white"/>', '<text x="%d" y="20" font-size="14">%s</text>' % (L, title)]
    for d in range(lo, hi + 1):
        _, yy = xy(0, 10 ** d)
        out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/><text x="%d" y="%.1f" text-anchor="end">%g</text>' % (L, yy, L + pw, yy, L - 4, yy + 4, 10 ** d))
    for i, lab in enumerate(xlabels):
        x, _ = xy(i, 10 ** lo)
        out.append('<text x="%.1f" y="%d" text-anchor="middle">mu %s</text>' % (x, T + ph + 18, lab))
    for s, (name, color, vs) in enumerate(series):
        pts = [xy(i, v) for i, v in enumerate(vs) if v > 0 and not math.isnan(v)]
        out.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>' % (color, " ".join("%.1f,%.1f" % p for p in pts)))
        out += ['<circle cx="%.1f" cy="%.1f" r="3" fill="%s"/>' % (p[0], p[1], color) for p in pts]
        out.append('<rect x="%d" y="%d" width="10" height="10" fill="%s"/><text x="%d" y="%d">%s</text>' % (L + pw + 15, T + 16 * s, color, L + pw + 30, T + 16 * s + 9, name))
    out.append("</svg>")
    open(path, "w").write("\n".join(out))


def histograms(out, kind, verify):
    """Figs. 16 and 17 for one kind; returns the counts for the report."""
    notes = []
    if "rho-0.5" in verify:
        bins = 40
        counts = {t: [0] * bins for t in ("curve", "corner")}
        for inst in verify["rho-0.5"]:
            for tag, sj, _ in inst["elements"]:
                if tag in counts:
                    counts[tag][min(bins - 1, max(0, int(float(Fraction(sj)) * bins)))] += 1
        labels = ["%.3f" % (b / bins) for b in range(bins)]
        svg_histogram(os.path.join(out, "fig16_sj_%s.svg" % kind),
                      "Fig. 16 analogue, dataset %s: scaled Jacobian (certified lower bounds) of curved triangles, rho = 0.5" % kind,
                      labels, [(t, COLORS[t], counts[t]) for t in ("curve", "corner")], bins // 2, "rho = 0.5")
        low = sum(counts[t][b] for t in counts for b in range(bins // 2))
        notes.append("scaled Jacobian below 0.5: %d curved triangles" % low)
    if "mu-5" in verify:
        width, top = Fraction(1, 4), 10
        n = int((top - 2) / width)
        labels = ["%g" % (2 + float(width) * b) for b in range(n)] + [">= %d" % top, "uncertified"]
        counts = {t: [0] * (n + 2) for t in ("corner", "curve", "free")}
        above = {t: 0 for t in counts}
        for inst in verify["mu-5"]:
            for tag, _, mips in inst["elements"]:
                if tag not in counts:
                    continue
                if mips is None:
                    counts[tag][n + 1] += 1
                    above[tag] += 1
                    continue
                m = Fraction(mips)
                counts[tag][n if m >= top else max(0, int((m - 2) / width))] += 1
                above[tag] += m > 5
        svg_histogram(os.path.join(out, "fig17_mips_%s.svg" % kind),
                      "Fig. 17 analogue, dataset %s: MIPS (certified upper bounds), mu = 5" % kind,
                      labels, [(t, COLORS[t], counts[t]) for t in ("corner", "curve", "free")], 12, "mu = 5")
        notes.append("MIPS bound above 5: corner %d, curve %d, free %d triangles" % (above["corner"], above["curve"], above["free"]))
    return notes


def write_all(out, results, mu_series, rho_series, mu_unbounded):
    a = results["args"]
    md = ["# Sec. 6 evaluation on generated datasets (bench/run_paper)", "",
          "Datasets: gen_dataset kinds %s, %d instances of %s curves each, seed %d%s; `certmesh batch -j %d`. "
          "mu series with rho = 0; rho series with mu = %s (the paper's \"mu unbounded\"). Times: average over "
          "the meshed instances, seconds, wall clock of each step (pipeline::StepTimes)."
          % (a["kinds"], a["count"], a["curves"], a["seed"], ", 17-digit coordinates" if a["digits17"] else "",
             a["jobs"], mu_unbounded), ""]
    mu_labels = ["mu-" + m for m in mu_series]
    rho_labels = ["rho-" + r for r in rho_series]
    failures = []
    for kind, per in results["kinds"].items():
        runs = per["runs"]
        md += ["## Dataset %s" % kind, "", "Table 2 analogue (mu series, rho 0):", "", table2(kind, runs, mu_labels), "",
               "rho series (mu %s):" % mu_unbounded, "", table2(kind, runs, rho_labels), ""]
        if kind == "A":
            md += ["The paper's Table 2 (dataset A, 1000 instances, seconds):", "",
                   "| step | " + " | ".join(mu_series) + " |", "|---" * (len(mu_series) + 1) + "|"]
            for i, name in enumerate(["1", "2a-d", "2e", "3", "total"]):
                md.append("| %s | %s |" % (name, " | ".join("%.1f" % PAPER_TABLE2[m][i] for m in mu_series)))
            md.append("")
        pts = fig18_numbers(runs, mu_labels)
        md += ["Fig. 18 analogue (averages per instance; picture fig18_%s.svg):" % kind, "",
               "| mu | envelopes (curve + corner) | elements in envelopes | output triangles |", "|---|---|---|---|"]
        md += ["| %s | %.1f | %.1f | %.1f |" % p for p in pts]
        svg_lines(os.path.join(out, "fig18_%s.svg" % kind), "Fig. 18 analogue, dataset %s" % kind, [p[0] for p in pts],
                  [("envelopes", "#9467bd", [p[1] for p in pts]), ("in envelopes", "#1f77b4", [p[2] for p in pts]),
                   ("all triangles", "#2ca02c", [p[3] for p in pts])])
        md += [""] + guarantees(runs) + [""]
        for label, insts in per["verify"].items():
            passed = sum(1 for i in insts if i["pass"])
            md.append("`certmesh verify --curves` on the %s meshes: %d of %d PASS." % (label, passed, len(insts)))
        notes = histograms(out, kind, per["verify"])
        md += ["", "Histograms fig16_sj_%s.svg, fig17_mips_%s.svg: %s." % (kind, kind, "; ".join(notes)), ""]
        if per["rule_refusals"]:
            md += ["The generator's check says the default nesting rule refuses %d of the instances (a face nested "
                   "in a hole, see bench/datasets/datasets.hpp); they appear as failures below." % len(per["rule_refusals"]), ""]
        prefix = os.path.join(out, "data", kind) + os.sep
        for label, run in runs.items():
            for r in run["rows"]:
                if r["exit"] != 0:
                    failures.append((kind, r["name"], r["exit"], r["message"].split("\n")[0].replace(prefix, ""), label))
    md += ["## Failed instances", ""]
    if not failures:
        md.append("None.")
    else:
        # one line per instance and reason, with the runs it failed in
        grouped = {}
        for k, n, e, m, label in failures:
            grouped.setdefault((k, n, e, m), []).append(label)
        md += ["| dataset | instance | exit | reason | runs |", "|---|---|---|---|---|"]
        md += ["| %s | %s | %d | %s | %s |" % (k, n, e, m.replace("|", "/"), "all %d" % len(ls) if len(ls) == len(mu_labels) + len(rho_labels) else ", ".join(ls))
               for (k, n, e, m), ls in sorted(grouped.items())]
    if "table1" in results:
        md += ["", "## Table 1 analogue: step 2e (ms)", "",
               "bench_disjoint on dataset-A instances of 10, 100 and 1,000 curves (mu 5, rho 0): our step 2e in the loop "
               "(all passes), and one full pass on the final envelope triangles by ours (grids of boxes) and by a plain "
               "all-pairs bounding-box method with the same exact tests.", "",
               "| curves | envelope triangles | ours in loop | ours, one pass | all pairs, one pass | paper: AABB tree | paper: CDT |",
               "|---|---|---|---|---|---|---|"]
        for r in results["table1"]:
            if "refused" in r:
                md.append("| %s | | | | | | |" % r["refused"])
                continue
            paper = PAPER_TABLE1.get(r["curves"], ("", ""))
            md.append("| %d | %d | %.1f | %.1f | %.1f | %s | %s |" % (r["curves"], r["triangles"], r["in_loop_ms"], r["ours_ms"],
                                                                    r["plain_ms"], paper[0], paper[1]))
    open(os.path.join(out, "summary.md"), "w").write("\n".join(md) + "\n")
