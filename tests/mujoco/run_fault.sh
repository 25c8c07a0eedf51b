#!/bin/sh
# pitchx run with the MuJoCo engine failing in its child (a step of 20 ms does not let the
# relaxation come to rest in 60 s): exit 3, one line on stderr, naming the engine ("pitchx:
# mujoco: "), what failed, the fix with the step in force, and the failure's report folder.
# usage: run_fault.sh PITCHX SRCDIR
px=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$px" run "$src/examples/paper-knm.ini" --set run.duration_s=4 --set run.output_hz=50 \
  --set mujoco.step_s=0.02 --out "$tmp/r" >"$tmp/out" 2>"$tmp/err"
rc=$?
cat "$tmp/err"
[ "$rc" -eq 3 ] || { echo "FAIL: exit $rc, expected 3"; exit 1; }
[ "$(wc -l <"$tmp/err")" -eq 1 ] || { echo "FAIL: not one line on stderr"; exit 1; }
grep -q '^pitchx: mujoco: settling did not come to rest' "$tmp/err" ||
  { echo "FAIL: the engine and what failed not named"; exit 1; }
grep -q 'reduce \[mujoco\] step_s (now 0.02 s)' "$tmp/err" ||
  { echo "FAIL: the fix not named"; exit 1; }
grep -q "the failure is reported in $tmp/r/" "$tmp/err" ||
  { echo "FAIL: the report folder not named"; exit 1; }
[ -f "$tmp/r/report.json" ] || { echo "FAIL: no report.json of the failure"; exit 1; }
echo PASS
