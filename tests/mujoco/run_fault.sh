#!/bin/sh
# pitchx run with a MuJoCo step too coarse for the station: a step of 20 ms let the relaxation
# never come to rest (60 s) and ended the run in MuJoCo's child with exit 3 after the other
# engines' work; the loader now checks [mujoco] step_s against the wheel hop (config/load.c,
# check_stable_mujoco), so it is refused before any work: exit 2, one line on stderr naming the
# key, the value read, the hop and a step that works, and nothing written to --out. (A failure
# that reaches the engine's child is named by the engine: run_registry's broken/exits/aborts
# tables through the same generic child, and mujoco_fault's injected faults through the API.)
# usage: run_fault.sh PITCHX SRCDIR
px=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$px" run "$src/examples/paper-knm.ini" --set run.duration_s=4 --set run.output_hz=50 \
  --set mujoco.step_s=0.02 --out "$tmp/r" >"$tmp/out" 2>"$tmp/err"
rc=$?
cat "$tmp/err"
[ "$rc" -eq 2 ] || { echo "FAIL: exit $rc, expected 2"; exit 1; }
[ "$(wc -l <"$tmp/err")" -eq 1 ] || { echo "FAIL: not one line on stderr"; exit 1; }
grep -q "\[mujoco\] step_s (integrator = rk4): read '0.02' s" "$tmp/err" ||
  { echo "FAIL: the key and the value read not named"; exit 1; }
grep -q 'wheel hop' "$tmp/err" || { echo "FAIL: the reason not named"; exit 1; }
grep -q 'accepted: step_s below' "$tmp/err" || { echo "FAIL: no step that works"; exit 1; }
[ ! -e "$tmp/r" ] || { echo "FAIL: --out was written before the refusal"; exit 1; }
# the step the message accepts runs to a verdict
ok=$(sed -n 's/.*accepted: step_s below \([0-9.e-]*\) s.*/\1/p' "$tmp/err")
[ -n "$ok" ] || { echo "FAIL: no step read from the message"; exit 1; }
"$px" run "$src/examples/paper-knm.ini" --set run.duration_s=4 --set run.output_hz=50 \
  --set mujoco.step_s=0.01 --out "$tmp/r2" >/dev/null 2>"$tmp/err2"
rc=$?
[ "$rc" -le 1 ] || { cat "$tmp/err2"; echo "FAIL: 10 ms (below $ok s) exit $rc"; exit 1; }
echo PASS
