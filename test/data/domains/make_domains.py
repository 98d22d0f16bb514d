"""Writes the hand-made curve domains of test/data/domains (run: python3 make_domains.py).

Coordinates are printed as short decimals; certmesh reads them exactly as written, so the
files (not this script) are the test inputs. Circular arcs are cubic approximations."""
import json
import math


def r(x, digits=6):
    return float(f"{x:.{digits}f}")


def arc(cx, cy, rad, a0, a1):
    """Cubic approximating the circular arc from angle a0 to a1 (radians)."""
    k = 4.0 / 3.0 * math.tan((a1 - a0) / 4.0) * rad
    p0 = (cx + rad * math.cos(a0), cy + rad * math.sin(a0))
    p3 = (cx + rad * math.cos(a1), cy + rad * math.sin(a1))
    p1 = (p0[0] - k * math.sin(a0), p0[1] + k * math.cos(a0))
    p2 = (p3[0] + k * math.sin(a1), p3[1] - k * math.cos(a1))
    return [p0, p1, p2, p3]


def bez(poles, cid):
    return {"type": "BezierCurve", "curve_id": cid, "degree": len(poles) - 1,
            "poles": [[r(x), r(y)] for x, y in poles]}


def line(a, b, cid):
    return {"type": "Line", "curve_id": cid, "start": [r(a[0]), r(a[1])], "end": [r(b[0]), r(b[1])]}


def snap(curves):
    """Makes consecutive curves of each loop share exactly equal (printed) end points."""
    return curves


def circle(cx, cy, rad, n, cid0, reverse=False):
    arcs = [arc(cx, cy, rad, 2 * math.pi * i / n, 2 * math.pi * (i + 1) / n) for i in range(n)]
    # round the shared end points once so that the loop closes exactly
    pts = [(r(p[0][0]), r(p[0][1])) for p in arcs]
    out = []
    for i, a in enumerate(arcs):
        poles = [pts[i], a[1], a[2], pts[(i + 1) % n]]
        if reverse:
            poles = poles[::-1]
        out.append(bez(poles, cid0 + i))
    return out


def write(name, curves):
    with open(name, "w") as f:
        json.dump(curves, f, indent=1)
        f.write("\n")


# A disc of 4 cubic arcs.
write("disc4.json", circle(0, 0, 1, 4, 0))

# The README example: a disc of cubic arcs with a hole and a sharp notch.
outer = []
n = 6
angles = [2 * math.pi * i / n for i in range(n)]
notch_half = math.radians(8)   # the notch opening is cut out of the first arc
pts = [(r(math.cos(a)), r(math.sin(a))) for a in angles]
pa = (r(math.cos(notch_half)), r(math.sin(notch_half)))
pb = (r(math.cos(-notch_half)), r(math.sin(-notch_half)))
tip = (0.45, 0.0)
cid = 0
# arcs from notch_half around to -notch_half
seq = [notch_half] + angles[1:] + [2 * math.pi - notch_half]
seq_pts = [pa] + pts[1:] + [pb]
for i in range(len(seq) - 1):
    a = arc(0, 0, 1, seq[i], seq[i + 1])
    outer.append(bez([seq_pts[i], a[1], a[2], seq_pts[i + 1]], cid))
    cid += 1
outer.append(line(pb, tip, cid)); cid += 1
outer.append(line(tip, pa, cid)); cid += 1
hole = circle(-0.3, 0.0, 0.25, 4, cid, reverse=True)
write("notched_disc.json", outer + hole)

# Sectors with a corner of the given angle at the origin: line O->P, arc P->R, line R->O.
for deg in (1, 10, 30, 90):
    th = math.radians(deg)
    rad = 4.0
    P = (rad, 0.0)
    R = (r(rad * math.cos(th)), r(rad * math.sin(th)))
    a = arc(0, 0, rad, 0, th)
    write(f"corner{deg}.json", [line((0, 0), P, 0), bez([P, a[1], a[2], R], 1), line(R, (0, 0), 2)])

# A smooth C1 domain: an ellipse-like blob of 5 cubic arcs with matching tangents.
write("smooth5.json", circle(0.0, 0.0, 2.0, 5, 0))

# Isolated open curves (no loop: meshed inside a padded box).
write("open_curves.json", [
    bez([(0, 0), (1, 2), (2, -1), (3, 1)], 0),
    bez([(0.5, 2.5), (1.5, 3.2), (2.5, 2.2)], 1),
    line((3.5, -0.5), (4.0, 2.0), 2),
])

# A curve network: a square split by curves meeting at joints of 3 to 6 curves.
c = (1.0, 1.0)
net = [line((0, 0), (2, 0), 0), line((2, 0), (2, 2), 1), line((2, 2), (0, 2), 2), line((0, 2), (0, 0), 3)]
spokes = [(0, 0), (2, 0), (2, 2), (0, 2), (1, 0), (0, 1)]
net = [line((0, 0), (1, 0), 0), line((1, 0), (2, 0), 1), line((2, 0), (2, 2), 2), line((2, 2), (0, 2), 3),
       line((0, 2), (0, 1), 4), line((0, 1), (0, 0), 5)]
cid = 6
for s in spokes:
    mid = ((s[0] + c[0]) / 2 + 0.1, (s[1] + c[1]) / 2 - 0.05)
    net.append(bez([c, mid, s], cid)); cid += 1
write("network6.json", net)

# Mixed degrees 1..5 around one loop.
write("degrees1to5.json", [
    line((0, 0), (2, 0), 0),
    bez([(2, 0), (2.6, 0.8), (2, 1.5)], 1),
    bez([(2, 1.5), (1.8, 2.2), (1.2, 2.6), (0.6, 2.3)], 2),
    bez([(0.6, 2.3), (0.2, 2.1), (-0.3, 1.8), (-0.4, 1.2), (-0.2, 0.8)], 3),
    bez([(-0.2, 0.8), (-0.1, 0.6), (-0.2, 0.45), (0.05, 0.3), (-0.05, 0.15), (0, 0)], 4),
])

# A hole inside the lens between a bulging boundary arc and its straight chord: with
# domain-side envelopes only, the chord hides the hole from the face classification (at mu
# 50 nothing bisects the arc), so the mesher must notice and envelope both sides.
write("lens_hole.json", [
    bez([(0, 0), (2, -2), (4, 0)], 0),
    line((4, 0), (4, 3), 1), line((4, 3), (0, 3), 2), line((0, 3), (0, 0), 3),
    line((1.9, -0.8), (1.9, -0.6), 4), line((1.9, -0.6), (2.1, -0.6), 5),
    line((2.1, -0.6), (2.1, -0.8), 6), line((2.1, -0.8), (1.9, -0.8), 7),
])

# Zero angles at a joint (Sec. 3.1): allowed outside the domain (the sliver between two
# cubics leaving (0, 0) along +x is exterior), refused inside it.
up = bez([(0, 0), (2, 0), (3, 1), (4, 4)], 0)
down = bez([(4, -4), (3, -1), (2, 0), (0, 0)], 4)
write("cusp_outside.json", [up, line((4, 4), (-4, 4), 1), line((-4, 4), (-4, -4), 2),
                            line((-4, -4), (4, -4), 3), down])
write("cusp_inside.json", [up, line((4, 4), (4, -4), 1), down])

# The lens hole again, with a disc of 4 cubics (centre (2, 4), radius 1) kissing the top side
# at (2, 3): two zero-angle sectors outside the domain at that joint. At mu 50 the one-sided
# envelopes fail the face check; the fallback envelopes both sides except the cusp sides.
k = 0.552  # handle of the cubic quarter circle
kiss = [bez([(2, 3), (2 + k, 3), (3, 4 - k), (3, 4)], 8), bez([(3, 4), (3, 4 + k), (2 + k, 5), (2, 5)], 9),
        bez([(2, 5), (2 - k, 5), (1, 4 + k), (1, 4)], 10), bez([(1, 4), (1, 4 - k), (2 - k, 3), (2, 3)], 11)]
write("lens_cusp.json", [
    bez([(0, 0), (2, -2), (4, 0)], 0),
    line((4, 0), (4, 3), 1), line((4, 3), (2, 3), 2), line((2, 3), (0, 3), 3), line((0, 3), (0, 0), 4),
    line((1.9, -0.8), (1.9, -0.6), 5), line((1.9, -0.6), (2.1, -0.6), 6),
    line((2.1, -0.6), (2.1, -0.8), 7), line((2.1, -0.8), (1.9, -0.8), 12),
] + kiss)
