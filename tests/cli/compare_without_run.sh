#!/bin/sh
# pitchx compare from a binary that links no pipeline (cli_compare_only: cmd_compare.c and
# args.c on pitchx_pages, without pitchx_run) writes the same four reports as pitchx compare.
# usage: compare_without_run.sh PITCHX CLI_COMPARE_ONLY WORKDIR
set -eu
pitchx=$1 only=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
# the compare-only binary must not carry a symbol of run/ (run_begin: the pipeline)
if nm "$only" 2>/dev/null | grep -q ' T run_begin$'; then
  echo "cli_compare_only links run_begin (run/'s pipeline)" >&2
  exit 1
fi
"$pitchx" simulate paper-knm --set run.duration_s=0.5 --model analytic --out "$work/a.csv"
"$pitchx" simulate paper-knm --set run.duration_s=0.5 --set analytic.integrator=rk4 \
  --model analytic --out "$work/b.csv"
"$pitchx" compare "$work/a.csv" "$work/b.csv" --deterministic --out "$work/full" >"$work/full.out" ||
  echo "pitchx compare: exit $?" >>"$work/full.out"
"$only" compare "$work/a.csv" "$work/b.csv" --deterministic --out "$work/only" >"$work/only.out" ||
  echo "pitchx compare: exit $?" >>"$work/only.out"
cmp "$work/full.out" "$work/only.out"
for f in report.json junit.xml report.md report.html; do
  test -s "$work/only/$f" || { echo "cli_compare_only wrote no $f" >&2; exit 1; }
  cmp "$work/full/$f" "$work/only/$f"
done
echo "compare without run/: the same reports"
