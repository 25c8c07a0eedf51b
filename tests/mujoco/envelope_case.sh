#!/bin/sh
# mujoco_envelope_case: the envelope case MuJoCo failed at its default step (krc-1in at 40 km/h,
# whole course; issue 20, docs/mujoco.md "Terrain kinks"), through the built pitchx at the
# global defaults: the mujoco-vs-analytic pair passes every default gate (with the old fixed
# step across the kinks, mujoco.kinks = straddle, 6 of 19 pass: theta'' NRMSE 4.18 %); two
# runs are byte-identical (every CSV and report.json, --deterministic); the statistics say
# how many steps were split, in report.json (runs.mujoco.restarts) and on stderr, and the count
# is the terrain samples inside a step, counted here from the course's own table.
# usage: envelope_case.sh PITCHX SOURCE_DIR [--set ...]
px=$1
src=$2
shift 2
[ -x "$px" ] || exit 77
command -v python3 >/dev/null 2>&1 || exit 77
dir=$(mktemp -d) || exit 77
trap 'rm -rf "$dir"' EXIT
for k in 1 2; do
  "$px" run "$src/examples/krc-envelope-course.ini" --set terrain.profile=krc-1in \
    --set terrain.speed_kmh=40 --deterministic --out "$dir/r$k" "$@" >/dev/null 2>"$dir/err$k"
  rc=$?
  [ $rc -le 1 ] || { echo "FAIL: pitchx run exit $rc"; cat "$dir/err$k"; exit 1; }
done
for f in mujoco.csv analytic.csv report.json; do
  cmp "$dir/r1/$f" "$dir/r2/$f" || { echo "FAIL: $f differs between two runs"; exit 1; }
done
grep -q '^pitchx: mujoco: engine steps [0-9]* ([0-9]* of them from steps split at a terrain kink)' \
  "$dir/err1" || { echo "FAIL: no split count on stderr"; grep 'mujoco: engine' "$dir/err1"; exit 1; }
python3 - "$dir/r1/report.json" "$src/terrain/data/krc_rms_1in.csv" <<'PY'
import csv, json, sys
r = json.load(open(sys.argv[1]))
pair = [m for m in r["more_comparisons"] if m["reference"] == "analytic" and m["test"] == "mujoco"]
if len(pair) != 1:
    print("FAIL: no mujoco vs analytic pair"); sys.exit(1)
crit = pair[0]["comparison"]["criteria"]
bad = [f"{c['channel']} {c['name']} ({c['measured']:.4g})" for c in crit if not c["passed"]]
worst = min(crit, key=lambda c: c["margin"] if c["margin"] is not None else 1e99)
print(f"mujoco vs analytic: {len(crit) - len(bad)} of {len(crit)} pass, smallest margin "
      f"{worst['margin']:.3g} ({worst['channel']} {worst['name']})")
if bad or len(crit) < 19:
    print("FAIL:", ", ".join(bad)); sys.exit(1)
if worst["margin"] < 2:
    print("FAIL: a margin below 2"); sys.exit(1)
run = r["runs"]["mujoco"]
v = 40 / 3.6
T = (run["rows"] - 1) / 1000.0
# the course's samples strictly inside the run and off the 1 ms step grid: one split each
xs = [float(row["x_m"]) for row in csv.DictReader(open(sys.argv[2]))]
ts = [x / v for x in xs]
want = sum(1 for t in ts if 0 < t < T and abs(t * 1000 - round(t * 1000)) > 1e-6)
print(f"steps {run['steps']}, split at {run['restarts']} kinks (expected {want})")
if run["restarts"] != want or run["steps"] != run["rows"] - 1 + want:
    print("FAIL: the split count or the steps"); sys.exit(1)
PY
