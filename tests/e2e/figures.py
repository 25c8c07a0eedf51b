"""Checks the figures of a pitchx report.html against its report.json.

usage: figures.py psd REPORT.html REPORT.json      the PSD: log x axis ending at twice the
                                                   highest linear mode (at most the Nyquist
                                                   frequency), each mode marked with its Hz
       figures.py diverge REPORT.html LO HI        a difference figure holds the tube band and
                                                   a divergence marker at LO <= t <= HI s
       figures.py compare REPORT.html REPORT.json  per gated channel an overlay (2 curves) and
                                                   a difference in its tube, axis units named
       figures.py diffspan REPORT.html FRAC        every difference figure's curve spans at least
                                                   FRAC of its frame's height (the y range follows
                                                   the difference, not the tube) and its largest
                                                   difference is marked ("worst")
       figures.py gates REPORT.html REPORT.json    the band gate's figure draws each band's level
                                                   difference with the criterion's own +-tolerance
                                                   (from the JSON) and a zoom is centred on the
                                                   largest theta_ddot deviation
       figures.py trans REPORT.html REPORT.json    the transmissibility figure draws the H1 of
                                                   both models with every linear mode marked
Exit status 0 when the check holds, 1 (with the reason on stdout) when not.
"""
import html.parser
import json
import re
import sys

BAND_FILL = "#56B4E9"  # the tube's fill colour (run/report_figlib.c)
REF, TEST, DIFF = "#0072B2", "#D55E00", "#111111"  # reference, test, difference curves


class Svg:
    """One inline figure: its root attributes, its text strings and its drawn polylines."""

    def __init__(self, src):
        self.src = src
        root = re.match(r"<svg([^>]*)>", src, re.S).group(1)
        self.attr = dict(re.findall(r'([\w-]+)="([^"]*)"', root))
        self.texts = []
        parser = html.parser.HTMLParser(convert_charrefs=True)
        buf = []
        parser.handle_starttag = lambda tag, a: buf.clear() if tag == "text" else None
        parser.handle_data = lambda d: buf.append(d)
        parser.handle_endtag = lambda tag: self.texts.append("".join(buf)) if tag == "text" else None
        parser.feed(src)
        self.lines = re.findall(r"<polyline\b([^>]*)/>", src, re.S)

    def label(self):
        return self.attr.get("aria-label", "")

    def has_text(self, pattern):
        return [t for t in self.texts if re.search(pattern, t)]

    def band_points(self):
        """points of the largest filled polyline in the tube colour"""
        best = 0
        for a in self.lines:
            if f'fill="{BAND_FILL}"' in a:
                pts = re.search(r'points="([^"]*)"', a)
                best = max(best, len(pts.group(1).split()) if pts else 0)
        return best

    def points(self, colour):
        """points stroked in colour (a dashed curve is many short polylines)"""
        n = 0
        for a in self.lines:
            pts = re.search(r'points="([^"]*)"', a)
            if f'stroke="{colour}"' in a and 'fill="none"' in a and pts:
                n += len(pts.group(1).split())
        return n

    def curves(self, *colours):
        """how many of colours have a drawn curve (more than 50 points)"""
        return sum(self.points(c) > 50 for c in colours)


def figures(path):
    doc = open(path, encoding="utf-8").read()
    return [Svg(s) for s in re.findall(r"<svg\b.*?</svg>", doc, re.S)]


def fail(why):
    print("figures:", why)
    sys.exit(1)


def check_psd(html_path, json_path):
    rep = json.load(open(json_path))
    modes = [m["fn_hz"] for m in rep["modes"] if m.get("fn_hz")]
    nyquist = 0.5 / rep["comparison"]["window"]["dt_s"]
    limit = min(2 * max(modes), nyquist)
    psd = [f for f in figures(html_path) if "PSD" in f.label()]
    if not psd:
        fail("no PSD figure")
    for f in psd:
        if f.attr.get("data-xscale") != "log":
            fail(f"{f.label()}: x axis is {f.attr.get('data-xscale')}, not log")
        xmax = float(f.attr["data-xmax"])
        if abs(xmax - limit) > 1e-4 * limit:
            fail(f"{f.label()}: x axis ends at {xmax} Hz, not {limit:.6g} Hz")
        if not f.has_text(r"^10"):
            fail(f"{f.label()}: no decade tick label")
        for fn in modes:
            if not f.has_text(rf"mode \d: {fn:.4g} Hz"):
                fail(f"{f.label()}: mode at {fn:.4g} Hz not marked; texts {f.texts}")
        if f.curves(REF, TEST) != 2:
            fail(f"{f.label()}: {f.curves(REF, TEST)} curves drawn, expected both models")
    print(f"psd: {len(psd)} figure(s), log x to {limit:.6g} Hz, {len(modes)} modes marked")


def check_diverge(html_path, lo, hi):
    found = []
    for f in figures(html_path):
        if "in its tube" not in f.label():
            continue
        if f.band_points() < 100:
            fail(f"{f.label()}: no tube band drawn")
        for t in f.has_text(r"leaves the tube at"):
            found.append(float(re.search(r"at ([-\d.e+]+) s", t).group(1)))
    if not found:
        fail("no divergence marker in a difference figure")
    if not all(lo <= t <= hi for t in found):
        fail(f"divergence marked at {found}, expected within [{lo}, {hi}] s")
    print(f"diverge: tube band present, marked at {found} s")


def ys(f, colour):
    """the y coordinates of every point stroked in colour (a legend's two-point sample left out)"""
    out = []
    for a in f.lines:
        pts = re.search(r'points="([^"]*)"', a)
        if f'stroke="{colour}"' in a and 'fill="none"' in a and pts:
            y = [float(q.split(",")[1]) for q in pts.group(1).split()]
            out += y if len(y) > 2 or y[0] != y[-1] else []
    return out


def check_diffspan(html_path, frac):
    diffs = [f for f in figures(html_path) if "in its tube" in f.label()]
    if not diffs:
        fail("no difference figure")
    for f in diffs:
        x0, y0, x1, y1 = (float(v) for v in f.attr["data-frame"].split())
        y = ys(f, DIFF)
        if not y:
            fail(f"{f.label()}: no difference curve drawn")
        span = (max(y) - min(y)) / (y1 - y0)
        if span < frac:
            fail(f"{f.label()}: the difference spans {span:.3f} of the frame's height, under {frac}")
        if not f.has_text(r"^worst "):
            fail(f"{f.label()}: the largest difference is not marked; texts {f.texts}")
        print(f"diffspan: {f.label()[:60]}: the difference spans {span:.2f} of the frame")


def check_gates(html_path, json_path):
    rep = json.load(open(json_path))
    ch = rep["comparison"]["channels"]["theta_ddot_rad_s2"]
    tol = [c["tolerance"] for c in rep["comparison"]["criteria"]
           if c["channel"] == "theta_ddot_rad_s2" and c["kind"] == "band"][0]
    figs = figures(html_path)
    gate = [f for f in figs if "one-third-octave gate" in f.label()]
    if len(gate) != 1:
        fail(f"{len(gate)} band-gate figures, expected 1")
    want = f"±{tol:.3g} dB"
    if not gate[0].has_text(re.escape(want)):
        fail(f"the band gate does not draw its tolerance {want}: {gate[0].texts}")
    if gate[0].points("#CF222E") < 4:
        fail("the band gate's tolerance lines are not drawn")
    zoom = [f for f in figs if "zoomed at the largest deviation" in f.label()]
    if len(zoom) != 1:
        fail(f"{len(zoom)} zooms at the largest deviation, expected 1")
    t, lo, hi = ch["t_max_abs_err_s"], float(zoom[0].attr["data-xmin"]), float(zoom[0].attr["data-xmax"])
    if not (lo < t < hi and abs((lo + hi) / 2 - t) < 0.3 * (hi - lo)):
        fail(f"the zoom spans {lo} .. {hi} s, not around the largest deviation at {t} s")
    print(f"gates: band tolerance ±{tol:.3g} dB drawn, zoom {lo:.4g} .. {hi:.4g} s around {t:.4g} s")


def check_trans(html_path, json_path):
    rep = json.load(open(json_path))
    modes = [m["fn_hz"] for m in rep["modes"] if m.get("fn_hz")]
    tr = [f for f in figures(html_path) if f.label().startswith("Transmissibility")]
    if len(tr) != 1:
        fail(f"{len(tr)} transmissibility figures, expected 1")
    f = tr[0]
    if f.attr.get("data-xscale") != "log":
        fail("the transmissibility's x axis is not log")
    for fn in modes:
        if not f.has_text(rf"mode \d: {fn:.4g} Hz"):
            fail(f"mode at {fn:.4g} Hz not marked; texts {f.texts}")
    if f.curves(REF, TEST) != 2:
        fail(f"{f.curves(REF, TEST)} H1 curves drawn, expected both models")
    print(f"trans: H1 of both models, {len(modes)} modes marked")


def check_compare(html_path, json_path):
    rep = json.load(open(json_path))
    gated = sorted({c["channel"] for c in rep["comparison"]["criteria"]})
    figs = figures(html_path)
    units = {"theta_rad": "(rad)", "theta_ddot_rad_s2": "(rad/s²)"}
    for ch in gated:
        over = [f for f in figs if f.label() == f"{ch}: reference and test overlaid"]
        diff = [f for f in figs if f.label() == f"{ch}: test - reference, in its tube"]
        if len(over) != 1 or over[0].curves(REF, TEST) != 2:
            fail(f"{ch}: no overlay figure with both traces")
        # the tube is a filled polygon; wider than the axis (which follows the difference) it
        # is clipped to the frame's rectangle, 4 or 5 points
        if len(diff) != 1 or diff[0].band_points() < 4 or diff[0].curves(DIFF) != 1:
            fail(f"{ch}: no difference figure with its tube")
        unit = units.get(ch)
        if unit and not (over[0].has_text(re.escape(unit)) and diff[0].has_text(re.escape(unit))):
            fail(f"{ch}: the axis label does not carry {unit}")
        psd = [f for f in figs if f.label().startswith(f"{ch}: Welch PSD")]
        if unit and psd and not psd[0].has_text(re.escape(unit[:-1] + "²/Hz")) and not psd[
                0].has_text(re.escape("(" + unit + "²/Hz)")):
            fail(f"{ch}: the PSD's unit is not spelled out: {psd[0].texts}")
    print(f"compare: overlay and difference for {gated}")


if __name__ == "__main__":
    mode = sys.argv[1]
    if mode == "psd":
        check_psd(sys.argv[2], sys.argv[3])
    elif mode == "diverge":
        check_diverge(sys.argv[2], float(sys.argv[3]), float(sys.argv[4]))
    elif mode == "diffspan":
        check_diffspan(sys.argv[2], float(sys.argv[3]))
    elif mode == "gates":
        check_gates(sys.argv[2], sys.argv[3])
    elif mode == "trans":
        check_trans(sys.argv[2], sys.argv[3])
    elif mode == "compare":
        check_compare(sys.argv[2], sys.argv[3])
    else:
        fail(f"unknown mode {mode}")
