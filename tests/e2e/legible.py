"""Every figure of every page legible, as headless Chromium lays it out (issue 24).

usage: legible.py PITCHX WORKDIR [--keep] [--only=PAGE,PAGE]

Builds the pages a reviewer reads (paper, run, a failing compare, a small grid sweep and a small
Morris sweep, ride over two courses, study) with the built pitchx, gives each to headless
Chromium with a script injected that measures every figure (the page's own CSP forbids scripts,
so a copy is measured, never the page itself), and checks from each SVG:

  ticks    every numeric axis has at least three tick labels, all different from each other;
  overlap  no two text boxes of one figure overlap (getBoundingClientRect, in SVG units);
  inside   every text box lies inside the figure (nothing clipped at its edge);
  frame    every drawn data point (curves, markers' points, circles) lies inside the frame.

The frame of a figure is the rectangle its root states in data-frame="X0 Y0 X1 Y1" (SVG user
units, y down); the checker does not take it on trust: a drawn line must run along its bottom
and its left edge. data-xaxis / data-yaxis say what an axis is: "num" (the default: tick
numbers), "cat" (categories: one label each, no count) or "none".

Exit 0 when every check holds, 1 when one fails (each failure on one line), 77 when chromium or
the pitchx under test is missing. A check listed in EXPECTED_FAIL fails as expected (printed as
XFAIL, not counted); one that passes although listed is reported (XPASS) and fails the test, so
the list is kept exact.
"""
import json
import os
import re
import shutil
import subprocess
import sys

# page: the checks known to fail there today, each "figure-label-prefix|check". Kept exact:
# an entry that no longer fails fails the test (remove it).
EXPECTED_FAIL = set()

AXIS = {"#1F2328", "#1f2328"}
GRID = {"#DADDE2", "#dadde2"}

PROBE = r"""
<script>
(function () {
  const out = [];
  const svgs = Array.from(document.querySelectorAll('svg'));
  svgs.forEach(function (svg, i) {
    const inv = svg.getScreenCTM().inverse();
    function user(x, y) { const p = svg.createSVGPoint(); p.x = x; p.y = y; const q = p.matrixTransform(inv); return [q.x, q.y]; }
    function box(el) {
      const b = el.getBoundingClientRect();
      const a = user(b.left, b.top), c = user(b.right, b.bottom);
      return [Math.min(a[0], c[0]), Math.min(a[1], c[1]), Math.max(a[0], c[0]), Math.max(a[1], c[1])];
    }
    const vb = svg.viewBox && svg.viewBox.baseVal && svg.viewBox.baseVal.width ? svg.viewBox.baseVal :
      {x: 0, y: 0, width: svg.width.baseVal.value, height: svg.height.baseVal.value};
    const fig = {index: i, label: svg.getAttribute('aria-label') || '', frame: svg.getAttribute('data-frame'),
                 xaxis: svg.getAttribute('data-xaxis') || 'num', yaxis: svg.getAttribute('data-yaxis') || 'num',
                 view: [vb.x, vb.y, vb.x + vb.width, vb.y + vb.height], texts: [], shapes: []};
    const cap = svg.closest('figure') && svg.closest('figure').querySelector('figcaption, p');
    if (!fig.label && cap) fig.label = cap.textContent.slice(0, 80);
    svg.querySelectorAll('text').forEach(function (t) {
      const s = t.textContent.trim();
      if (!s) return;
      const m = t.getScreenCTM();
      fig.texts.push({s: s, box: box(t), rot: Math.abs(m.b) > 1e-6});
    });
    svg.querySelectorAll('polyline, polygon, line, circle, rect').forEach(function (el) {
      const m = inv.multiply(el.getScreenCTM());
      function tp(x, y) { return [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f]; }
      let pts = [];
      const tag = el.tagName.toLowerCase();
      if (tag === 'polyline' || tag === 'polygon') {
        for (let k = 0; k < el.points.numberOfItems; k++) { const p = el.points.getItem(k); pts.push(tp(p.x, p.y)); }
      } else if (tag === 'line') {
        pts = [tp(el.x1.baseVal.value, el.y1.baseVal.value), tp(el.x2.baseVal.value, el.y2.baseVal.value)];
      } else if (tag === 'circle') {
        pts = [tp(el.cx.baseVal.value, el.cy.baseVal.value)];
      } else {
        const x = el.x.baseVal.value, y = el.y.baseVal.value, w = el.width.baseVal.value, h = el.height.baseVal.value;
        pts = [tp(x, y), tp(x + w, y), tp(x + w, y + h), tp(x, y + h), tp(x, y)];
      }
      if (el.closest('clipPath, defs, pattern')) return;
      fig.shapes.push({tag: tag, stroke: el.getAttribute('stroke') || '', fill: el.getAttribute('fill') || '',
                       data: el.getAttribute('data-role') || '', pts: pts});
    });
    out.push(fig);
  });
  const pre = document.createElement('pre');
  pre.id = 'pxlegible';
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
})();
</script>
"""


def run(cmd, **kw):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def measure(page, work):
    """the figures of page as Chromium lays them out at a 1400 px wide window"""
    src = open(page, encoding="utf-8").read()
    src = re.sub(r'<meta http-equiv="Content-Security-Policy"[^>]*>', "", src)
    src = src.replace("</body>", PROBE + "</body>") if "</body>" in src else src + PROBE
    probe = os.path.join(work, "probe.html")
    open(probe, "w", encoding="utf-8").write(src)
    for attempt in range(3):
        prof = os.path.join(work, "profile")
        shutil.rmtree(prof, ignore_errors=True)
        r = run(["timeout", "60", "chromium", "--headless", "--no-sandbox", "--disable-gpu",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--no-first-run", "--hide-scrollbars", "--force-device-scale-factor=1",
                 "--window-size=1400,1000", "--user-data-dir=" + prof, "--dump-dom",
                 "file://" + probe])
        m = re.search(r'<pre id="pxlegible">(.*?)</pre>', r.stdout, re.S)
        if m:
            import html
            return json.loads(html.unescape(m.group(1)))
    raise RuntimeError(f"chromium measured nothing on {page}: {r.stderr[-400:]}")


def overlap(a, b, tol=1.0):
    return min(a[2], b[2]) - max(a[0], b[0]) > tol and min(a[3], b[3]) - max(a[1], b[1]) > tol


def numeric(s):
    return re.fullmatch(r"[-−+]?[\d.]+(e[-+]?\d+)?(\s*%)?", s.replace("\u2212", "-")) is not None


def edge_drawn(fig, frame):
    """a drawn line runs along the frame's bottom and its left edge (within 1.5 units)"""
    x0, y0, x1, y1 = frame
    bottom = left = False
    for sh in fig["shapes"]:
        p = sh["pts"]
        for a, b in zip(p, p[1:]):
            if abs(a[1] - y1) < 1.5 and abs(b[1] - y1) < 1.5 and abs(a[0] - b[0]) > 0.8 * (x1 - x0):
                bottom = True
            if abs(a[0] - x0) < 1.5 and abs(b[0] - x0) < 1.5 and abs(a[1] - b[1]) > 0.8 * (y1 - y0):
                left = True
    return bottom and left


def check_figure(fig):
    """the failed checks of one figure, as (check, why)"""
    bad = []
    texts = fig["texts"]
    vx0, vy0, vx1, vy1 = fig["view"]
    for t in texts:
        b = t["box"]
        if b[0] < vx0 - 1 or b[1] < vy0 - 1 or b[2] > vx1 + 1 or b[3] > vy1 + 1:
            bad.append(("inside", f"text '{t['s']}' at {[round(v) for v in b]} is cut by the "
                        f"figure's edge {[round(v) for v in fig['view']]}"))
    for i in range(len(texts)):
        for j in range(i + 1, len(texts)):
            if overlap(texts[i]["box"], texts[j]["box"]):
                bad.append(("overlap", f"'{texts[i]['s']}' overlaps '{texts[j]['s']}'"))
    if not fig["frame"]:
        bad.append(("frame", "no data-frame stated on the figure"))
        return bad
    frame = [float(v) for v in fig["frame"].split()]
    x0, y0, x1, y1 = frame
    if not edge_drawn(fig, frame):
        bad.append(("frame", f"no drawn line along the stated frame {frame}"))
    # tick labels: upright numbers just below the frame (x) or just left of it (y)
    xt = [t for t in texts if not t["rot"] and y1 - 2 <= t["box"][1] <= y1 + 16
          and x0 - 40 <= (t["box"][0] + t["box"][2]) / 2 <= x1 + 40]
    yt = [t for t in texts if not t["rot"] and x0 - 30 <= t["box"][2] <= x0 + 1
          and y0 - 10 <= (t["box"][1] + t["box"][3]) / 2 <= y1 + 10]
    for name, kind, ticks in (("x", fig["xaxis"], xt), ("y", fig["yaxis"], yt)):
        if kind == "none":
            continue
        labels = [t["s"] for t in ticks]
        if kind == "num" and len(labels) < 3:
            bad.append(("ticks", f"{name} axis has {len(labels)} tick label(s) {labels}, fewer than 3"))
        if kind == "cat" and not labels:
            bad.append(("ticks", f"{name} axis has no category label"))
        if len(set(labels)) != len(labels):
            bad.append(("ticks", f"{name} axis repeats a tick label: {labels}"))
    # data: curves (not the axis or grid colour, not a legend's short sample line), points
    for sh in fig["shapes"]:
        if sh["data"] == "legend" or sh["stroke"] in AXIS or sh["stroke"] in GRID:
            continue
        p = sh["pts"]
        if sh["tag"] == "rect" or (sh["tag"] == "polyline" and sh["fill"] not in ("", "none")):
            continue  # fills: the band, the spans, the legend's box (clipped to the frame)
        if sh["tag"] in ("polyline", "line") and len(p) == 2 and abs(p[0][1] - p[1][1]) < 0.01 \
                and abs(p[0][0] - p[1][0]) < 60 and not (x0 <= p[0][0] <= x1 and y0 <= p[0][1] <= y1):
            continue  # a legend's sample line below the frame
        out = [q for q in p if not (x0 - 1 <= q[0] <= x1 + 1 and y0 - 1 <= q[1] <= y1 + 1)]
        if out:
            bad.append(("frame", f"{sh['tag']} ({sh['stroke'] or sh['fill']}) has {len(out)} of "
                        f"{len(p)} points outside the frame, e.g. {[round(v) for v in out[0]]}"))
    return bad


def ride_checks(figs, ride_json):
    """ride.html: each absorbed-power figure marks every model's limit found (the speed from
    ride.json) and draws a point at each evaluated speed; the roughness figure names every
    course on a category axis (not a line between two unlabelled points)"""
    bad = []
    rep = json.load(open(ride_json))
    for c in rep["courses"]:
        fig = [f for f in figs if f["label"] == f"absorbed power against speed, {c['profile']}"]
        if not fig:
            bad.append(("ride", f"no absorbed-power figure for {c['profile']}"))
            continue
        texts = [t["s"] for t in fig[0]["texts"]]
        for name, m in c.items():
            if isinstance(m, dict) and m.get("status") == "found":
                want = f"{name}: limit found {m['ride_limiting_speed_kmh']:.4g} km/h"
                if want not in texts:
                    bad.append(("ride", f"{c['profile']}: '{want}' not marked; texts {texts}"))
        pts = sum(1 for sh in fig[0]["shapes"] if sh["tag"] == "polygon" or
                  (sh["tag"] == "polyline" and sh["fill"] not in ("", "none") and len(sh["pts"]) <= 6))
        if pts < len(c["evaluations"]):
            bad.append(("ride", f"{c['profile']}: {pts} point markers for {len(c['evaluations'])} "
                        "evaluated speeds"))
    if len(rep["courses"]) > 1:
        rough = [f for f in figs if f["label"].startswith("ride-limiting speed against course")]
        texts = " ".join(t["s"] for t in rough[0]["texts"]) if rough else ""
        for c in rep["courses"]:
            if c["profile"] not in texts:
                bad.append(("ride", f"the roughness figure does not name the course {c['profile']}"))
        if rough and rough[0]["xaxis"] != "cat":
            bad.append(("ride", "the roughness figure's x axis is not the courses"))
    return bad


def pages(pitchx, work):
    """(name, build) of each page: build() makes it with pitchx in work and returns its path"""
    def px(*args, ok=(0, 1)):
        r = run([pitchx, *args])
        if r.returncode not in ok:
            raise RuntimeError(f"pitchx {' '.join(args)}: exit {r.returncode}: {r.stderr[-300:]}")
    d = lambda *p: os.path.join(work, *p)

    def paper():
        px("paper", "--out", d("paper"), "--deterministic")
        return d("paper", "report.html")

    def run_():
        px("run", "paper-knm", "--set", "run.duration_s=8", "--out", d("run"), "--deterministic")
        return d("run", "report.html")

    def compare():
        if not os.path.exists(d("run", "ode.csv")):
            run_()
        px("compare", d("run", "analytic.csv"), d("run", "ode.csv"), "--peak-tol", "1e-6",
           "--out", d("compare"), "--deterministic", ok=(1,))
        return d("compare", "report.html")

    def ride():
        px("ride", "paper-knm", "--set", "run.distance_m=20", "--set", "ride.start_s=1",
           "--courses", "krc-1in,krc-4in", "--speed-from", "8", "--speed-step", "8",
           "--speed-max", "24", "--tol-kmh", "1", "--out", d("ride"), "--deterministic")
        return d("ride", "ride.html")

    def study():
        px("study", "paper-knm", "--set", "terrain.profile=bump", "--set", "run.duration_s=1",
           "--out", d("study"), "--deterministic")
        return d("study", "study.html")

    def grid():
        open(d("grid.ini"), "w").write(
            "[sweep]\nbase = paper-knm\nrun.duration_s = 5\nterrain.speed_kmh = 10, 20, 40\n"
            "terrain.profile = krc-1in, krc-4in\n")  # a one-level factor is no heat map axis
        px("sweep", d("grid.ini"), "--out", d("grid"), "--jobs", "2", "--deterministic",
           "--set", "ride.wk_rms_tol_rel=0.0005")
        return d("grid", "sweep.html")

    def morris():
        open(d("morris.ini"), "w").write(
            "[sweep]\nbase = paper-knm\ndesign = morris\nr = 2\nlevels = 4\n"
            "run.duration_s = 2:1:3\nterrain.speed_kmh = 5:1:20\n"
            "station.torsion_damping_Nms_per_rad = 500:1:2000\n")
        px("sweep", d("morris.ini"), "--out", d("morris"), "--jobs", "2", "--deterministic")
        return d("morris", "sweep.html")

    return [("paper", paper), ("run", run_), ("compare", compare), ("ride", ride),
            ("study", study), ("sweep-grid", grid), ("sweep-morris", morris)]


def main():
    pitchx, work = sys.argv[1], sys.argv[2]
    if not shutil.which("chromium") or not os.access(pitchx, os.X_OK):
        print("legible: chromium or pitchx missing: skipped")
        return 77
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    failures, seen = 0, set()
    only = [a[7:] for a in sys.argv[3:] if a.startswith("--only=")]
    for name, build in pages(pitchx, work):
        if only and name not in only[0].split(","):
            continue
        page = build()
        figs = measure(page, work)
        nbad = 0
        extra = ride_checks(figs, os.path.join(os.path.dirname(page), "ride.json")) \
            if name == "ride" else []
        for check, why in extra:
            print(f"FAIL {name}: {check}: {why}")
            nbad += 1
        for fig in figs:
            for check, why in check_figure(fig):
                key = f"{name}|{fig['label'][:48]}|{check}"
                expected = any(key.startswith(e) for e in EXPECTED_FAIL)
                if expected:
                    seen.update(e for e in EXPECTED_FAIL if key.startswith(e))
                print(f"{'XFAIL' if expected else 'FAIL'} {name}: figure {fig['index']} "
                      f"'{fig['label'][:60]}': {check}: {why}")
                nbad += 0 if expected else 1
        print(f"legible: {name}: {len(figs)} figures, {nbad} failed checks")
        failures += nbad
    for e in sorted(set(EXPECTED_FAIL) - seen) if not only else []:
        print(f"XPASS {e}: listed as failing but passes now: remove it from EXPECTED_FAIL")
        failures += 1
    if "--keep" not in sys.argv:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
