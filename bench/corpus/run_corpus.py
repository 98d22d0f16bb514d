#!/usr/bin/python3
"""Corpus bench: real drawings nobody here wrote, meshed and verified one by one.

Inputs (Debian packages, installed by hand: fonts-dejavu-core fonts-urw-base35 fonts-cantarell
adwaita-icon-theme python3-fonttools):
  - every glyph of A-Z a-z 0-9 & @ % $ ? ß § ¶ of each font file of fonts-dejavu-core,
    fonts-urw-base35 (OpenType) and fonts-cantarell, as one SVG path per glyph (font units,
    nonzero fill as in the fonts; TrueType quadratics and CFF cubics as written);
  - the SVG icons of adwaita-icon-theme: every k-th of the sorted scalable/ files
    (--icons N picks N of them, deterministically).
Each input: `certmesh mesh IN.svg -o OUT.json --arcs-to-cubics --repair-handles --time-limit T
--quiet`, then on exit 0 `certmesh verify OUT.json --curves IN.svg --arcs-to-cubics
--repair-handles`. One process at a time (the machine is shared). Results: one JSON line per
input in OUT_DIR/results.jsonl, a summary on stdout (meshed / refused by reason / failed,
median and p90 wall times).

    /usr/bin/python3 bench/corpus/run_corpus.py --certmesh build/src/cli/certmesh --out /tmp/corpus
"""
import argparse
import glob
import json
import os
import re
import statistics
import subprocess
import sys
import time

CHARS = [chr(c) for c in range(ord('A'), ord('Z') + 1)] + [chr(c) for c in range(ord('a'), ord('z') + 1)] + \
        [chr(c) for c in range(ord('0'), ord('9') + 1)] + list('&@%$?ß§¶')

FONT_GLOBS = {
    'fonts-dejavu-core': '/usr/share/fonts/truetype/dejavu/*.ttf',
    'fonts-urw-base35': '/usr/share/fonts/opentype/urw-base35/*.otf',
    'fonts-cantarell': '/usr/share/fonts/opentype/cantarell/*.otf',
}
ICON_GLOB = '/usr/share/icons/Adwaita/scalable*/**/*.svg'


def glyph_svgs(font_path, out_dir):
    """Writes one SVG per glyph of CHARS; returns [(name, path)] (glyphs without outline skipped)."""
    from fontTools.pens.svgPathPen import SVGPathPen
    from fontTools.ttLib import TTFont
    font = TTFont(font_path)
    cmap = font.getBestCmap()
    glyphs = font.getGlyphSet()
    base = os.path.splitext(os.path.basename(font_path))[0]
    out = []
    for ch in CHARS:
        name = cmap.get(ord(ch))
        if name is None:
            continue
        pen = SVGPathPen(glyphs)
        glyphs[name].draw(pen)
        d = pen.getCommands()
        if not d:
            continue
        path = os.path.join(out_dir, '%s_U%04X.svg' % (base, ord(ch)))
        with open(path, 'w') as f:
            f.write('<svg xmlns="http://www.w3.org/2000/svg">\n<path fill-rule="nonzero" d="%s"/>\n</svg>\n' % d)
        out.append(('%s %s' % (base, ch), path))
    return out


def icon_sample(count):
    icons = sorted(glob.glob(ICON_GLOB, recursive=True))
    if count <= 0 or count >= len(icons):
        return icons
    step = len(icons) / count
    return [icons[int(k * step)] for k in range(count)]


def reason_of(stderr):
    """A short refusal reason from certmesh's error line (numbers and names stripped)."""
    line = next((l for l in stderr.splitlines() if 'error:' in l or 'limit reached' in l), stderr.strip()[:200])
    line = line.split('error:', 1)[-1].split('limit reached:', 1)[-1]
    rules = [
        ('come within about', 'gap below 2^-20 of the size'),
        ('same tangent, an end of one on the other', 'partly coincident curves'),
        ('intersect other than at shared end points', 'curved crossing'),
        ('intersects itself', 'self-intersecting curve'),
        ('self-intersection undecided', 'self-intersection undecided'),
        ('meet at a zero angle', 'zero angle at a joint'),
        ('form a zero angle', 'zero angle inside the domain'),
        ('come too close to decide', 'too close to decide'),
        ('overlap (duplicate', 'overlapping curves'),
        ('not regular', 'not regular'),
        ('regularity could not be certified', 'regularity undecided'),
        ('no closed domain', 'no closed domain'),
        ('no curves', 'no curves'),
        ('--time-limit', 'time limit'),
        ('--max-elements', 'element limit'),
        ('--max-bisections', 'bisection limit'),
        ('--max-bits', 'bit limit'),
        ('no handle offset', 'handle repair failed'),
        ('lie outside the domain', 'curves outside the domain'),
        ('lies outside the domain', 'curves outside the domain'),
    ]
    for key, reason in rules:
        if key in line:
            return reason
    return re.sub(r'[0-9.e()/,-]+', '#', line.strip())[:120]


def run_one(certmesh, name, src, out_dir, time_limit):
    out = os.path.join(out_dir, 'mesh', re.sub(r'[^A-Za-z0-9_.-]', '_', name) + '.json')
    flags = ['--arcs-to-cubics', '--repair-handles']
    t0 = time.monotonic()
    p = subprocess.run([certmesh, 'mesh', src, '-o', out, '--time-limit', str(time_limit), '--quiet'] + flags,
                       capture_output=True, text=True, timeout=time_limit + 60)
    seconds = time.monotonic() - t0
    rec = {'name': name, 'input': src, 'mesh_rc': p.returncode, 'seconds': round(seconds, 3)}
    if p.returncode == 0:
        v = subprocess.run([certmesh, 'verify', out, '--curves', src] + flags, capture_output=True, text=True,
                           timeout=600)
        rec['verify_rc'] = v.returncode
        rec['outcome'] = 'meshed' if v.returncode == 0 else 'verify failed'
        if v.returncode != 0:
            rec['message'] = (v.stdout + v.stderr)[-2000:]
        os.remove(out)
    else:
        rec['outcome'] = {2: 'refused', 3: 'limit'}.get(p.returncode, 'failed')
        rec['reason'] = reason_of(p.stderr)
        rec['message'] = p.stderr.strip()[-2000:]
    return rec


def percentile(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(q * len(xs)))] if xs else None


def summary(records, title):
    lines = ['%s: %d inputs' % (title, len(records))]
    by = {}
    for r in records:
        by.setdefault(r['outcome'], []).append(r)
    for outcome in ('meshed', 'refused', 'limit', 'verify failed', 'failed'):
        rs = by.get(outcome, [])
        lines.append('  %-13s %5d (%.1f%%)' % (outcome, len(rs), 100.0 * len(rs) / max(1, len(records))))
        if outcome in ('refused', 'limit'):
            reasons = {}
            for r in rs:
                reasons[r['reason']] = reasons.get(r['reason'], 0) + 1
            for reason, n in sorted(reasons.items(), key=lambda kv: -kv[1]):
                lines.append('      %5d  %s' % (n, reason))
    meshed = [r['seconds'] for r in by.get('meshed', [])]
    if meshed:
        lines.append('  mesh wall time of the meshed: median %.2f s, p90 %.2f s, max %.2f s' %
                     (statistics.median(meshed), percentile(meshed, 0.9), max(meshed)))
    return '\n'.join(lines)


def print_summaries(records):
    for group, recs in records.items():
        print(summary(recs, group))
    fonts = [r for g, rs in records.items() if g.startswith('fonts') for r in rs]
    if fonts:
        print(summary(fonts, 'all glyphs'))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--certmesh', default='build/src/cli/certmesh')
    ap.add_argument('--out', default='/tmp/certmesh-corpus')
    ap.add_argument('--time-limit', type=int, default=30)
    ap.add_argument('--icons', type=int, default=200, help='how many icons (0: all)')
    ap.add_argument('--fonts', default='all', help="'all', or 'regular': only faces named *Regular*/*Roman*/Book "
                                                   "and DejaVuSans.ttf/DejaVuSerif.ttf")
    ap.add_argument('--no-fonts', action='store_true')
    ap.add_argument('--no-icons', action='store_true')
    ap.add_argument('--summarize', metavar='RESULTS.jsonl', help='only print the summary of an earlier run')
    args = ap.parse_args()
    if args.summarize:
        records = {}
        with open(args.summarize) as f:
            for line in f:
                rec = json.loads(line)
                if rec['outcome'] in ('refused', 'limit'):
                    rec['reason'] = reason_of(rec['message'])
                records.setdefault(rec['set'], []).append(rec)
        print_summaries(records)
        return
    try:
        import fontTools  # noqa: F401
    except ImportError:
        sys.exit('python3-fonttools is not installed for this python (apt-get install python3-fonttools; run /usr/bin/python3)')
    os.makedirs(os.path.join(args.out, 'glyphs'), exist_ok=True)
    os.makedirs(os.path.join(args.out, 'mesh'), exist_ok=True)
    jobs = []  # (set, name, path)
    if not args.no_fonts:
        for package, pattern in FONT_GLOBS.items():
            files = sorted(glob.glob(pattern))
            if not files:
                print('missing: %s (apt-get install %s)' % (pattern, package), file=sys.stderr)
            if args.fonts == 'regular':
                files = [f for f in files if re.search(r'Regular|Roman|Book|DejaVu(Sans|Serif)\.ttf', f)]
            for f in files:
                jobs += [(package, n, p) for n, p in glyph_svgs(f, os.path.join(args.out, 'glyphs'))]
    if not args.no_icons:
        jobs += [('adwaita-icon-theme', os.path.relpath(p, '/usr/share/icons/Adwaita'), p)
                 for p in icon_sample(args.icons)]
    results = os.path.join(args.out, 'results.jsonl')
    records = {}
    start = time.monotonic()
    with open(results, 'w') as log:
        for k, (group, name, path) in enumerate(jobs):
            rec = run_one(args.certmesh, name, path, args.out, args.time_limit)
            rec['set'] = group
            records.setdefault(group, []).append(rec)
            log.write(json.dumps(rec, ensure_ascii=False) + '\n')
            log.flush()
            if (k + 1) % 50 == 0:
                print('.. %d / %d inputs, %.0f s' % (k + 1, len(jobs), time.monotonic() - start), file=sys.stderr)
    print_summaries(records)
    print('total wall time %.0f s; results in %s' % (time.monotonic() - start, results))


if __name__ == '__main__':
    main()
