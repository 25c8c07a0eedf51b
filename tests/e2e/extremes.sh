#!/bin/sh
# Stations at the ends of the key table's physical ranges through `pitchx run --out`
# (docs/config.md, "Physical ranges" and "Steps the station can run at"): every config is
# either refused before any work (exit 2, one line naming the key and what is accepted,
# nothing written) or runs (exit 0 or 1); none may end with exit 3 and "reduce step_s", the
# hint a number outside any sensible range used to get after the work (issue 18).
# usage: extremes.sh PITCHX
px=$1
[ -x "$px" ] || { echo "skip: no pitchx at '$px'"; exit 77; }
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# refused before work: the value read and the range (or the step that would work)
refused() { # NEEDLE SET...
  needle=$1
  shift
  args=""
  for s in "$@"; do args="$args --set $s"; done
  # shellcheck disable=SC2086
  "$px" run paper-knm --set run.duration_s=1 $args --out o >out.txt 2>err.txt
  rc=$?
  echo "refused? $* -> exit $rc: $(cat err.txt)"
  [ $rc -eq 2 ] || fail "$*: exit $rc, expected 2"
  [ "$(wc -l <err.txt)" -eq 1 ] || fail "$*: not one line on stderr"
  grep -q "accepted: " err.txt || fail "$*: no 'accepted:'"
  grep -qF "$needle" err.txt || fail "$*: lacks '$needle'"
  [ -e o ] && fail "$*: wrote o"
  rm -rf o o.error
}

# accepted: runs to a verdict (0 or 1), never exit 3
runs() { # SET...
  args=""
  for s in "$@"; do args="$args --set $s"; done
  # shellcheck disable=SC2086
  "$px" run paper-knm --set run.duration_s=1 $args --out o >out.txt 2>err.txt
  rc=$?
  echo "runs? $* -> exit $rc"
  [ $rc -eq 0 ] || [ $rc -eq 1 ] || fail "$*: exit $rc: $(grep -v 'note:' err.txt | head -2)"
  grep -q "reduce step_s" err.txt && fail "$*: says reduce step_s"
  [ -f o/report.json ] || fail "$*: no o/report.json"
  rm -rf o o.error
}

# issue 18's defect: masses far out, once exit 3 "reduce step_s" after the work
refused "[station] sprung_mass_kg: read '1e300'; accepted: a finite number in [1, 1e+07] (kg)" \
  station.sprung_mass_kg=1e300
refused "read '1e-300'; accepted: a finite number in [1, 1e+07] (kg)" station.sprung_mass_kg=1e-300
refused "[station] tire_stiffness_N_per_m: read '1e12'" station.tire_stiffness_N_per_m=1e12
refused "[mbd] arm_inertia_kgm2: read '1e6'" mbd.arm_inertia_kgm2=1e6
# steps the wheel hop cannot be held at: the old runaway of the e2e tests, a short arm at the
# default step, a coarse rk4; each with the step that works
refused "[mbd] step_s: read '0.05' s; the wheel hop" run.output_hz=20 mbd.step_s=0.05 \
  station.tire_stiffness_N_per_m=8e9
refused "accepted: step_s below 4.16e-05 s" station.arm_length_m=0.01
refused "[analytic] max_step_s (integrator = rk4): read '0.02' s" analytic.integrator=rk4 \
  analytic.max_step_s=0.02
# the MuJoCo engine's fixed step against the same wheel hop (it ran away in its settling, exit 3,
# after the other engines' work): refused at load with a step that divides 1/output_hz
refused "[mujoco] step_s (integrator = rk4): read '0.001' s; the wheel hop" \
  station.tire_stiffness_N_per_m=1e11 mbd.step_s=5e-5
# the ODE model's default largest step (step = adaptive, 1e-4 s) against the same hop
refused "[mbd] step_s: read '0.0001' s; the wheel hop" station.tire_stiffness_N_per_m=1e11
refused "accepted: step_s below 0.000389 s (80 % of that), e.g. 0.0002 s" \
  station.torsion_stiffness_Nm_per_rad=1e9
refused "[mujoco] step_s (integrator = euler): read '2e-4' s" station.unsprung_mass_kg=0.1 \
  mbd.step_s=1e-5 mujoco.integrator=euler mujoco.step_s=2e-4
# the ends of the ranges that run at the default step, and those that run at the step the
# refusal gives
runs station.sprung_mass_kg=1e7
runs station.sprung_mass_kg=1
runs station.tire_stiffness_N_per_m=1e11 mujoco.step_s=5e-5 mbd.step_s=5e-5
runs station.tire_stiffness_N_per_m=1e3
runs station.torsion_stiffness_Nm_per_rad=1e9 mujoco.step_s=2e-4
runs station.torsion_stiffness_Nm_per_rad=1
runs station.hinge_to_station_m=100
runs station.hinge_to_station_m=0.01
runs station.arm_length_m=10
runs station.arm_length_m=0.01 mbd.step_s=2.5e-5 mujoco.step_s=2.5e-5
runs station.unsprung_mass_kg=0.1 mbd.step_s=1e-5 mujoco.step_s=1e-5
runs station.pivot_drop_m=10
runs station.gravity_m_per_s2=100
runs station.gravity_m_per_s2=0.1
runs mbd.arm_inertia_kgm2=100
runs mbd.cfm=1e-5
runs analytic.atol=1e-20
runs analytic.atol=1
[ $fails -eq 0 ] || exit 1
echo ok
