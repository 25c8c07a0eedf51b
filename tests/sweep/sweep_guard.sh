#!/bin/sh
# pitchx sweep's guard, resume digest and early refusals: sh sweep_guard.sh MODE PITCHX
#   guard:   a case the run's cost guard refuses (mbd.step_s = 1e-12, run.duration_s = 1e5)
#            refuses the sweep at once, exit 2, naming the case and the key, nothing written;
#            a sweep whose cases pass one by one but whose total is above the limit is refused
#            unless --allow-long, which the Slurm script passes on; a grid of 1e7 and one of
#            1e9 cases are refused at once
#   digest:  --resume after a --set or an edit of the base INI re-runs the cases (a FAIL where
#            the old results said PASS); --gather refuses the stale case, exit 2, naming it;
#            sweep.json lists the user's --set lines; the last line escapes control bytes
#   refuse:  a bad user --set (also with --slurm --dry-run), unknown --axes, an --out that
#            cannot be made (a read-only current folder), --slurm without a cluster: exit 2,
#            one line, nothing written
set -u
mode=$1 px=$2
work=$(mktemp -d /tmp/pitchx-sweep-guard.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$work" || exit 1
lines() { wc -l <"$1" | tr -d ' '; }

case $mode in
guard)
  # the fixed step (at step = adaptive, the default, a step_s below min_step_s is refused by
  # the base's own check of each value): the paper-knm station in a base file
  printf '[station]\nsprung_mass_kg = 2000\nunsprung_mass_kg = 250\ntire_stiffness_N_per_m = 8e6\ntorsion_stiffness_Nm_per_rad = 10050\ntorsion_damping_Nms_per_rad = 1000\nhinge_to_station_m = 3\narm_length_m = 0.35\nrebound_angle_deg = 42\npivot_drop_m = 0.25\n[mbd]\nstep = fixed\n' >fixed.ini
  printf '[sweep]\nbase = fixed.ini\nmbd.step_s = 5e-5, 1e-12\n' >step.ini
  timeout 60 "$px" sweep step.ini --set run.duration_s=1 --out o1 2>o1.err
  rc=$?
  [ $rc -eq 2 ] || fail "mbd.step_s = 1e-12: exit $rc, expected 2: $(cat o1.err)"
  grep -q 'step.ini: case 1 (mbd.step_s=1e-12): .*ODE engine steps' o1.err ||
    fail "the refusal names neither the case nor the key: $(cat o1.err)"
  [ "$(lines o1.err)" -eq 1 ] || fail "not one line: $(cat o1.err)"
  [ -e o1 ] && fail "a refused sweep wrote its folder"
  printf '[sweep]\nbase = paper-knm\nrun.duration_s = 1, 1e5\n' >dur.ini
  timeout 60 "$px" sweep dur.ini --out o2 2>o2.err
  rc=$?
  [ $rc -eq 2 ] || fail "run.duration_s = 1e5: exit $rc: $(cat o2.err)"
  grep -q 'case 1 (run.duration_s=1e5): .*in memory' o2.err || fail "duration: $(cat o2.err)"
  [ -e o2 ] && fail "a refused sweep wrote its folder"
  # 10 000 cases of 600 s: each passes the run's guard (about 14.5 s estimated at the default
  # largest ODE step, 1e-4 s), together about 1.45e5 s of case time, above the 1e5 s limit
  printf '[sweep]\nbase = paper-knm\nterrain.speed_kmh = 1:1:100\nmbd.erp = 0:0.01:0.99\n' >many.ini
  timeout 120 "$px" sweep many.ini --set run.duration_s=600 --out o3 2>o3.err
  rc=$?
  [ $rc -eq 2 ] || fail "10000 cases of 600 s: exit $rc: $(cat o3.err)"
  grep -q "many.ini: the sweep's 10000 cases would take an estimated .* seconds of case time" o3.err ||
    fail "the total: $(cat o3.err)"
  [ -e o3 ] && fail "a refused sweep wrote its folder"
  timeout 120 env PATH=/nonexistent "$px" sweep many.ini --set run.duration_s=600 --out o3 \
    --allow-long --slurm --dry-run >o3.sh 2>o3.err || fail "--allow-long: exit $? $(cat o3.err)"
  grep -q "'--allow-long'" o3.sh || fail "the Slurm tasks do not get --allow-long: $(cat o3.sh)"
  # the count alone refuses these, before one case is made
  printf '[sweep]\nbase = paper-knm\nterrain.speed_kmh = 1:1:10000\nmbd.erp = 0:0.001:0.999\n' >e7.ini
  timeout 20 "$px" sweep e7.ini --max-cases 10000000 --out o4 2>o4.err
  rc=$?
  [ $rc -eq 2 ] || fail "1e7 cases: exit $rc: $(cat o4.err)"
  grep -q "the sweep's 10000000 cases would take at least .* in memory" o4.err || fail "1e7: $(cat o4.err)"
  printf '[sweep]\nbase = paper-knm\nterrain.speed_kmh = 1:0.00001:10000.99999\n' >e9.ini
  timeout 20 "$px" sweep e9.ini --max-cases 1000000000 --out o5 2>o5.err
  rc=$?
  [ $rc -eq 2 ] || fail "1e9 cases: exit $rc: $(cat o5.err)"
  grep -q "the sweep's 1000000000 cases" o5.err || fail "1e9: $(cat o5.err)"
  [ -e o4 ] || [ -e o5 ] && fail "a refused sweep wrote its folder"
  echo ok
  ;;
digest)
  # two 1-s cases; compare.peak_tol_rel = 0 makes every case fail
  cat >base.ini <<'INI'
[station]
sprung_mass_kg = 2000
unsprung_mass_kg = 250
tire_stiffness_N_per_m = 8000e3
torsion_stiffness_Nm_per_rad = 10.05e3
torsion_damping_Nms_per_rad = 1000
hinge_to_station_m = 3
arm_length_m = 0.35
rebound_angle_deg = 42
pivot_drop_m = 0.25
[run]
duration_s = 1
INI
  printf '[sweep]\nbase = base.ini\nterrain.speed_kmh = 10, 20\n' >d.ini
  "$px" sweep d.ini --deterministic --jobs 1 --out d 2>d.err || fail "first run: exit $? $(cat d.err)"
  "$px" sweep d.ini --deterministic --jobs 1 --resume --out d 2>r0.err || fail "plain resume"
  grep -q '^pitchx sweep: case' r0.err && fail "a resume without a change ran a case again"
  tr -d ' \n' <d/sweep.json >d0.json
  "$px" sweep d.ini --deterministic --jobs 1 --resume --out d --set compare.peak_tol_rel=0 \
    2>r1.err
  rc=$?
  [ $rc -eq 1 ] || fail "--resume after a --set that fails every case: exit $rc: $(cat r1.err)"
  [ "$(grep -c '^pitchx sweep: case [0-9] of 2' r1.err)" -eq 2 ] || fail "not re-run: $(cat r1.err)"
  grep -q '"config_digest": "[0-9a-f]\{16\}"' d/cases/0.json || fail "no digest in the case file"
  grep -q '"sets":\[\]' d0.json || fail "sweep.json: no empty sets list"
  tr -d ' \n' <d/sweep.json | grep -q '"sets":\["compare.peak_tol_rel=0"\]' ||
    fail "sweep.json: no --set"
  # the case files are now those of the --set: a --gather without it refuses them
  "$px" sweep d.ini --deterministic --jobs 1 --out d --gather 2>g.err
  rc=$?
  [ $rc -eq 2 ] || fail "--gather of stale cases: exit $rc, expected 2: $(cat g.err)"
  grep -q 'cases/0.json: made from another config' g.err || fail "--gather: $(cat g.err)"
  # a run report an earlier run kept is not taken for a re-run case's: case 0, the worst,
  # keeps its report ahead of time (its margin, of rms_rel, the smallest so far); re-run with
  # rms_tol_rel = 0.5 its margins are all larger, so it claims nothing, and the gathering must
  # not take the old runs/0/ for it
  "$px" sweep d.ini --deterministic --jobs 1 --out k 2>k.err || fail "k: exit $?"
  [ -f k/runs/0/report.json ] || fail "k: case 0 kept no report"
  "$px" sweep d.ini --deterministic --jobs 1 --resume --set compare.rms_tol_rel=0.5 --out k \
    2>k1.err || fail "k: --resume: exit $? $(cat k1.err)"
  for r in k/runs/*/report.json; do
    grep -q '"tolerance": 0.5,' "$r" || fail "$r: a report of the earlier config"
  done
  # the base edited: the same
  "$px" sweep d.ini --deterministic --jobs 1 --out e 2>e.err || fail "e: exit $?"
  printf '[compare]\npeak_tol_rel = 0\n' >>base.ini
  "$px" sweep d.ini --deterministic --jobs 1 --resume --out e 2>e1.err
  rc=$?
  [ $rc -eq 1 ] || fail "--resume after an edit of the base: exit $rc: $(cat e1.err)"
  # control bytes of the folder's name are escaped in the last line
  esc=$(printf 'x\033[31m')
  "$px" sweep d.ini --jobs 1 --out "$esc" 2>esc.err
  tail -n 1 esc.err | grep -q 'x\\x1b\[31m/' || fail "last line: $(tail -n 1 esc.err | od -c | head -3)"
  tail -n 1 esc.err | grep -q "$(printf '\033')" && fail "a raw ESC in the last line"
  echo ok
  ;;
refuse)
  printf '[sweep]\nbase = paper-knm\nterrain.speed_kmh = 10, 20\nmbd.erp = 0.2, 0.4\n' >s.ini
  for set in station.sprung_mass_kg=-5 garbage nosuch.key=1; do
    for extra in "" "--slurm --dry-run"; do
      # shellcheck disable=SC2086
      PATH=/nonexistent "$px" sweep s.ini --set run.duration_s=1 --set "$set" --out x $extra \
        >x.out 2>x.err
      rc=$?
      [ $rc -eq 2 ] || fail "--set $set $extra: exit $rc: $(cat x.err)"
      [ "$(lines x.err)" -eq 1 ] || fail "--set $set $extra: not one line: $(cat x.err)"
      grep -q -- '--set #2' x.err || fail "--set $set: not located: $(cat x.err)"
      [ -s x.out ] && fail "--set $set $extra printed a script"
      [ -e x ] && fail "--set $set $extra wrote the folder"
    done
  done
  "$px" sweep s.ini --set run.duration_s=1 --out x --axes terrain.speed_kmh,nosuch 2>x.err
  rc=$?
  [ $rc -eq 2 ] || fail "--axes with an unknown key: exit $rc"
  grep -q 'accepted: KEY,KEY, two different factors of s.ini: terrain.speed_kmh, mbd.erp' x.err ||
    fail "--axes: $(cat x.err)"
  [ -e x ] && fail "--axes wrote the folder"
  # a current folder nobody may write into, even root: the default --out cannot be made
  (cd /proc && "$px" sweep "$work/s.ini" --set run.duration_s=1) 2>ro.err
  rc=$?
  [ $rc -eq 2 ] || fail "a read-only current folder: exit $rc: $(cat ro.err)"
  # --slurm with no cluster: exit 2 with what to do, before anything is written; an sbatch
  # and scontrol that fail as Slurm's do without a configuration
  mkdir bin
  for t in sbatch scontrol; do
    printf '#!/bin/sh\necho "%s: fatal: Could not establish a configuration source" >&2\nexit 1\n' \
      $t >bin/$t
    chmod +x bin/$t
  done
  PATH="$work/bin:$PATH" "$px" sweep s.ini --set run.duration_s=1 --out sl --slurm --wait \
    2>sl.err
  rc=$?
  [ $rc -eq 2 ] || fail "--slurm --wait without a cluster: exit $rc: $(cat sl.err)"
  grep -q 'SLURM_CONF.*scripts/slurm-local start' sl.err || fail "no advice: $(cat sl.err)"
  [ -e sl ] && fail "--slurm without a cluster wrote its folder"
  rm bin/scontrol # then sbatch's own failure: nothing was submitted
  PATH="$work/bin:$PATH" "$px" sweep s.ini --set run.duration_s=1 --out sl --slurm --wait \
    2>sl.err
  rc=$?
  [ $rc -eq 2 ] || fail "sbatch failing: exit $rc: $(cat sl.err)"
  grep -q 'nothing was submitted.*SLURM_CONF' sl.err || fail "sbatch failing: $(cat sl.err)"
  SLURM_CONF=/nonexistent/slurm.conf "$px" sweep s.ini --out sl2 --slurm 2>sl.err
  rc=$?
  [ $rc -eq 2 ] || fail "SLURM_CONF naming no file: exit $rc: $(cat sl.err)"
  [ -e sl2 ] && fail "SLURM_CONF naming no file: wrote the folder"
  echo ok
  ;;
*)
  fail "unknown mode $mode"
  ;;
esac
