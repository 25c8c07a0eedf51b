#!/bin/sh
# pitchx --version names the commit of the tree it was built from, as `git describe --always
# --dirty --tags` says it now: the commit was read once at configure time, so a commit built
# without re-running cmake reported the last configure's commit in every report and in the
# sweep's resume digest (a resumed case made by older code was taken as current). Built from
# a tree with no git (a release tarball): skipped.
# usage: version_current.sh PITCHX SRCDIR
px=$1
src=$2
command -v git >/dev/null 2>&1 || { echo "SKIP: no git"; exit 77; }
want=$(git -C "$src" describe --always --dirty --tags 2>/dev/null) || { echo "SKIP: not a git tree"; exit 77; }
got=$("$px" --version) || { echo "FAIL: pitchx --version exit $?"; exit 1; }
case "$got" in
  *"(git $want)"*) echo "PASS: $got" ;;
  *) echo "FAIL: pitchx --version says '$got'; the tree is at $want (rebuild: cmake --build)"; exit 1 ;;
esac
