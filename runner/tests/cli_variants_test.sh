#!/bin/sh
# A sweep with a grid end to end: one folder level per variant, the override in each trial's config,
# shards merged equal to the unsharded sweep (ooe diff), resume, --set of a grid key refused, the
# variant column and comparisons in the analysis, the report. Usage: cli_variants_test.sh OOE SRC
set -eu
OOE="$1"
SRC="$2"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
cat > "$TMP/grid.yaml" <<YAML
scenarios: [$SRC/scenarios/small_maze.yaml]
planners: [ours]
seeds: [1, 2]
mission_minutes: 0.5
grid:
  planner.ours.object_gain_factor: [0, 3000]
  detector.ground_truth.max_distance_m: [4, 10]
YAML
fail() { echo "cli_variants_test: $*" >&2; exit 1; }
"$OOE" sweep "$TMP/grid.yaml" --out "$TMP/a" --jobs 2 --quiet > /dev/null
V="$TMP/a/trials/small_maze/object_gain_factor=0+max_distance_m=4/ours/1"
test -f "$V/trial.json" || fail "no trial folder per variant: $(find "$TMP/a/trials" -maxdepth 3)"
grep -q '"variant": "object_gain_factor=0+max_distance_m=4"' "$V/trial.json" || fail "variant not in trial.json"
grep -q '"object_gain_factor": 0.0' "$V/trial.json" || fail "override not in the trial's config"
grep -q '"object_gain_factor": 3000.0' \
  "$TMP/a/trials/small_maze/object_gain_factor=3000+max_distance_m=10/ours/2/trial.json" ||
  fail "override not in the trial's config"
test "$(find "$TMP/a/trials" -name trial.json | wc -l)" -eq 8 || fail "expected 8 trials"

# Shards of the same sweep merge to the unsharded result.
for i in 1 2 3; do
  "$OOE" sweep "$TMP/grid.yaml" --out "$TMP/s$i" --shard "$i/3" --jobs 2 --quiet > /dev/null
done
"$OOE" merge "$TMP/m" "$TMP/s1" "$TMP/s2" "$TMP/s3" > /dev/null
"$OOE" diff "$TMP/a" "$TMP/m" > "$TMP/diff.txt" || { cat "$TMP/diff.txt" >&2; fail "merged != unsharded"; }
grep -q "^8 trial(s) identical, 0 only in" "$TMP/diff.txt" || fail "diff: $(cat "$TMP/diff.txt")"
# ... and ooe diff does see a difference.
cp -r "$TMP/m" "$TMP/m2"
echo "0,0,0,0,0" >> "$TMP/m2/trials/small_maze/object_gain_factor=3000+max_distance_m=4/ours/1/trajectory.csv"
set +e
"$OOE" diff "$TMP/a" "$TMP/m2" > "$TMP/diff2.txt"
rc=$?
set -e
test "$rc" -eq 1 || fail "diff of different folders exited $rc, expected 1"
grep -q "differs: small_maze/object_gain_factor=3000+max_distance_m=4/ours/1: trajectory.csv" "$TMP/diff2.txt" ||
  fail "diff did not name the file: $(cat "$TMP/diff2.txt")"

# Resume skips every complete trial; another grid is another sweep.
"$OOE" sweep "$TMP/grid.yaml" --out "$TMP/a" --resume --jobs 2 --quiet | grep -q "skipped 8 complete" ||
  fail "resume did not skip the 8 trials"
sed 's/\[4, 10\]/[4, 6]/' "$TMP/grid.yaml" > "$TMP/grid2.yaml"
set +e
"$OOE" sweep "$TMP/grid2.yaml" --out "$TMP/a" --resume --quiet > /dev/null 2> "$TMP/err.txt"
rc=$?
"$OOE" sweep "$TMP/grid.yaml" --out "$TMP/b" --set detector.ground_truth.max_distance_m=6 --quiet \
  > /dev/null 2> "$TMP/err2.txt"
rc2=$?
set -e
test "$rc" -eq 2 || fail "resume with another grid exited $rc, expected 2"
test "$rc2" -eq 2 || fail "--set of a grid key exited $rc2, expected 2"
grep -q "variant 'object_gain_factor=0+max_distance_m=4' sets it" "$TMP/err2.txt" || fail "$(cat "$TMP/err2.txt")"

# Analysis and report know the variants.
"$OOE" analyze "$TMP/m" > "$TMP/analyze.txt"
head -1 "$TMP/m/summary.csv" | grep -q "^scenario,variant,planner,seed," || fail "summary.csv header"
grep -q "^small_maze,object_gain_factor=3000+max_distance_m=10,ours,2," "$TMP/m/time_to_k.csv" ||
  fail "time_to_k.csv rows"
grep -q '"variant_b": "object_gain_factor=3000+max_distance_m=10"' "$TMP/m/stats.json" || fail "stats.json comparisons"
grep -q "ours \[object_gain_factor=0+max_distance_m=4\] vs ours \[object_gain_factor=0+max_distance_m=10\]:" \
  "$TMP/analyze.txt" || fail "analyze printout: $(cat "$TMP/analyze.txt")"
"$OOE" report "$TMP/m" > /dev/null
test -s "$TMP/m/report/small_maze_ours_variants_time_to_find.png" || fail "no figure across variants"
echo "cli variants ok"
