#!/bin/sh
# A sweep as a real Slurm job array: starts a one-node Slurm on this machine (scripts/slurm_local,
# everything in a temporary folder), submits a 2-task array (`--array=0-1`, 0-based on purpose) of
# `ooe sweep --shard auto --resume --jobs 1`, and checks that both shards ran (manifest "shard"
# 1/2 and 2/2), that each task's log has one progress line per finished trial and no carriage
# returns, that the merged shards equal the same sweep run unsharded (`ooe diff`), and that the
# merge analyses and reports with comparisons between its variants. The sweep is an ablation of
# beta and the detector's range in one file (grid:), as a researcher would submit it.
# Needs root and Debian's slurmctld, slurmd, slurm-client and munge; exits 77 (skipped) without.
# Usage: cli_slurm_test.sh OOE SRC_DIR
set -eu
OOE="$1"
SRC="$2"
case "$OOE" in /*) ;; *) OOE="$(pwd)/$OOE" ;; esac
SLURM_LOCAL="$SRC/scripts/slurm_local"
PATH="$PATH:/usr/sbin:/sbin"

skip() { echo "cli_slurm_test: SKIPPED: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root to run slurmd and munged (running as $(id -un))"
for b in munged munge unmunge slurmctld slurmd sbatch sinfo squeue scancel; do
  command -v "$b" > /dev/null 2>&1 ||
    skip "$b not found (Debian packages slurmctld slurmd slurm-client munge; scripts/setup installs them)"
done

# A Slurm allocation around the test (ctest inside a job) must not leak into the local cluster;
# scripts/slurm_local's own SLURM_LOCAL_PORT and SLURM_LOCAL_WAIT are kept.
for v in $(env | sed -n 's/^\(SLURM_[A-Za-z0-9_]*\|SBATCH_[A-Za-z0-9_]*\)=.*/\1/p'); do
  case "$v" in SLURM_LOCAL_*) ;; *) unset "$v" ;; esac
done

TMP="$(mktemp -d)"
chmod 0755 "$TMP"   # munged wants every folder above its socket searchable by all
SL="$TMP/slurm"
cleanup() {
  "$SLURM_LOCAL" stop "$SL" > /dev/null 2>&1 || true
  rm -rf "$TMP"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP

logs() {
  for f in "$SL/log/slurmctld.log" "$SL/log/slurmd.log" "$SL/log/munged.log" "$TMP"/logs/*.log; do
    [ -f "$f" ] || continue
    echo "--- tail of $f" >&2
    tail -n 40 "$f" >&2
  done
  if [ -n "${SLURM_CONF:-}" ]; then
    echo "--- sinfo / squeue" >&2
    sinfo >&2 2>&1 || true
    squeue >&2 2>&1 || true
  fi
}
fail() { echo "cli_slurm_test: $*" >&2; logs; exit 1; }

# The daemons; a watchdog stops them should this script be killed before its trap runs.
if ! "$SLURM_LOCAL" start "$SL" --lifetime 600 > "$TMP/env.sh" 2> "$TMP/start.txt"; then
  cat "$TMP/start.txt" >&2   # with the tails of the daemons' logs
  echo "cli_slurm_test: scripts/slurm_local start failed" >&2
  exit 1
fi
# shellcheck disable=SC1091
. "$TMP/env.sh"
[ -n "${SLURM_CONF:-}" ] || fail "slurm_local start printed no SLURM_CONF: $(cat "$TMP/env.sh")"

cat > "$TMP/sweep.yaml" <<YAML
scenarios: [$SRC/scenarios/small_maze.yaml]
planners: [ours]
seeds: [1, 2]
mission_minutes: 0.5
grid:
  planner.ours.object_gain_factor: [0, 3000]
  detector.ground_truth.max_distance_m: [4, 10]
YAML
mkdir "$TMP/logs"
cat > "$TMP/shard.sbatch" <<EOF
#!/bin/sh
set -eu
exec "$OOE" sweep "$TMP/sweep.yaml" --out "$TMP/shard_\${SLURM_ARRAY_TASK_ID}" --shard auto --resume --jobs 1
EOF

# Bounded: a node that never runs the tasks fails the test instead of hanging it.
if ! timeout 180 sbatch --wait --array=0-1 --job-name=ooe-slurm-test --cpus-per-task=1 --time=5 \
    --chdir="$TMP" --output="$TMP/logs/task_%a.log" "$TMP/shard.sbatch" > "$TMP/sbatch.txt" 2>&1; then
  cat "$TMP/sbatch.txt" >&2
  fail "sbatch --array=0-1 --wait failed"
fi

total=0
for i in 0 1; do
  log="$TMP/logs/task_$i.log"
  [ -f "$log" ] || fail "no log of array task $i"
  [ -f "$TMP/shard_$i/manifest.json" ] || fail "array task $i wrote no shard_$i/manifest.json"
  n=$(grep -c ' done, ' "$log" || true)
  trials=$(find "$TMP/shard_$i/trials" -name trial.json | wc -l)
  [ "$trials" -gt 0 ] || fail "shard_$i has no trials"
  [ "$n" -eq "$trials" ] || fail "task $i: $n progress lines for $trials trials"
  ! grep -q "$(printf '\r')" "$log" || fail "task $i: carriage return in its log"
  shard=$(tr -d ' \n' < "$TMP/shard_$i/manifest.json" | grep -o '"shard":{"index":[0-9]*,"count":[0-9]*}') ||
    fail "shard_$i/manifest.json has no shard"
  case "$shard" in *'"count":2}') ;; *) fail "shard_$i: $shard, expected count 2" ;; esac
  echo "$shard" >> "$TMP/shards.txt"
  total=$((total + trials))
done
[ "$(sort -u "$TMP/shards.txt" | wc -l)" -eq 2 ] || fail "both tasks ran the same shard: $(cat "$TMP/shards.txt")"
[ "$total" -eq 8 ] || fail "the shards hold $total trials, expected 8"

"$OOE" sweep "$TMP/sweep.yaml" --out "$TMP/unsharded" --jobs 2 --quiet > /dev/null ||
  fail "unsharded sweep failed"
"$OOE" merge "$TMP/merged" "$TMP/shard_0" "$TMP/shard_1" > "$TMP/merge.txt" 2>&1 ||
  fail "merge of the shards exited $?: $(cat "$TMP/merge.txt")"
"$OOE" diff "$TMP/unsharded" "$TMP/merged" > "$TMP/diff.txt" 2>&1 ||
  fail "merged shards differ from the unsharded sweep: $(cat "$TMP/diff.txt")"
grep -q "^8 trial(s) identical, 0 only in" "$TMP/diff.txt" || fail "diff: $(cat "$TMP/diff.txt")"
# The merged ablation analyses and reports with comparisons between its variants.
"$OOE" analyze "$TMP/merged" > "$TMP/analyze.txt" 2>&1 || fail "analyze: $(cat "$TMP/analyze.txt")"
grep -q "ours \[object_gain_factor=0+max_distance_m=4\] vs ours \[object_gain_factor=3000+max_distance_m=4\]:" \
  "$TMP/analyze.txt" || fail "no comparison between variants: $(cat "$TMP/analyze.txt")"
"$OOE" report "$TMP/merged" > /dev/null 2>&1 || fail "report of the merged sweep failed"
test -s "$TMP/merged/report/small_maze_ours_variants_time_to_find.png" || fail "no figure across variants"
echo "cli slurm ok"
