#!/bin/sh
# Every ooe command rejects what it would otherwise ignore: a stray positional argument and a
# misspelt option, wherever they stand (exit 2, naming them); `ooe help CMD` is `ooe CMD --help`.
# Usage: cli_strict_test.sh OOE SRC_DIR
set -eu
OOE="$1"
SRC="$2"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
SC="$SRC/scenarios/small_maze.yaml"
fails() {  # fails "expected message" ooe-args...
  want="$1"
  shift
  set +e
  "$OOE" "$@" > "$TMP/out.txt" 2> "$TMP/err.txt"
  rc=$?
  set -e
  if [ "$rc" -ne 2 ]; then
    echo "ooe $*: exit $rc, expected 2" >&2
    cat "$TMP/err.txt" >&2
    exit 1
  fi
  if ! grep -qF -- "$want" "$TMP/err.txt"; then
    echo "ooe $*: stderr lacks '$want':" >&2
    cat "$TMP/err.txt" >&2
    exit 1
  fi
}
fails "unexpected argument 'planner.ours.object_gain_factor=0,3000'" \
  sweep "$SRC/experiments/ci_sweep.yaml" --out "$TMP/s" planner.ours.object_gain_factor=0,3000
fails "unexpected argument 'extra'" run "$SC" --planner ours --out "$TMP/r" extra
fails "unexpected argument 'extra'" validate "$SC" extra
fails "unexpected argument 'extra'" render "$SC" --out "$TMP/v" extra
fails "unexpected argument 'extra'" detect "$SC" --out "$TMP/d" extra
fails "unexpected argument 'extra'" analyze "$TMP" extra
fails "unexpected argument 'extra'" report "$TMP" extra
fails "unexpected argument 'extra'" regress "$TMP" --baseline x.json extra
fails "unexpected argument 'extra'" export x.map --ply y.ply extra
fails "unexpected argument 'extra'" maze --out "$TMP/m.obj" extra
fails "unexpected argument 'extra'" version extra
fails "unknown option --quiet" run "$SC" --planner ours --quiet
fails "unknown option --resmue" sweep "$SRC/experiments/ci_sweep.yaml" --out "$TMP/s" --resmue
fails "unknown option --ot" sweep "$SRC/experiments/ci_sweep.yaml" --ot "$TMP/s" --jobs 1
fails "option --seed needs a value" run "$SC" --planner ours --seed
fails "planner.object_gain_factr: unknown key" run "$SC" --planner ours --out "$TMP/r" \
  --set planner.object_gain_factr=0
fails "--set: expected key=value" sweep "$SRC/experiments/ci_sweep.yaml" --out "$TMP/s" \
  --set planner.ours.object_gain_factor
fails "unknown command 'nosuch'" help nosuch
fails "option --minutes: 'inf' is not finite" run "$SC" --planner ours --minutes inf --out "$TMP/r"
fails "--minutes: must be in (0," run "$SC" --planner ours --minutes 1e308 --out "$TMP/r"
fails "--pose: 'nan' is not finite in 'nan,1,1,0'" render "$SC" --pose nan,1,1,0 --out "$TMP/v"
fails "--pose: x, y and z must be within" detect "$SC" --pose 1e308,1,1,0 --out "$TMP/d"
fails "--top: takes --out and --m-per-px only" render "$SC" --top --pose 1,1,1,0 --out "$TMP/t"
fails "--m-per-px: must be in [0.01, 1]" render "$SC" --top --m-per-px 5 --out "$TMP/t"
# Nothing was written by the refused commands.
test ! -e "$TMP/s" && test ! -e "$TMP/r" && test ! -e "$TMP/m.obj" && test ! -e "$TMP/t"
# The floor plan: top.png and the pixel mapping in top.json.
"$OOE" render "$SC" --top --out "$TMP/top" > /dev/null
test -s "$TMP/top/top.png"
grep -q '"m_per_px": 0.05' "$TMP/top/top.json"
# --set reaches the trial: its config records the value.
"$OOE" run "$SC" --planner ours --minutes 0.05 --out "$TMP/set" --set planner.ours.object_gain_factor=7 \
  --set camera.range_m=3.5 > /dev/null 2>&1
grep -q '"object_gain_factor": 7.0' "$TMP/set/trials/small_maze/ours/1/trial.json"
grep -q '"range_m": 3.5' "$TMP/set/trials/small_maze/ours/1/trial.json"
rm -rf "$TMP/set"
test ! -e "$TMP/s" && test ! -e "$TMP/r" && test ! -e "$TMP/m.obj"
"$OOE" help run > "$TMP/help.txt"
"$OOE" run --help > "$TMP/help2.txt"
cmp "$TMP/help.txt" "$TMP/help2.txt"
grep -q "usage: ooe run" "$TMP/help.txt"
echo "cli strict ok"
