#!/bin/sh
# pitchx run paper-recoil (issue 22, section 2): the three engines agree at the default gates
# (exit 0, every pair PASS), report.json says the peak pitch after firing for each model and
# they agree to 0.1 %; with the hydro-gas strut the same gates pass and ODE's theta'' row at the
# pulse's drop corner is the analytic one's to 0.06 %; a recoil pulse whose corners fall between output times is refused with
# exit 2 before any work (nothing written). Skips (77) without python3.
set -u
PITCHX=$1
command -v python3 >/dev/null 2>&1 || exit 77
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
"$PITCHX" run paper-recoil --out "$dir/out" --deterministic 2>"$dir/err"
rc=$?
if [ $rc -ne 0 ]; then
  echo "pitchx run paper-recoil: exit $rc (want 0)"; tail -5 "$dir/err"; exit 1
fi
grep -q "pitchx: recoil: ode: peak pitch after firing at 2 s" "$dir/err" ||
  { echo "no peak pitch line on stderr"; exit 1; }
python3 - "$dir/out/report.json" <<'PY' || exit 1
import json, sys
d = json.load(open(sys.argv[1]))
r = d["recoil"]
assert r["fire_time_s"] == 2 and r["peak_force_N"] == 2e5, r
peaks = [r[m]["peak_pitch_after_fire_rad"] for m in ("analytic", "ode", "mujoco")]
assert all(p > 0.01 for p in peaks), peaks  # the shot pitches the station up by about 2 deg
assert max(peaks) - min(peaks) <= 1e-3 * max(peaks), peaks
assert all(r[m]["peak_pitch_at_s"] > 2.0 for m in ("analytic", "ode", "mujoco"))
assert d["verdict"] == "pass", d.get("verdict")
PY
# with the hydro-gas strut: the gates pass and the ODE row at the pulse's drop corner (t = 2.040
# s, the right limit of theta'') is within 0.06 % of the analytic model's (it was 0.53 % off: the
# strut's damper read a rate extrapolated with the corner step's half-pulse acceleration)
"$PITCHX" run paper-recoil --set station.suspension=hydrogas --out "$dir/hg" 2>"$dir/errhg"
rc=$?
if [ $rc -ne 0 ]; then
  echo "pitchx run paper-recoil with the hydro-gas strut: exit $rc (want 0)"
  grep FAIL "$dir/errhg" | head -5
fi
python3 - "$dir/hg/analytic.csv" "$dir/hg/ode.csv" <<'PY' || exit 1
import csv, sys
def row(path, t):
    with open(path) as f:
        for r in csv.DictReader(f):
            if abs(float(r["t_s"]) - t) < 1e-9:
                return float(r["theta_ddot_rad_s2"])
    raise SystemExit("no row at t = %g s in %s" % (t, path))
for t in (2.039, 2.040, 2.041):
    a, o = row(sys.argv[1], t), row(sys.argv[2], t)
    assert abs(o - a) <= 6e-4 * abs(a), "t = %.3f s: ode %.6f, analytic %.6f rad/s^2" % (t, o, a)
PY
[ $rc -eq 0 ] || exit 1
"$PITCHX" run paper-recoil --set recoil.fire_time_s=2.0005 --out "$dir/bad" 2>"$dir/err2"
rc=$?
[ $rc -eq 2 ] || { echo "corner off the grid: exit $rc (want 2)"; exit 1; }
grep -q "\[recoil\] fire_time_s = 2.0005 s lies between two output times" "$dir/err2" ||
  { echo "refusal not located:"; cat "$dir/err2"; exit 1; }
[ ! -e "$dir/bad" ] || { echo "a refused run wrote $dir/bad"; exit 1; }
exit 0
