#!/bin/sh
# mbd_worst_cases: the four worst cases of docs/envelope.md pass every default gate over their
# whole courses at the defaults ([mbd] step = adaptive, step_s = 1e-4): krc-1in at 25 and
# 45 km/h, krc-4in at 60 km/h, krc-1p5in at 15 km/h (exit 0);
# and so does a lift-off case, paper-knm with the unilateral tyre (the wheel off the ground
# 32 % of the time: a step across every contact change), where the first-order fixed step
# fails theta'' gates even at 1.25e-5 s. The first-order fixed step of 5e-5 s fails krc-1in at
# 25 km/h (exit 1): the case discriminates. About 20 s of CPU. Seen to fail (all five adaptive
# runs exit 1) with the damper reading the engine's half-step-old rate.
exe="$1"
[ -x "$exe" ] || exit 77
dir=$(mktemp -d) || exit 77
trap 'rm -rf "$dir"' EXIT
base="$2"
fail=0
run() {
  want="$1"
  name="$2"
  shift 2
  "$exe" run "$base" --deterministic --out "$dir/$name" "$@" >/dev/null 2>"$dir/$name.err"
  got=$?
  if [ "$got" != "$want" ]; then
    echo "mbd_worst_cases: pitchx run $* exited $got, expected $want"
    tail -3 "$dir/$name.err"
    fail=1
  fi
}
for c in krc-1in:25 krc-1in:45 krc-4in:60 krc-1p5in:15; do
  run 0 "${c%:*}-${c#*:}" --set terrain.profile="${c%:*}" --set terrain.speed_kmh="${c#*:}"
done
base=paper-knm
run 0 liftoff --set station.tire_contact=unilateral
base="$2"
run 1 fixed --set terrain.profile=krc-1in --set terrain.speed_kmh=25 --set mbd.step=fixed \
  --set mbd.step_s=5e-5
exit $fail
