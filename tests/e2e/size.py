"""report.html of a 10 s run: small, and its curves keep their true extremes (issue 24).

usage: size.py PITCHX WORKDIR

Runs paper-knm for 10 s and checks:

  size      report.html is at most 1,000,000 bytes (it was 2.18 MB: PLplot wrote every dash of a
            dashed curve as a <polyline> of its own, 1400 of them a curve);
  peak      the reference's pitch acceleration curve in Fig. 6b reaches the true peak |theta''|
            of analytic.csv exactly: the drawn extreme point sits at the peak's value (read through
            the y tick labels, within 0.02 px; the samples beside the peak are about 1 px
            lower) and at its time (within 0.035 px, half a sample's 0.078 px: PLplot's
            coordinates are rounded);
  worst     the difference figure's curve reaches the worst point, max |ode - analytic| of the
            two CSVs, in the same way.

Exit 0 when every check holds, 1 with each failure on a line, 77 when pitchx is missing.
"""
import csv
import html as htmllib
import os
import re
import shutil
import subprocess
import sys

LIMIT = 1_000_000


def svg_of(doc, label):
    i = doc.index(f'aria-label="{label}')
    return doc[doc.rindex("<svg", 0, i):doc.index("</svg>", i)]


def frame(svg):
    a = re.search(r'data-xmin="([^"]+)" data-xmax="([^"]+)" data-frame="([^"]+)"', svg)
    x0, y0, x1, y1 = map(float, a.group(3).split())
    return float(a.group(1)), float(a.group(2)), x0, x1


def y_axis(svg):
    """value -> y pixel (PLplot's y-up coordinates) from the y tick labels"""
    ticks = []
    for t in re.findall(r"<text(.*?)</text>", svg, re.S):
        m = re.search(r'matrix\(1\.0+ 0\.0+ 0\.0+ -1\.0+ ([\d.]+) ([\d.]+)\)', t)
        if not m or 'text-anchor="end"' not in t:
            continue
        txt = htmllib.unescape(re.sub(r"<[^>]*>", "", t.split(">", 1)[1])).strip()
        txt = txt.replace("\u2212", "-")
        try:
            ticks.append((float(txt), float(m.group(2))))
        except ValueError:
            pass
    (v0, p0), (v1, p1) = ticks[0], ticks[-1]
    return lambda v: p0 + (v - v0) * (p1 - p0) / (v1 - v0), abs((v1 - v0) / (p1 - p0))


def curve(svg, colour):
    pts = []
    for a in re.findall(r"<polyline\b([^>]*)/>", svg, re.S):
        if f'stroke="{colour}"' in a and 'fill="none"' in a:
            pts += [tuple(map(float, q.split(","))) for q in
                    re.search(r'points="([^"]*)"', a).group(1).split()]
    return pts


def column(path, name):
    with open(path) as f:
        r = csv.DictReader(f)
        rows = [(float(x["t_s"]), float(x[name])) for x in r]
    return rows


def check_extreme(what, svg, colour, t, v, bad):
    xmin, xmax, x0, x1 = frame(svg)
    to_px, per_px = y_axis(svg)
    pts = curve(svg, colour)
    if not pts:
        bad.append(f"{what}: no curve in {colour}")
        return
    want_x = x0 + (t - xmin) / (xmax - xmin) * (x1 - x0)
    want_y = to_px(v)
    best = max(pts, key=lambda p: p[1]) if v > 0 else min(pts, key=lambda p: p[1])
    print(f"{what}: true extreme {v:.6g} at t = {t:.4g} s -> ({want_x:.2f}, {want_y:.2f}) px; "
          f"drawn ({best[0]:.2f}, {best[1]:.2f}) px; {len(pts)} points")
    if abs(best[0] - want_x) > 0.035:
        bad.append(f"{what}: drawn extreme at x {best[0]} px, the true one at {want_x:.3f} px")
    if abs(best[1] - want_y) > 0.02:
        bad.append(f"{what}: drawn extreme at y {best[1]} px ({best[1] - want_y:+.3f} px, "
                   f"{(best[1] - want_y) * per_px:+.3g} in value), the true one {want_y:.3f} px")


def main():
    pitchx, work = sys.argv[1], sys.argv[2]
    if not os.access(pitchx, os.X_OK):
        print("size: pitchx missing: skipped")
        return 77
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "run")
    r = subprocess.run([pitchx, "run", "paper-knm", "--set", "run.duration_s=10", "--out", out,
                        "--deterministic"], capture_output=True, text=True)
    if r.returncode != 0:
        print(f"size: pitchx run: exit {r.returncode}: {r.stderr[-300:]}")
        return 1
    bad = []
    html = os.path.join(out, "report.html")
    size = os.path.getsize(html)
    print(f"size: report.html {size} bytes (limit {LIMIT})")
    if size > LIMIT:
        bad.append(f"size: report.html is {size} bytes, above {LIMIT}")
    doc = open(html, encoding="utf-8").read()
    a = column(os.path.join(out, "analytic.csv"), "theta_ddot_rad_s2")
    o = column(os.path.join(out, "ode.csv"), "theta_ddot_rad_s2")
    t, v = max(a, key=lambda p: abs(p[1]))
    check_extreme("peak", svg_of(doc, "Fig. 6b: sprung mass pitch acceleration"), "#0072B2", t, v,
                  bad)
    d = [(ta, vo - va) for (ta, va), (to, vo) in zip(a, o) if abs(ta - to) < 1e-9]
    t, v = max(d, key=lambda p: abs(p[1]))
    check_extreme("worst", svg_of(doc, "Difference of the models' pitch acceleration"), "#111111",
                  t, v, bad)
    for b in bad:
        print("FAIL", b)
    print(f"size: {len(bad)} failed checks")
    shutil.rmtree(work, ignore_errors=True)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
