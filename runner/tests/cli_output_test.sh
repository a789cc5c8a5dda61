#!/bin/sh
# Output that cannot be written is exit 4 in every command, the message naming the path; nothing
# is half-written. Usage: cli_output_test.sh OOE SRC_DIR
set -eu
OOE="$1"
SRC="$2"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
SC="$SRC/scenarios/small_maze.yaml"
: > "$TMP/file"
BAD="$TMP/file/sub"  # Under a regular file: no folder can be made there (also as root).
# A small results folder to analyse, report, export and merge.
"$OOE" run "$SC" --planner ours --seed 1 --minutes 0.5 --out "$TMP/r" > /dev/null 2>&1
MAP="$(find "$TMP/r" -name '*.map' | head -n 1)"
test -n "$MAP"
expect4() {
  set +e
  "$OOE" "$@" > /dev/null 2> "$TMP/err.txt"
  rc=$?
  set -e
  if [ "$rc" -ne 4 ]; then
    echo "ooe $*: exit $rc, expected 4" >&2
    cat "$TMP/err.txt" >&2
    exit 1
  fi
  grep -q "cannot write output: .*$BAD" "$TMP/err.txt" || {
    echo "ooe $*: message does not name $BAD:" >&2
    cat "$TMP/err.txt" >&2
    exit 1
  }
}
expect4 run "$SC" --planner ours --minutes 0.1 --out "$BAD"
expect4 sweep "$SRC/experiments/ci_sweep.yaml" --out "$BAD" --quiet
expect4 report "$TMP/r" --out "$BAD"
expect4 export "$MAP" --ply "$BAD/map.ply"
expect4 render "$SC" --pose 1.25,1.25,1.2,0 --out "$BAD"
expect4 detect "$SC" --pose 1.25,1.25,1.2,0 --out "$BAD"
expect4 maze --seed 1 --out "$BAD/m.obj"
expect4 maze --seed 1 --scenario-out "$BAD/m.yaml"
expect4 regress "$TMP/r" --write-baseline "$BAD/b.json"
expect4 merge "$BAD" "$TMP/r"
test ! -e "$BAD"
echo "cli output ok"
