#!/bin/sh
# Every line pitchx writes to stderr leaves in one write() of the whole line, so that lines of
# parallel processes (pool workers, MPI ranks, Slurm tasks sharing a log) never interleave.
# Watched with strace: for each command, every write(2, ...) must end in a newline, and there
# must be exactly one such write per line of stderr. Skipped (77) without strace.
# usage: oneline.sh PITCHX SRCDIR
px=$1
src=$2
command -v strace >/dev/null 2>&1 || {
  echo "SKIP: strace not installed (apt-get install strace)"
  exit 77
}
# LeakSanitizer cannot run under ptrace (a sanitized build): leaks are the suite's other tests'
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
fails=0
fail() {
  echo "FAIL: $*"
  fails=$((fails + 1))
}

# check NAME CMD...: runs CMD under strace -f, its stderr to NAME.err
check() {
  name=$1
  shift
  strace -f -qq -e trace=write -e signal=none -s 65536 -xx -o "$name.trace" "$@" \
    >"$name.out" 2>"$name.err"
  lines=$(wc -l <"$name.err")
  [ "$lines" -gt 0 ] || {
    fail "$name: nothing on stderr"
    return
  }
  # the writes to fd 2 (strace writes bytes as \xHH with -xx); "\x0a" before the closing quote
  # is a write that ends its line
  writes=$(grep -c 'write(2, ' "$name.trace")
  whole=$(grep 'write(2, ' "$name.trace" | grep -c '\\x0a", [0-9]*[) <]')
  [ "$writes" -eq "$whole" ] || {
    fail "$name: $((writes - whole)) of $writes writes to stderr end inside a line"
    grep 'write(2, ' "$name.trace" | grep -v '\\x0a", [0-9]*[) <]' | head -3
  }
  [ "$writes" -eq "$lines" ] ||
    fail "$name: $lines lines of stderr in $writes writes, not one write each"
  echo "$name: $lines lines, $writes writes"
}

printf '[station]\nsprung_mass_kg = -5\n' >bad.ini
check bad_config "$px" run bad.ini --out r1
check bad_set "$px" run paper-knm --set nosuch.key=1 --out r2
check no_command "$px"
check compare_missing "$px" compare nothing.csv nothing2.csv --out c1
check run_short "$px" run paper-knm --set run.duration_s=0.5 --out r3
printf '[sweep]\nbase = paper-knm\nrun.duration_s = 0.2\nterrain.speed_kmh = 10, 20\n' >s.ini
check sweep_pool "$px" sweep s.ini --jobs 2 --out s1
printf '[sweep]\nbase = paper-knm\nterrain.speed_kmh = 5:0:10\n' >sbad.ini
check sweep_bad "$px" sweep sbad.ini --out s2
[ "$fails" -eq 0 ] || exit 1
echo "every stderr line in one write"
