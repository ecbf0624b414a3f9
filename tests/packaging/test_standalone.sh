#!/usr/bin/env bash
# The repository stands alone: copy it (the files git tracks, plus untracked ones it does not ignore,
# as they are in the work tree) into a fresh temporary folder with no `shared` folder anywhere above
# it, build the main job's driver there, and run its built-in quick case briefly from an unrelated
# working directory. Fails if the build, the run or any default reaches outside the copy, and if a
# file of the copy points at the project's design folder beside the repository (which users lack).
# usage: test_standalone.sh SOURCE_DIR [CXX_COMPILER]
set -euo pipefail
src=$(cd "${1:?usage: test_standalone.sh SOURCE_DIR [CXX_COMPILER]}" && pwd)
cxx=${2:-}
fail() { echo "test_standalone: FAIL: $*" >&2; exit 1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/hilde_standalone.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
# no shared folder beside or above the copy (a default relative to the working directory could find it)
d=$tmp
while :; do
  [[ -e "$d/shared" ]] && fail "'$d/shared' exists above the temporary folder: the test cannot prove anything here"
  [[ "$d" == / ]] && break
  d=$(dirname "$d")
done

repo=$tmp/hilde
mkdir -p "$repo"
if git -C "$src" rev-parse --show-toplevel >/dev/null 2>&1; then
  (cd "$src" && git ls-files -z --cached --others --exclude-standard |
     while IFS= read -r -d '' f; do [[ -e "$f" ]] && printf '%s\0' "$f"; done |
     tar --null -T - -cf -) | tar -xf - -C "$repo"
else
  (cd "$src" && tar --exclude='./build*' --exclude=./.git -cf - .) | tar -xf - -C "$repo"
fi
[[ -f "$repo/examples/data/nlr7301.dat" ]] || fail "the copy has no examples/data/nlr7301.dat"

# nothing in the copy points outside it (the pattern is spelled in pieces so this file passes too)
outside=shared
if refs=$(grep -rnE "\.\./$outside/|$outside/data/|(DESIGN|STYLE)\.md" "$repo" --exclude-dir=.git); then
  fail "files point outside the repository:"$'\n'"$refs"
fi

# build the main job's driver (optimization off: this checks where things are found, not speed)
cfg=(-S "$repo" -B "$tmp/build" -DCMAKE_BUILD_TYPE=None -DHILDE_BUILD_TESTS=OFF -DHILDE_INSTALL=OFF)
[[ -n "$cxx" ]] && cfg+=(-DCMAKE_CXX_COMPILER="$cxx")
cmake "${cfg[@]}" >"$tmp/configure.log" 2>&1 || { tail -30 "$tmp/configure.log"; fail "configure"; }
cmake --build "$tmp/build" -j2 --target lco2d >"$tmp/build.log" 2>&1 || { tail -40 "$tmp/build.log"; fail "build"; }

# run the built-in quick case (no --case: default geometry and structure on a coarse grid; the
# main case's steady start on 193 x 97 is too long at -O0) for 2 steps, from a working directory
# that is neither the repository nor the build folder
mkdir -p "$tmp/elsewhere"
cd "$tmp/elsewhere"
set +e
OMP_NUM_THREADS=1 "$tmp/build/examples/lco2d" --quick --t-end 0.02 --out out --summary out/summary.json >run.log 2>&1
rc=$?
set -e
cat run.log
((rc == 0)) || fail "lco2d exited with code $rc"
grep -q '"steps": 2' out/summary.json || fail "the run did not make its 2 steps (out/summary.json)"
[[ -f out/history.csv ]] || fail "no out/history.csv"
echo "test_standalone: OK (a copy in $tmp built lco2d and ran its built-in quick case without anything outside it)"
