#!/bin/sh
# The output folder of pitchx sweep (docs/hardening.md, "Output folders of sweep and ride"):
# sh sweepfs.sh MODE PITCHX
#   links: a symbolic link, FIFO, device or oversized file where the sweep keeps its own entry
#          (cases/, runs/, a case file, cases/.worst-margin, sweep.csv, the lock file) is
#          refused with exit 2 before any work, naming the path, and nothing outside --out
#          changes; nothing hangs (every command under a 60 s timeout); a link made in place
#          of cases/ while a sweep runs is not followed either
#   lock:  a second sweep into a folder being written is refused at once (exit 2, the holder's
#          pid named); shards of one sweep write together, a shard of another sweep is refused;
#          after kill -9 of the holder the folder is free again
#   disk:  under a file size limit the worst case's report cannot be written: exit 3 naming
#          it, sweep.json names no report, and every case's result and the summary still agree
#   other: a sweep into run's output folder is refused (exit 2) and leaves it as it was; run
#          into a sweep's folder says it is a sweep's
#   cmdlock: run, ride and paper into a folder that run writes are refused at once (exit 2, the
#          holder's pid); the lock file goes with its holder, and a leftover of kill -9 with the
#          next writer
set -u
mode=$1 px=$2
work=$(mktemp -d /tmp/pitchx-sweepfs.XXXXXX)
trap 'kill -9 $bg $bg2 2>/dev/null; rm -rf "$work"' EXIT
bg= bg2=
fail() { echo "FAIL: $*"; exit 1; }
cd "$work" || exit 1
cat >s.ini <<'INI'
[sweep]
base = paper-knm
terrain.speed_kmh = 10, 20
INI
sw() { # DIR [options]: the 2-case sweep, 0.5 s each, at most 60 s
  d=$1
  shift
  timeout 60 "$px" sweep s.ini --set run.duration_s=0.5 --deterministic --out "$d" "$@" 2>err
}
refused() { # RC WHAT PATTERN: exit 2 and the pattern in the one-line message
  [ "$1" -eq 2 ] || fail "$2: exit $1 (expected 2: refused before any work): $(cat err)"
  grep -q "$3" err || fail "$2: message without '$3': $(cat err)"
}
digest() { # a listing of every entry under $1 with its type, size and content's checksum
  find "$1" -exec ls -ld --time-style=+ {} + | awk '{print $1, $5, $NF}' | sort
  find "$1" -type f -exec md5sum {} + | sort
}

case $mode in
links)
  sw o || fail "first sweep: exit $? $(cat err)"
  mkdir user
  echo user0 >user/0.json
  echo user5 >user/5.json
  echo "my report" >user/report.html
  before=$(digest user)
  # cases/ a link to the user's folder: a fresh sweep used to delete 5.json, overwrite 0.json
  mv o/cases o/cases.real
  ln -s ../user o/cases
  sw o
  refused $? "cases/ a link" "'o/cases' is a symbolic link"
  [ "$(digest user)" = "$before" ] || fail "cases/ a link: the user's folder changed"
  rm o/cases
  mv o/cases.real o/cases
  # cases/.worst-margin a link to a user file: --resume used to overwrite it with a number
  rm -f o/cases/.worst-margin o/cases/1.json
  ln -s ../../user/0.json o/cases/.worst-margin
  sw o --resume
  refused $? ".worst-margin a link" "'o/cases/.worst-margin' is a symbolic link"
  [ "$(digest user)" = "$before" ] || fail ".worst-margin a link: the user's file changed"
  rm o/cases/.worst-margin
  # runs/ a link: the worst case's report used to be written (and linked) in the user's folder
  mv o/runs o/runs.real
  ln -s ../user o/runs
  sw o --resume
  refused $? "runs/ a link" "'o/runs' is a symbolic link"
  [ "$(digest user)" = "$before" ] || fail "runs/ a link: the user's folder changed"
  rm o/runs
  mv o/runs.real o/runs
  # a FIFO, /dev/zero and an oversized file as a case file: --resume and --gather used to hang
  # or grow without bound
  mkfifo o/cases/1.json
  sw o --resume
  refused $? "a FIFO case file, --resume" "'o/cases/1.json' is a FIFO"
  sw o --gather
  refused $? "a FIFO case file, --gather" "'o/cases/1.json' is a FIFO"
  rm o/cases/1.json
  ln -s /dev/zero o/cases/1.json
  sw o --gather
  refused $? "/dev/zero as a case file" "'o/cases/1.json' is a symbolic link"
  rm o/cases/1.json
  head -c 1048577 /dev/zero >o/cases/1.json
  sw o --gather
  refused $? "a case file over the cap" "at most 1048576 bytes"
  rm o/cases/1.json
  # a FIFO as sweep.csv (written in place, blocking) and a link as the lock file
  mv o/sweep.csv o/sweep.csv.real
  mkfifo o/sweep.csv
  sw o --resume
  refused $? "a FIFO as sweep.csv" "'o/sweep.csv' is a FIFO"
  rm o/sweep.csv
  ln -s ../user/5.json o/.pitchx-lock 2>/dev/null || {
    rm -f o/.pitchx-lock
    ln -s ../user/5.json o/.pitchx-lock
  }
  sw o --resume
  refused $? "a link as the lock file" "'o/.pitchx-lock' is a symbolic link"
  [ "$(digest user)" = "$before" ] || fail "the lock file a link: the user's file changed"
  rm o/.pitchx-lock
  # a hard link to a user's file as a file written in place (the worst margin, the lock)
  rm -f o/cases/1.json
  ln user/5.json o/cases/.worst-margin
  sw o --resume
  refused $? ".worst-margin a hard link" "'o/cases/.worst-margin' has 2 names"
  rm o/cases/.worst-margin
  rm -f o/.pitchx-lock
  ln user/5.json o/.pitchx-lock
  sw o --resume
  refused $? "the lock file a hard link" "'o/.pitchx-lock' has 2 names"
  rm o/.pitchx-lock
  [ "$(digest user)" = "$before" ] || fail "a hard link: the user's file changed"
  # once the folder holds only its own kinds again, the sweep completes it
  sw o --resume || fail "--resume after the repairs: exit $? $(cat err)"
  [ -f o/cases/1.json ] || fail "--resume did not run case 1"
  # cases/ replaced by a link while the sweep runs (after its first case): the later cases
  # write nothing through it (they are errors; the user's folder stays empty)
  mkdir mid
  printf '[sweep]\nbase = paper-knm\nterrain.speed_kmh = 10, 20, 30\n' >s3.ini
  timeout 120 "$px" sweep s3.ini --set run.duration_s=3 --out w --jobs 1 2>w.err &
  bg=$!
  i=0
  until ls w/cases 2>/dev/null | grep -q '^[0-9]*\.json$'; do
    i=$((i + 1))
    [ $i -lt 1200 ] || fail "the 3-case sweep wrote no case: $(cat w.err)"
    sleep 0.05
  done
  mv w/cases w/cases.real
  ln -s ../mid w/cases
  wait $bg
  bg=
  [ -z "$(ls -A mid)" ] || fail "a link made while the sweep ran was followed: $(ls -A mid)"
  grep -q "w/cases: became a symbolic link while the sweep ran" w.err || fail "$(cat w.err)"
  ;;
lock)
  # A: the 2 cases of 4 s one after the other; B, another sweep (other --set), meanwhile
  "$px" sweep s.ini --set run.duration_s=4 --deterministic --out o --jobs 1 2>a.err &
  bg=$!
  i=0
  until [ -d o/cases ] && grep -q "^pid $bg\$" o/.pitchx-lock 2>/dev/null; do
    i=$((i + 1))
    [ $i -lt 300 ] || fail "sweep A: no lock file naming its pid $bg: $(cat a.err)"
    sleep 0.1
  done
  sw o
  refused $? "a second sweep into a folder being written" "being written by pid $bg "
  [ -f o/sweep.csv ] && fail "the refused sweep wrote sweep.csv"
  sw o --gather
  refused $? "--gather while a sweep writes" "being written by pid $bg "
  sw o --shard 0/2
  refused $? "a shard while a sweep writes" "being written by pid $bg "
  # kill -9 of A: the kernel drops its lock, so the folder is free at once
  kill -9 $bg
  wait $bg 2>/dev/null
  sw o || fail "a sweep after kill -9 of the holder: exit $? $(cat err)"
  # shards of one sweep together; a shard of another sweep meanwhile is refused
  rm -rf o
  "$px" sweep s.ini --set run.duration_s=4 --deterministic --out o --shard 0/2 2>a.err &
  bg=$!
  i=0
  until grep -q "^pid $bg\$" o/.pitchx-lock 2>/dev/null; do
    i=$((i + 1))
    [ $i -lt 300 ] || fail "shard 0/2: no lock file naming its pid: $(cat a.err)"
    sleep 0.1
  done
  "$px" sweep s.ini --set run.duration_s=4 --deterministic --out o --shard 1/2 2>b.err &
  bg2=$!
  timeout 60 "$px" sweep s.ini --set run.duration_s=3 --deterministic --out o --shard 1/2 2>err
  refused $? "a shard of another sweep" "the shards of another sweep"
  wait $bg || fail "shard 0/2: exit $? $(cat a.err)"
  wait $bg2 || fail "shard 1/2 beside shard 0/2 of the same sweep: exit $? $(cat b.err)"
  bg=
  timeout 60 "$px" sweep s.ini --set run.duration_s=4 --deterministic --out o --gather 2>err ||
    fail "--gather after the shards: exit $? $(cat err)"
  [ "$(grep -c ',pass,0,' o/sweep.csv)" -eq 2 ] || fail "the shards' sweep: $(cat o/sweep.csv)"
  ;;
disk)
  # 400 blocks per file (200 or 400 kB, as the shell counts them): a case's result fits, its
  # full run report (10 s of traces, about 650 kB) does not
  (ulimit -f 400 && exec timeout 120 "$px" sweep s.ini --set run.duration_s=10 --deterministic \
    --out o --jobs 1) 2>err
  rc=$?
  [ $rc -eq 3 ] || fail "a worst case whose report cannot be written: exit $rc, not 3: $(cat err)"
  grep -q "o/runs/[01]/report.html: the worst case's full run report could not be written" err ||
    fail "the message does not name the report: $(cat err)"
  grep -q '\.pxt-' err && fail "a message names a temporary: $(cat err)"
  for i in 0 1; do
    grep -q '"status": "pass"' o/cases/$i.json || fail "case $i's result: $(cat o/cases/$i.json)"
  done
  grep -q '"run_report": null' o/sweep.json || fail "sweep.json links a report that is not there"
  grep -q '"run_report": "runs/' o/sweep.json && fail "sweep.json links a missing report"
  grep -q '"pass": 2,' o/sweep.json || fail "sweep.json's summary: $(grep -A5 summary o/sweep.json)"
  [ "$(grep -c ',pass,0,' o/sweep.csv)" -eq 2 ] || fail "sweep.csv: $(cat o/sweep.csv)"
  # 24 blocks: sweep.json or sweep.html cannot be written either; the sweep says which (it
  # used to die of SIGXFSZ without a word, a temporary left behind)
  (ulimit -f 24 && exec timeout 120 "$px" sweep s.ini --set run.duration_s=0.5 --deterministic \
    --out q --jobs 1) 2>err
  rc=$?
  [ $rc -eq 3 ] || fail "a summary past the file size limit: exit $rc, not 3: $(cat err)"
  grep -q "q/sweep\.\(json\|html\).*File too large" err || fail "no summary named: $(cat err)"
  [ "$(ls -a q | grep -c '^\.pxt-')" -eq 0 ] || fail "a temporary stayed: $(ls -a q)"
  ;;
other)
  timeout 60 "$px" run paper-knm --set run.duration_s=0.3 --out r 2>err ||
    fail "run: exit $? $(cat err)"
  before=$(digest r)
  sw r
  refused $? "a sweep into run's folder" "'r' is the output folder of 'pitchx run"
  [ "$(digest r)" = "$before" ] || fail "the refused sweep changed run's folder"
  # --out a link to run's folder: refused before the run (it used to fail after the work,
  # "exists and is not a folder")
  ln -s r lnk
  timeout 60 "$px" run paper-knm --set run.duration_s=0.3 --out lnk 2>err
  refused $? "run --out a link to a folder" "'lnk' is a symbolic link"
  [ "$(digest r)" = "$before" ] || fail "run --out a link changed the folder"
  sw o || fail "sweep: exit $? $(cat err)"
  timeout 60 "$px" run paper-knm --set run.duration_s=0.3 --out o 2>err
  refused $? "run into a sweep's folder" "holds a sweep's results"
  grep -q "which pitchx did not write" err && fail "run says pitchx did not write its own file"
  ;;
cmdlock)
  # run writes r/ (built beside it, the lock file .pxl-HASH in the folder that holds r)
  "$px" run paper-knm --set run.duration_s=20 --out r 2>a.err &
  bg=$!
  i=0
  until grep -qs "^pid $bg\$" .pxl-*; do
    i=$((i + 1))
    [ $i -lt 300 ] || fail "run: no lock file naming its pid $bg: $(ls -a) $(cat a.err)"
    sleep 0.1
  done
  for cmd in "run paper-knm --set run.duration_s=0.2" "ride paper-knm" "paper --set run.duration_s=0.2"; do
    timeout 60 $px $cmd --out ./r 2>err
    refused $? "$cmd into a folder run writes" "being written by pid $bg "
  done
  wait $bg || fail "run: exit $? $(cat a.err)"
  bg=
  [ "$(ls -a | grep -c '^\.pxl-')" -eq 0 ] || fail "the lock file stayed: $(ls -a)"
  # kill -9 leaves the lock file, which holds nothing: the next writer goes ahead and removes it
  "$px" run paper-knm --set run.duration_s=8 --out r 2>a.err &
  bg=$!
  i=0
  until grep -qs "^pid $bg\$" .pxl-*; do
    i=$((i + 1))
    [ $i -lt 300 ] || fail "run: no lock file naming its pid $bg"
    sleep 0.1
  done
  kill -9 $bg
  wait $bg 2>/dev/null
  bg=
  timeout 60 "$px" run paper-knm --set run.duration_s=0.2 --out r 2>err ||
    fail "run after kill -9 of the holder: exit $? $(cat err)"
  [ "$(ls -a | grep -c '^\.p')" -eq 0 ] || fail "leftovers of kill -9 stayed: $(ls -a)"
  ;;
*) fail "unknown mode $mode" ;;
esac
echo "ok: $mode"
