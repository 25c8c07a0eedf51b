#!/bin/sh
# envelope_all: every one of the 60 cases of examples/sweep-envelope.ini (whole courses) passes
# every default gate of the ODE model and of the MuJoCo model against the analytic model at the
# global defaults (the base sets no [mbd] or [mujoco] key: envelope_step checks [mbd]). About
# 100 s of CPU and 2 to 8 min on 2 cores, so it runs only with PITCHX_ENVELOPE=1 (skips
# otherwise). Seen failing with --set mbd.step=fixed (13 ODE cases) and with --set
# mujoco.kinks=straddle (MuJoCo's fixed 1 ms step across the terrain's kinks, before
# 2026-12-22: krc-1in at 35 and 40 km/h, docs/mujoco.md "Terrain kinks").
# usage: envelope_all.sh PITCHX SOURCE_DIR [--set ...]
px=$1
src=$2
shift 2
[ "${PITCHX_ENVELOPE:-0}" = 1 ] || { echo "skip: set PITCHX_ENVELOPE=1 to run the envelope"; exit 77; }
[ -x "$px" ] || exit 77
command -v python3 >/dev/null 2>&1 || exit 77
dir=$(mktemp -d) || exit 77
trap 'rm -rf "$dir"' EXIT
"$px" sweep "$src/examples/sweep-envelope.ini" --jobs 2 --out "$dir/env" "$@" >/dev/null \
  2>"$dir/err"
echo "pitchx sweep exit $?"
python3 - "$dir/env/sweep.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
if len(rows) != 60:
    print(f"FAIL: {len(rows)} cases in sweep.csv, expected 60"); sys.exit(1)
def passes(r, prefix):
    cols = [k for k in r if k.endswith("_pass") and (":" in k) == bool(prefix)
            and k.startswith(prefix)]
    return cols and all(r[k] == "pass" for k in cols)
bad = [f"{r['terrain.profile']} {r['terrain.speed_kmh']} km/h" for r in rows if not passes(r, "")]
mj = sum(passes(r, "mujoco_vs_analytic:") for r in rows)
print(f"ode vs analytic: {60 - len(bad)} of 60 pass; mujoco vs analytic: {mj} of 60 pass")
mjbad = [f"{r['terrain.profile']} {r['terrain.speed_kmh']} km/h" for r in rows
         if not passes(r, "mujoco_vs_analytic:")]
if bad:
    print("FAIL: the ODE model fails", ", ".join(bad))
if mjbad:
    print("FAIL: the MuJoCo model fails", ", ".join(mjbad))
if bad or mjbad:
    sys.exit(1)
PY
