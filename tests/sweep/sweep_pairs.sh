#!/bin/sh
# sweep per pair (issue 20): sh sweep_pairs.sh PITCHX
#   a 2-case sweep (2 s each) with three models: sweep.csv keeps its old columns and adds the
#   engine pair's (mujoco_vs_ode:CHANNEL.NAME) and the third model's steps and time
#   (mujoco_steps, t_mujoco_s); sweep.json names each criterion's pair and whether it is gated;
#   sweep.html has a section per pair (plain anchors, no script) with one heat map per criterion
#   of that pair; a failing information criterion (a case file edited) changes neither the
#   verdict nor the worst case; a case file without "models" (older pitchx) is stale: --gather
#   refuses it (exit 2) and --resume runs that case again.
set -u
px=$1
work=$(mktemp -d /tmp/pitchx-sweep-pairs.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v python3 >/dev/null 2>&1 || { echo "skip: no python3"; exit 77; }
cd "$work" || exit 1
cat >s2.ini <<'INI'
[sweep]
base = paper-knm
terrain.speed_kmh = 10, 20
terrain.profile = bump
INI
run() { "$px" sweep s2.ini --set run.duration_s=2 --set mbd.step=fixed --deterministic --out d "$@" 2>err; }
run; rc=$?
[ $rc -eq 0 ] || fail "sweep exit $rc: $(cat err)"
head -1 d/sweep.csv | tr , '\n' >cols
for c in case_id theta_ddot_rad_s2.rms_rel ode_steps t_ode_s t_case_s message \
  mujoco_vs_analytic:theta_ddot_rad_s2.rms_rel mujoco_vs_ode:theta_ddot_rad_s2.rms_rel \
  mujoco_vs_ode:theta_ddot_rad_s2.rms_rel_pass mujoco_steps t_mujoco_s; do
  grep -qx "$c" cols || fail "sweep.csv has no column $c: $(head -1 d/sweep.csv)"
done
python3 - d <<'PY' || fail "sweep.json / sweep.html per pair"
import json, re, sys
d = sys.argv[1]
j = json.load(open(d + "/sweep.json"))
pairs = {}
for c in j["summary"]["criteria"]:
    pairs.setdefault(c["pair"], set()).add(c["gated"])
assert pairs == {"ode_vs_analytic": {True}, "mujoco_vs_analytic": {True},
                 "mujoco_vs_ode": {False}}, pairs
case = j["cases"][0]
assert case["stats"]["mujoco_steps"] > 0 and "mujoco_s" in case["times"], case["stats"]
h = open(d + "/sweep.html").read()
assert "<script" not in h
for p in pairs:
    n = sum(1 for c in j["summary"]["criteria"] if c["pair"] == p)
    assert 'href="#pair-%s"' % p in h, p
    sec = h[h.index('<div id="pair-%s">' % p):]
    sec = sec[:sec.index("</div>")]
    assert sec.count("<svg") == n, (p, sec.count("<svg"), n)
PY
cp d/junit.xml junit.before
# a failing engine-pair criterion is information: the verdict and the worst case stay
python3 - d/cases/0.json <<'PY' || fail "edit"
import json, sys
f = sys.argv[1]
c = json.load(open(f))
for q in c["more_pairs"]:
    if not q["gated"]:
        q["criteria"][0].update(margin=1e-3, passed=False)
json.dump(c, open(f, "w"))
PY
"$px" sweep s2.ini --set run.duration_s=2 --set mbd.step=fixed --deterministic --out d --gather 2>err
rc=$?
[ $rc -eq 0 ] || fail "--gather with a failing information criterion: exit $rc: $(cat err)"
cmp -s junit.before d/junit.xml || fail "junit changed with an information criterion"
grep -q ',fail,' d/sweep.csv || fail "the information criterion's _pass column does not say fail"
# an older case file (no "models") is stale
python3 -c "
import json, sys
f = sys.argv[1]; c = json.load(open(f)); del c['models']; json.dump(c, open(f, 'w'))" d/cases/1.json
"$px" sweep s2.ini --set run.duration_s=2 --set mbd.step=fixed --deterministic --out d --gather 2>err
rc=$?
[ $rc -eq 2 ] || fail "--gather took an older case file: exit $rc"
grep -q 'made by an older pitchx' err || fail "no reason: $(cat err)"
run --resume; rc=$?
[ $rc -eq 0 ] || fail "--resume exit $rc: $(cat err)"
grep -q '"models"' d/cases/1.json || fail "--resume did not run the older case again"
echo ok
