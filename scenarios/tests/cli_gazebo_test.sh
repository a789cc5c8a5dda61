#!/bin/sh
# A Gazebo (SDF) world from the repository's fixture, end to end: validate says what it loaded,
# a sweep of ours and aeos runs in it, the analysis and the report read the results; a broken
# model path names the file and the key. Usage: cli_gazebo_test.sh OOE SRC_DIR
set -eu
OOE="$1"
SRC="$2"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
# 14 x 10 m of hall with a 0.1 m floor slab, 2.5 m walls; nothing to warn about.
"$OOE" validate "$SRC/scenarios/gazebo_hall.yaml" > /dev/null 2> "$TMP/v.txt"
grep -q "extent (-0.00, -0.00, -0.10) - (14.00, 10.00, 2.50) m" "$TMP/v.txt"
test "$(grep -c warning "$TMP/v.txt" || true)" = 0
# What was read: the hall, three crates, two tables, the pillars; 7 + 3 + 2 + 2 visuals; the sun.
grep -q "sdf: 7 models, 14 visual geometries" "$TMP/v.txt"
grep -q "sdf: model://sun: a light, nothing to draw" "$TMP/v.txt"
"$OOE" sweep "$SRC/experiments/gazebo_sweep.yaml" --out "$TMP/sweep" --quiet
for p in ours aeos; do
  for s in 1 2; do
    t="$TMP/sweep/trials/gazebo_hall/$p/$s/trial.json"
    test -f "$t"
    grep -q '"status": "\(completed\|exhausted\)"' "$t"
    # At least one person found in 2 minutes in a 14 x 10 m hall.
    sed -n '/"found": \[/,/^  \]/p' "$t" | grep -q '"time_s": [0-9]'
  done
done
"$OOE" analyze "$TMP/sweep" > /dev/null
grep -q "^gazebo_hall,,ours,1," "$TMP/sweep/summary.csv"
grep -q "^gazebo_hall,,aeos,2," "$TMP/sweep/summary.csv"
"$OOE" report "$TMP/sweep" > /dev/null
test -f "$TMP/sweep/report/index.html"
test -f "$TMP/sweep/report/gazebo_hall_top_view.png"
# A model the world includes but model_path does not hold: exit 2, the world file and line named.
sed "s#file: worlds/#file: $SRC/scenarios/worlds/#; s#model_path: \[.*\]#model_path: [$SRC/scenarios]#" \
  "$SRC/scenarios/gazebo_hall.yaml" > "$TMP/bad.yaml"
set +e
"$OOE" validate --quiet "$TMP/bad.yaml" 2> "$TMP/err.txt"
rc=$?
set -e
test "$rc" = 2
grep -q "world.file: .*hall.world:[0-9]*: cannot find model://hall_walls along world.model_path" \
  "$TMP/err.txt"
# The paper's real-flight room (an SDF world of primitives): 5 x 3 x 2 m bounds, one person,
# found within a minute by ours.
"$OOE" validate "$SRC/scenarios/real_flight_room.yaml" > "$TMP/room.yaml" 2> "$TMP/room.txt"
grep -q "bounds_max_m: \[5.0, 3.0, 2.0\]" "$TMP/room.yaml"
grep -q "; 1 objects" "$TMP/room.txt"
"$OOE" run "$SRC/scenarios/real_flight_room.yaml" --planner ours --seed 1 --minutes 1 \
  --out "$TMP/room" > /dev/null 2>&1
t="$TMP/room/trials/real_flight_room/ours/1/trial.json"
grep -q '"status": "\(completed\|exhausted\)"' "$t"
sed -n '/"found": \[/,/^  \]/p' "$t" | grep -q '"time_s": [0-9]'
echo "gazebo sweep ok"
