#!/bin/sh
# pitchx sweep end to end: sh sweep_cli.sh MODE PITCHX SRC [HAVE_MPI]
#   jobs:   the same 4-case sweep (2 speeds x 2 courses, 2 s) with --jobs 2 and --jobs 1 gives
#           byte-identical sweep.csv and sweep.json; the outputs' shape; sweep.json against its
#           schema (python3-jsonschema, skipped when missing); bad sweep files and usage exit 2
#           with nothing written
#   blowup: a case whose ODE engine cannot complete (settle_max_s at the key table's least:
#           settling gives up) is that case's error (exit 3, its message, its failure report)
#           while the others complete (a step that runs away is refused before work now)
#   resume: a sweep killed with SIGKILL half way, then --resume: the complete cases are not
#           run again and sweep.csv is byte-identical to an uninterrupted run's
#   slurm:  the same sweep as a job array on the cluster of $SLURM_CONF (scripts/slurm-local;
#           skipped, 77, when none answers) diffs equal to --jobs 2
#   mpi:    the same under mpirun -np 2 --mpi (skipped, 77, without an MPI build)
set -u
mode=$1 px=$2 src=$3 have_mpi=${4:-OFF}
work=$(mktemp -d /tmp/pitchx-sweep-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$work" || exit 1
cat >s4.ini <<'INI'
[sweep]
base = paper-knm
terrain.speed_kmh = 10, 20
terrain.profile = krc-1in, krc-2in
[slurm]
time_limit = 0-00:10:00
INI
run4() { # DIR [options]: the 4-case sweep, 2 s each
  d=$1
  shift
  "$px" sweep s4.ini --set run.duration_s=2 --deterministic --out "$d" "$@" 2>"$d.err"
}
ncases() { # DIR: its complete case files
  ls "$1/cases" 2>/dev/null | grep -c '^[0-9]*\.json$'
}
wait_cases() { # DIR N WHAT [LOG]: until DIR has N case files, at most 60 s
  i=0
  while [ "$(ncases "$1")" -lt "$2" ]; do
    i=$((i + 1))
    [ $i -lt 600 ] || fail "$3${4:+: $(cat "$4")}"
    sleep 0.1
  done
}
wait_ended() { # -g|-s ID TENTHS WHAT: until no process of the group or session runs
  i=0
  while ps -o stat= "$1" "$2" | grep -qv '^Z'; do # zombies wait for init: they do not run
    i=$((i + 1))
    [ $i -lt "$3" ] || {
      pkill -KILL "$1" "$2"
      fail "$4"
    }
    sleep 0.1
  done
}
mpi_env() { # the command as root may run mpirun (CI runs as root)
  env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "$@"
}

case $mode in
jobs)
  run4 j2 --jobs 2 || fail "--jobs 2: exit $? $(cat j2.err)"
  run4 j1 --jobs 1 || fail "--jobs 1: exit $?"
  cmp j1/sweep.csv j2/sweep.csv || fail "sweep.csv differs between --jobs 1 and 2"
  cmp j1/sweep.json j2/sweep.json || fail "sweep.json differs between --jobs 1 and 2"
  [ "$(wc -l <j2/sweep.csv)" -eq 5 ] || fail "sweep.csv: not a header and 4 rows"
  head -1 j2/sweep.csv | grep -q '^case_id,terrain.speed_kmh,terrain.profile,' || fail "header"
  # every case in its own file, and the swept values in each row
  for i in 0 1 2 3; do [ -f "j2/cases/$i.json" ] || fail "no cases/$i.json"; done
  sed -n 2p j2/sweep.csv | grep -q '^0,10,krc-1in,' || fail "row 0: $(sed -n 2p j2/sweep.csv)"
  sed -n 5p j2/sweep.csv | grep -q '^3,20,krc-2in,' || fail "row 3"
  # times are 0 under --deterministic; progress: a line per case
  [ "$(grep -c '^pitchx sweep: case [1-4] of 4 ' j2.err)" -eq 4 ] || fail "progress: $(cat j2.err)"
  grep -c '<testcase ' j2/junit.xml | grep -qx 4 || fail "junit: not 4 test cases"
  grep -q 'name="terrain.speed_kmh=20 terrain.profile=krc-2in"' j2/junit.xml || fail "junit names"
  grep -q 'runs/[0-3]/report.html' j2/sweep.html || fail "sweep.html: no link to the worst case"
  w=$(sed -n 's|.*"run_report": "runs/\([0-9]*\)/report.html".*|\1|p' j2/sweep.json)
  [ -f "j2/runs/$w/report.html" ] || fail "the worst case's report runs/$w/ is missing"
  # reports kept ahead of time for passing cases that are not the worst are gone, in both
  for d in j1 j2; do
    for r in "$d"/runs/*; do
      i=${r##*/}
      [ "$i" = "$w" ] || ! grep -q '"status": "pass"' "$d/cases/$i.json" ||
        fail "$d: runs/$i/ kept for a passing case that is not the worst ($w)"
    done
  done
  # the worst case was not run again while gathering: its result file is the one it wrote
  grep -q '"run_report": false' "j1/cases/$w.json" || fail "the worst case was re-run"
  grep -q '<rect ' j2/sweep.html || fail "sweep.html: no heat map"
  if python3 -c 'import jsonschema' 2>/dev/null; then
    python3 - "$src/reports/schema/sweep.schema.json" j2/sweep.json <<'PY' || fail "schema"
import json, sys, jsonschema
jsonschema.validate(json.load(open(sys.argv[2])), json.load(open(sys.argv[1])))
PY
  fi
  # --resume with every case complete runs nothing and gives the same files
  run4 j2 --jobs 2 --resume || fail "--resume"
  grep -q 'case 1 of' j2.err && fail "--resume ran a complete case again"
  cmp j1/sweep.csv j2/sweep.csv || fail "sweep.csv changed on --resume"
  # a missing case: the gathering refuses (exit 2) and names it, unless --partial
  rm j2/cases/2.json j2/sweep.csv
  "$px" sweep s4.ini --set run.duration_s=2 --deterministic --out j2 --gather 2>g.err
  [ $? -eq 2 ] || fail "--gather with a missing case: not exit 2"
  grep -q '(case ids 2)' g.err || fail "missing case not named: $(cat g.err)"
  [ -e j2/sweep.csv ] && fail "summarized with a missing case"
  "$px" sweep s4.ini --set run.duration_s=2 --deterministic --out j2 --gather --partial 2>/dev/null
  [ $? -eq 3 ] || fail "--partial with a missing case: not exit 3"
  sed -n 4p j2/sweep.csv | grep -q '^2,20,krc-1in,.*,missing,' || fail "row 2 not missing"
  # --shard 0/2 runs cases 0 and 2 only (and does not summarize)
  rm j2/sweep.csv
  "$px" sweep s4.ini --set run.duration_s=2 --deterministic --out j2 --resume --shard 0/2 \
    2>sh.err || fail "--shard 0/2"
  [ -f j2/cases/2.json ] || fail "--shard 0/2 did not run case 2"
  [ "$(grep -c 'case [0-9] of' sh.err)" -eq 1 ] || fail "--shard 0/2 --resume ran $(cat sh.err)"
  [ -e j2/sweep.csv ] && fail "--shard summarized"
  # bad input: exit 2 and nothing written
  printf '[sweep]\nbase = paper-knm\nterrain.sped_kmh = 5, 10\n' >bad.ini
  "$px" sweep bad.ini --out bad 2>bad.err
  [ $? -eq 2 ] || fail "a bad key: not exit 2"
  grep -q 'bad.ini:3: .*sped_kmh.*did you mean' bad.err || fail "message: $(cat bad.err)"
  [ -e bad ] && fail "a bad sweep file wrote something"
  printf '[sweep]\nbase = paper-knm\nterrain.speed_kmh = 60:5:5\n' >bad2.ini
  "$px" sweep bad2.ini --out bad 2>/dev/null
  [ $? -eq 2 ] || fail "an empty range: not exit 2"
  "$px" sweep s4.ini --out s4.ini 2>o.err
  [ $? -eq 2 ] || fail "--out over the sweep file: not exit 2"
  grep -q 'sweep file itself' o.err || fail "--out over the sweep file: $(cat o.err)"
  mkdir -p victim && echo mine >victim/thesis.tex
  "$px" sweep s4.ini --out victim 2>v.err
  [ $? -eq 2 ] || fail "--out over a folder of the user's: not exit 2"
  grep -q 'no pitchx sweep wrote' v.err || fail "--out over the user's folder: $(cat v.err)"
  [ "$(ls -A victim)" = thesis.tex ] || fail "--out over the user's folder changed it"
  "$px" sweep s4.ini --out x --jobs 0 2>/dev/null
  [ $? -eq 2 ] || fail "--jobs 0: not exit 2"
  PATH=/nonexistent "$px" sweep s4.ini --out x --slurm 2>s.err
  [ $? -eq 2 ] || fail "--slurm without sbatch: not exit 2"
  grep -q 'no sbatch on PATH' s.err || fail "--slurm without sbatch: $(cat s.err)"
  if [ "$have_mpi" != ON ]; then
    "$px" sweep s4.ini --out x --mpi 2>m.err
    [ $? -eq 2 ] || fail "--mpi without MPI: not exit 2"
  fi
  [ -e x ] && fail "a usage error wrote something"
  PATH=/nonexistent "$px" sweep s4.ini --out dry/run --slurm --dry-run >dry.sh 2>dry.err ||
    fail "--slurm --dry-run: exit $? $(cat dry.err)"
  grep -q '^#SBATCH' dry.sh || fail "--slurm --dry-run printed no batch script"
  grep -q "$PWD/dry/run" dry.sh || fail "--slurm --dry-run: the script does not name the folder"
  [ -e dry ] && fail "--slurm --dry-run made its --out folder"
  "$px" sweep s4.ini --set run.duration_s=2 --out y --max-cases 3 2>/dev/null
  [ $? -eq 2 ] || fail "--max-cases 3 of 4: not exit 2"
  [ -e y ] && fail "--max-cases refusal wrote something"
  echo ok
  ;;
blowup)
  printf '[sweep]\nbase = paper-knm\nmbd.settle_max_s = 30, 0.1, 20\n' >b.ini
  "$px" sweep b.ini --set run.duration_s=1 --deterministic --jobs 2 --out b 2>b.err
  rc=$?
  [ $rc -eq 3 ] || fail "exit $rc, expected 3: $(cat b.err)"
  sed -n 3p b/sweep.csv | grep -q '^1,0.1,.*,error,3,.*settling did not converge' ||
    fail "case 1: $(sed -n 3p b/sweep.csv)"
  for r in 2 4; do
    sed -n ${r}p b/sweep.csv | grep -q ',pass,0,\|,fail,1,' || fail "row $r did not complete"
  done
  [ -f b/runs/1/report.json ] || fail "no failure report for the blown-up case"
  grep -q '"error": 1' b/sweep.json || fail "sweep.json: not 1 error"
  echo ok
  ;;
resume)
  run4 whole --jobs 1 || fail "uninterrupted run: exit $?"
  setsid "$px" sweep s4.ini --set run.duration_s=2 --deterministic --jobs 1 --out cut \
    2>cut.err &
  pid=$!
  wait_cases cut 2 "no two cases after 60 s"
  kill -KILL -- -"$pid" 2>/dev/null || kill -KILL "$pid"
  wait "$pid" 2>/dev/null
  n=$(ncases cut)
  [ "$n" -lt 4 ] || fail "every case finished before the kill"
  [ -f cut/sweep.csv ] && fail "a killed sweep wrote sweep.csv"
  ls -l --time-style=+%s.%N cut/cases/0.json >before.txt
  run4 cut --jobs 1 --resume || fail "--resume: exit $?"
  ls -l --time-style=+%s.%N cut/cases/0.json >after.txt
  cmp before.txt after.txt || fail "--resume ran the complete case 0 again"
  [ "$(grep -c '^pitchx sweep: case [0-9] of' cut.err)" -eq $((4 - n)) ] || fail "resumed $(cat cut.err)"
  cmp whole/sweep.csv cut/sweep.csv || fail "sweep.csv after resume differs"
  echo "killed after $n cases; resumed; sweep.csv identical"
  # kill -9 of the sweep process alone: its workers and their engines die with it
  # 300 s at 3 km/h (250 m of each course): several seconds of CPU per case
  setsid "$px" sweep s4.ini --set terrain.speed_kmh=3 --set run.duration_s=300 --jobs 2 \
    --out orphans 2>/dev/null &
  pid=$!
  i=0
  while [ "$(pgrep -g "$pid" | wc -l)" -lt 5 ]; do # the sweep, 2 workers, 2 engines
    i=$((i + 1))
    [ $i -lt 600 ] || fail "the workers did not start in 60 s"
    sleep 0.1
  done
  kill -KILL "$pid"
  wait "$pid" 2>/dev/null
  wait_ended -g "$pid" 50 "processes of a sweep killed with -9 still run 5 s later"
  echo "kill -9 of the sweep: no worker or engine left"
  ;;
slurm)
  [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ] || { echo "skip: no SLURM_CONF"; exit 77; }
  command -v sbatch >/dev/null 2>&1 || { echo "skip: no sbatch"; exit 77; }
  timeout 20 sinfo -h >/dev/null 2>&1 || { echo "skip: no cluster answers"; exit 77; }
  run4 j2 --jobs 2 || fail "--jobs 2"
  timeout 300 "$px" sweep s4.ini --set run.duration_s=2 --deterministic --out sl --slurm \
    --wait --jobs 2 2>sl.err || fail "--slurm --wait: exit $? $(cat sl.err)"
  cmp j2/sweep.csv sl/sweep.csv || fail "sweep.csv differs between --jobs 2 and --slurm"
  [ "$(ls sl/slurm/*.out | wc -l)" -eq 2 ] || fail "not 2 array task logs"
  echo ok
  ;;
mpi)
  [ "$have_mpi" = ON ] || { echo "skip: built without MPI"; exit 77; }
  command -v mpirun >/dev/null 2>&1 || { echo "skip: no mpirun"; exit 77; }
  run4 j2 --jobs 2 || fail "--jobs 2"
  if [ -n "${PITCHX_MPI_NO_LEAK_CHECK:-}" ]; then
    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
    export ASAN_OPTIONS
  fi
  mpi_env timeout 300 mpirun --oversubscribe \
    -np 2 "$px" sweep s4.ini --set run.duration_s=2 --deterministic --out mp --mpi 2>mp.err ||
    fail "mpirun: exit $? $(cat mp.err)"
  cmp j2/sweep.csv mp/sweep.csv || fail "sweep.csv differs between --jobs 2 and --mpi"
  # -np 2 runs two cases at a time: rank 0 runs cases between its answers, beside rank 1
  [ "$(grep -c 'pitchx sweep: case .* of 4 (id ' mp.err)" -eq 4 ] || fail "not 4 progress lines: $(cat mp.err)"
  grep -q ', rank 0): done' mp.err || fail "rank 0 ran no case: $(cat mp.err)"
  grep -q ', rank 1): done' mp.err || fail "rank 1 ran no case: $(cat mp.err)"
  # kill -9 of mpirun half way: no rank or case process is left (mpirun gives each rank its own
  # process group, so the session is watched; Open MPI's ranks notice in about 2 s, and their
  # cases die with them), and --resume under mpirun finishes the sweep with the sweep.csv of an
  # uninterrupted run. 100 s at 3 km/h (83 m of each course): about 3.5 s per case, longer than
  # the ranks take to die, so the kill leaves cases to resume.
  long="--set terrain.speed_kmh=3 --set run.duration_s=100"
  # shellcheck disable=SC2086
  "$px" sweep s4.ini $long --deterministic --jobs 2 --out jl 2>jl.err || fail "--jobs 2, long"
  # shellcheck disable=SC2086
  setsid env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe \
    -np 2 "$px" sweep s4.ini $long --deterministic --out mk --mpi 2>mk.err &
  pid=$!
  wait_cases mk 1 "mpirun: no case after 60 s" mk.err
  kill -KILL "$pid"
  wait "$pid" 2>/dev/null
  wait_ended -s "$pid" 100 "processes of an mpirun killed with -9 still run 10 s later"
  # counted once nothing runs: a case that was ending as its rank died may have written its file
  n=$(ncases mk)
  [ "$n" -lt 4 ] || fail "mpirun: every case finished before the ranks died"
  [ -f mk/sweep.csv ] && fail "a killed mpirun sweep wrote sweep.csv"
  # shellcheck disable=SC2086
  mpi_env timeout 300 mpirun --oversubscribe \
    -np 2 "$px" sweep s4.ini $long --deterministic --out mk --mpi --resume 2>mk2.err ||
    fail "mpirun --resume: exit $? $(cat mk2.err)"
  [ "$(grep -c 'pitchx sweep: case .* of' mk2.err)" -eq $((4 - n)) ] ||
    fail "mpirun --resume ran other than the $((4 - n)) missing cases: $(cat mk2.err)"
  cmp jl/sweep.csv mk/sweep.csv || fail "sweep.csv after mpirun --resume differs"
  echo "mpirun killed after $n cases; nothing left running; resumed; sweep.csv identical"
  # a bad sweep file under mpirun: exit 2, nothing written, each rank's refusal told apart
  printf '[sweep]\nbase = paper-knm\nterrain.speed_kmh = 5:0:10\n' >bad.ini
  mpi_env timeout 120 mpirun --oversubscribe -np 2 "$px" sweep bad.ini --out mb --mpi 2>mb.err
  st=$?
  [ $st -eq 2 ] || fail "bad sweep file under mpirun: exit $st, not 2"
  [ ! -e mb ] || fail "bad sweep file under mpirun: mb/ was written"
  [ "$(grep -c '^pitchx: bad.ini:3: \[sweep\] terrain.speed_kmh' mb.err)" -eq 1 ] ||
    fail "rank 0's refusal not once: $(cat mb.err)"
  [ "$(grep -c '^pitchx: MPI rank 1: bad.ini:3: \[sweep\] terrain.speed_kmh' mb.err)" -eq 1 ] ||
    fail "rank 1's refusal not named: $(cat mb.err)"
  echo ok
  ;;
*) fail "unknown mode $mode" ;;
esac
