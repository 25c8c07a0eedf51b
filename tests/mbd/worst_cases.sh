#!/bin/sh
# mbd_worst_cases: the four worst cases of docs/envelope.md pass every default gate over their
# whole courses with [mbd] step = adaptive, step_s = 2e-4 (the setting docs/mbd.md
# recommends): krc-1in at 25 and 45 km/h, krc-4in at 60 km/h, krc-1p5in at 15 km/h (exit 0).
# The first-order fixed step of 5e-5 s fails the first of them (exit 1): the case
# discriminates. About 15 s of CPU.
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
  run 0 "${c%:*}-${c#*:}" --set terrain.profile="${c%:*}" --set terrain.speed_kmh="${c#*:}" \
    --set mbd.step=adaptive --set mbd.step_s=2e-4
done
run 1 fixed --set terrain.profile=krc-1in --set terrain.speed_kmh=25 --set mbd.step=fixed \
  --set mbd.step_s=5e-5
exit $fail
