#!/bin/sh
# `ooe merge` never passes quietly: with a shard missing it exits 3 naming the missing trials
# (0 with --allow-incomplete); with every shard it exits 0. Usage: cli_merge_test.sh OOE SRC_DIR
set -eu
OOE="$1"
SRC="$2"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
SWEEP="$SRC/experiments/ci_sweep.yaml"
"$OOE" sweep "$SWEEP" --out "$TMP/s1" --shard 1/4 --jobs 2 --quiet > /dev/null
"$OOE" sweep "$SWEEP" --out "$TMP/s2" --shard 2/4 --jobs 2 --quiet > /dev/null
set +e
"$OOE" merge "$TMP/m" "$TMP/s1" "$TMP/s2" > "$TMP/out.txt" 2> "$TMP/err.txt"
rc=$?
set -e
test "$rc" -eq 3 || { echo "incomplete merge exited $rc, expected 3" >&2; cat "$TMP/err.txt" >&2; exit 1; }
grep -q "6 planned trial(s) are in no input" "$TMP/err.txt"
test "$(grep -c '^  missing ' "$TMP/err.txt")" -eq 6
"$OOE" merge "$TMP/m" "$TMP/s1" "$TMP/s2" --allow-incomplete > /dev/null 2>&1
"$OOE" sweep "$SWEEP" --out "$TMP/s3" --shard 3/4 --jobs 2 --quiet > /dev/null
"$OOE" sweep "$SWEEP" --out "$TMP/s4" --shard 4/4 --jobs 2 --quiet > /dev/null
"$OOE" merge "$TMP/m" "$TMP/s1" "$TMP/s2" "$TMP/s3" "$TMP/s4" > "$TMP/out.txt"
grep -q ", 0 missing" "$TMP/out.txt"
grep -q "hard-linked, 0 copied" "$TMP/out.txt"
echo "cli merge ok"
