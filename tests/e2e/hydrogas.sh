#!/bin/sh
# pitchx run paper-hsu (issue 22's hydro-gas strut) through the built binary: every model runs
# the strut and passes the default gates against the reference (exit 0); the reports say the
# suspension (report.md, report.html, report.json's assumptions) and every trace names its
# element column strut_torque_Nm; a strut whose gas empties in the arm's range is refused
# before any work (exit 2, one located line, nothing written).
# usage: hydrogas.sh PITCHX
px=$1
[ -x "$px" ] || { echo "skip: no pitchx at '$px'"; exit 77; }
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

"$px" run paper-hsu --set run.duration_s=10 --out o >out.txt 2>err.txt
rc=$?
grep -E "PASS|FAIL" err.txt
[ $rc -eq 0 ] || fail "run paper-hsu: exit $rc"
for pair in "ode vs analytic (gated): PASS" "mujoco vs analytic (gated): PASS"; do
  grep -qF "$pair" err.txt || fail "no '$pair'"
done
for f in report.md report.html report.json; do
  grep -q "Suspension: the hydro-gas strut" "o/$f" || fail "$f does not say the suspension"
done
for m in analytic ode mujoco; do
  head -1 "o/$m.csv" | grep -q ",strut_torque_Nm," || fail "$m.csv: no strut_torque_Nm column"
done

# MuJoCo's step with the strut: 0.5 ms unless step_s is given (at 1 ms its explicit orifice
# force misses krc-1in at 60 km/h: theta'' peak +0.74 %); the whole course at 60 km/h (18 s)
"$px" run paper-hsu --set terrain.profile=krc-1in --set terrain.speed_kmh=60 --set run.duration_s=18 \
  --out k >out.txt 2>err.txt
rc=$?
[ $rc -eq 0 ] || fail "paper-hsu on krc-1in at 60 km/h: exit $rc: $(grep -E 'FAIL' err.txt | head -3)"
grep -q '"step_s": 0.0005' k/report.json || grep -q 'step_s.*5e-4\|step_s.*0.0005' k/report.json ||
  fail "report.json: no MuJoCo step_s of 0.5 ms"
"$px" run paper-hsu --set terrain.profile=krc-1in --set terrain.speed_kmh=60 --set run.duration_s=18 \
  --set mujoco.step_s=1e-3 --out k1 >out.txt 2>err.txt
rc=$?
[ $rc -eq 1 ] || fail "the strut at 1 ms given: exit $rc, expected 1 (MuJoCo's peak off)"
grep -qF "mujoco vs analytic (gated): FAIL" err.txt || fail "the strut at 1 ms: no MuJoCo FAIL"

"$px" run paper-hsu --set hydrogas.gas_volume_m3=2e-4 --out r >out.txt 2>err.txt
rc=$?
[ $rc -eq 2 ] || fail "empty gas: exit $rc, expected 2"
grep -v "^pitchx: note:" err.txt >e1.txt
[ "$(wc -l <e1.txt)" -eq 1 ] || fail "empty gas: not one line: $(cat err.txt)"
grep -qF -- "--set #1: [hydrogas] gas_volume_m3: read '2e-4'" e1.txt || fail "not located: $(cat e1.txt)"
[ -e r ] && fail "empty gas: wrote r"
# the sweep varies the word-valued station.suspension (examples/sweep-suspension.ini's factor)
cat >s.ini <<'INI'
[sweep]
base = paper-knm
station.suspension = torsion, hydrogas
terrain.speed_kmh = 20
INI
"$px" sweep s.ini --set run.duration_s=2 --set terrain.profile=krc-1in --out sw --jobs 1 \
  --deterministic >out.txt 2>err.txt
rc=$?
[ $rc -eq 0 ] || fail "sweep of both suspensions: exit $rc: $(tail -2 err.txt)"
grep -q "^0,torsion,20," sw/sweep.csv || fail "sweep.csv: no torsion case"
grep -q "^1,hydrogas,20," sw/sweep.csv || fail "sweep.csv: no hydrogas case"

[ $fails -eq 0 ] && echo "hydrogas: all checks pass"
exit $((fails > 0))
