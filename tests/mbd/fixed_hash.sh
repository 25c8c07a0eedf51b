#!/bin/sh
# mbd_fixed_hash: [mbd] step = fixed gives the traces of the code before the adaptive step
# existed (and before it became the default), bit for bit. The hashes were taken from main 5a3663a's binary (before [mbd] step):
#   pitchx simulate paper-knm --model ode --set run.duration_s=3 | sha256sum
#   pitchx simulate paper --model ode --set run.duration_s=3 \
#     --set station.tire_contact=unilateral | sha256sum
# (the second with the printed k, the wheel lifting off 91 % of the time).
exe="$1"
[ -x "$exe" ] || exit 77
command -v sha256sum >/dev/null 2>&1 || exit 77
fail=0
# each with step_s given, and without it: step = fixed alone takes 5e-5 s (the default step_s,
# 1e-4 s, is the adaptive step's largest)
check() {
  want="$1"
  shift
  for step in "--set mbd.step_s=5e-5" ""; do
    # shellcheck disable=SC2086
    got=$("$exe" simulate "$@" --model ode --set run.duration_s=3 --set mbd.step=fixed $step \
      2>/dev/null | sha256sum | cut -d' ' -f1)
    if [ "$got" != "$want" ]; then
      echo "mbd_fixed_hash: pitchx simulate $* --set mbd.step=fixed $step: sha256 $got," \
        "expected $want"
      fail=1
    fi
  done
}
check 8ae5a64bfc1074599a863b7346202a0bc475cfefe6a2be91673f1e769f864e01 paper-knm
check d763b890d0e21c90d3741d8b475308809bef69b9af3361311a602960f3bc9454 paper \
  --set station.tire_contact=unilateral
# and the default is no longer the fixed step: the same run without step = fixed differs
got=$("$exe" simulate paper-knm --model ode --set run.duration_s=3 2>/dev/null | sha256sum |
  cut -d' ' -f1)
if [ "$got" = 8ae5a64bfc1074599a863b7346202a0bc475cfefe6a2be91673f1e769f864e01 ]; then
  echo "mbd_fixed_hash: pitchx simulate paper-knm at the defaults gives the fixed step's trace"
  fail=1
fi
exit $fail
