#!/bin/sh
# sweep.html's figures say what they show (issue 24). A grid of speed x course (5 s each, the
# Wk RMS gate tightened to 0.05 % so that some cases fail): every heat map has a colour bar
# with u = 1 marked; the failing cells of the Wk RMS map are hatched and outlined, as many as
# sweep.csv has failing cases; the ride_same_verdict map has no grey "no result" cell (every
# case has a verdict); the course axis of the curves is categorical (no "level index"); every
# kept run report is a link; the SRC / R^2 table is there for a grid. A small Morris design:
# its heat map rows in ascending order with rounded labels (no 2.33333333333333), and each
# mu*-sigma chart has tick numbers. usage: sweep_html_figures.sh PITCHX
px=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
fail() {
  echo "FAIL: $*"
  exit 1
}
printf '[sweep]\nbase = paper-knm\nterrain.speed_kmh = 10, 20, 40\nterrain.profile = krc-1in, krc-4in\n' >g.ini
# (the fixed first-order ODE step: its Wk RMS deviations straddle the tightened gate; at the
# adaptive default every case passes it)
"$px" sweep g.ini --out g --jobs 2 --deterministic --set run.duration_s=5 \
  --set ride.wk_rms_tol_rel=0.00125 --set mbd.step=fixed >out.txt 2>err.txt
st=$?
[ "$st" -eq 1 ] || fail "grid sweep exit $st (expected 1, some cases fail): $(cat err.txt)"
python3 - g <<'PY' || exit 1
import csv, re, sys, os
d = sys.argv[1]
page = open(os.path.join(d, "sweep.html")).read()
rows = list(csv.DictReader(open(os.path.join(d, "sweep.csv"))))
maps = re.findall(r'<svg[^>]*aria-label="([^"]*): utilisation u over[^>]*>(.*?)</svg>', page, re.S)
def bad(why):
    print("FAIL:", why); sys.exit(1)
if len(maps) < 10:
    bad(f"{len(maps)} heat maps")
for name, body in maps:
    if "u = 1/margin" not in body or "1 (tolerance)" not in body:
        bad(f"{name}: no colour bar with u = 1 marked")
m = dict(maps)
wk = "az_m_s2.ride_awz_rms_m_s2_rel"
nfail = sum(r[wk + "_pass"] == "fail" for r in rows)
hatched = len(re.findall(r'<rect[^>]*fill="url\(#px-hatch\d+\)" stroke="#000"', m[wk]))
if not (0 < nfail < len(rows)) or hatched != nfail:
    bad(f"{wk}: {hatched} hatched cells, {nfail} failing cases in sweep.csv")
sv = m["az_m_s2.ride_same_verdict"]
if "#bbbbbb" in sv or ">none<" in sv:
    bad("ride_same_verdict: a cell without a result, though every case has its verdict")
if "level index" in page:
    bad("an axis is still drawn over a level index")
cat = [s for s in re.findall(r"<svg[^>]*>", page) if 'data-xaxis="cat"' in s and "px-sweep-curve" in page]
if not re.search(r'<svg[^>]*data-xaxis="cat"[^>]*>(?:(?!</svg>).)*krc-4in', page, re.S):
    bad("the course curve is not drawn over categories")
runs = sorted(os.listdir(os.path.join(d, "runs")))
links = re.findall(r'<td><a href="runs/(\d+)/report.html">', page)
if sorted(links) != sorted(r for r in runs if os.path.exists(os.path.join(d, "runs", r, "report.html"))):
    bad(f"run report links {links}, kept runs {runs}")
if "standardized regression coefficients" not in page or "R^2" not in page:
    bad("no SRC / R^2 table for the grid")
print(f"grid: {len(maps)} heat maps with colour bars, {hatched} failing cells hatched, links {links}")
PY
printf '[sweep]\nbase = paper-knm\ndesign = morris\nr = 2\nlevels = 4\nrun.duration_s = 2:1:3\nterrain.speed_kmh = 5:1:20\nstation.torsion_damping_Nms_per_rad = 500:1:2000\n' >m.ini
"$px" sweep m.ini --out m --jobs 2 --deterministic \
  --axes terrain.speed_kmh,station.torsion_damping_Nms_per_rad >out.txt 2>err.txt
st=$?
[ "$st" -le 1 ] || fail "Morris sweep exit $st: $(cat err.txt)"
python3 - m <<'PY' || exit 1
import re, sys, os
page = open(os.path.join(sys.argv[1], "sweep.html")).read()
def bad(why):
    print("FAIL:", why); sys.exit(1)
figs = re.sub(r"<title>.*?</title>", "", "".join(re.findall(r"<svg.*?</svg>", page, re.S)))
# drawn text (tooltips keep the exact value): no number with more than 6 significant digits
for t in re.findall(r">([^<]+)<", figs):
    for num in re.findall(r"\d+\.\d+", t):
        if len(num.replace(".", "").lstrip("0")) > 6:
            bad("a level printed with more digits than tell it apart: " + t)
svg = re.search(r'<svg[^>]*utilisation u over[^>]*>(.*?)</svg>', page, re.S).group(1)
rows = [float(v) for v in re.findall(r'<text x="\d+" y="(\d+)" text-anchor="end">', svg)]
labels = [float(v) for v in re.findall(r'<text x="\d+" y="\d+" text-anchor="end">([-\d.e+]+)</text>', svg)]
order = [l for _, l in sorted(zip(rows, labels), reverse=True)]  # bottom row first
texts = re.findall(r'<text x="\d+" y="\d+" text-anchor="end">([^<]+)</text>', svg)
if any("e" in t for t in texts):
    bad(f"heat map row labels in e-notation: {texts}")
if order != sorted(order):
    bad(f"heat map rows not ascending from the bottom: {order}")
charts = re.findall(r'<svg[^>]*aria-label="Morris mu\*-sigma[^>]*>(.*?)</svg>', page, re.S)
if not charts:
    bad("no mu*-sigma chart")
for c in charts:
    nums = re.findall(r'text-anchor="(?:end|middle)">(-?[\d.]+(?:e[-+]\d+)?)</text>', c)
    if len(nums) < 6 or "1e-300" in c:
        bad(f"a mu*-sigma chart with tick numbers {nums}")
print(f"morris: rows {order}, {len(charts)} charts with tick numbers")
PY
