#!/bin/sh
# CLI checks for `ooe maze` and `ooe validate`. Usage: cli_test.sh OOE SRC_DIR
set -eu
OOE="$1"
SRC="$2"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
# The maze mesh is readable by assimp's own tool, and byte-identical for the same seed.
"$OOE" maze --seed 7 --out "$TMP/m.obj" --scenario-out "$TMP/m.yaml" --people 4 --placement cells
"$OOE" maze --seed 7 --out "$TMP/m2.obj"
cmp "$TMP/m.obj" "$TMP/m2.obj"
if command -v assimp >/dev/null 2>&1; then
  assimp info "$TMP/m.obj" > "$TMP/info.txt"
  grep -q "Faces:" "$TMP/info.txt"
fi
# The written scenario and the shipped ones validate; the paper maze's people are seed 7's.
"$OOE" validate --quiet "$TMP/m.yaml"
"$OOE" validate "$SRC/scenarios/paper_maze.yaml" > "$TMP/resolved.yaml"
grep -q "ceiling_m: 2.25" "$TMP/resolved.yaml"
"$OOE" validate --quiet "$TMP/resolved.yaml"
"$OOE" validate --quiet "$SRC/scenarios/small_maze.yaml"
# The fair mazes and the building floor of the worlds sweep: nothing to warn about.
# And the warehouses and yards with long sightlines.
for f in fair/fair_a fair/fair_b fair/fair_c fair/fair_d fair/fair_e building_floor \
    long_sight/warehouse_a long_sight/warehouse_b long_sight/warehouse_c long_sight/yard_a \
    long_sight/yard_b long_sight/open_yard_a long_sight/open_yard_b long_sight/open_yard_c; do
  test -z "$("$OOE" validate --quiet "$SRC/scenarios/$f.yaml" 2>&1)"
done
for k in 1 2 3 4; do
  grep -A10 "id: \"person_$k\"" "$TMP/m.yaml" | grep -m1 position_m | sed 's/ *#.*//;s/ //g' > "$TMP/a"
  grep "person_$k" "$SRC/scenarios/paper_maze.yaml" | sed 's/.*position_m: *\(\[[^]]*\]\).*/position_m:\1/;s/ //g' > "$TMP/b"
  cmp "$TMP/a" "$TMP/b"
done
# Fair placement (ooe place, and ooe maze's default): the validator finds nothing to warn about,
# the same arguments give the same file, too many people is exit 2 saying how many fit.
"$OOE" place "$SRC/scenarios/small_maze.yaml" --people 3 --seed 2 --out "$TMP/p1.yaml" > /dev/null
"$OOE" place "$SRC/scenarios/small_maze.yaml" --people 3 --seed 2 --out "$TMP/p2.yaml" > /dev/null
cmp "$TMP/p1.yaml" "$TMP/p2.yaml"
test -z "$("$OOE" validate --quiet "$TMP/p1.yaml" 2>&1)"
grep -c 'id: "person_' "$TMP/p1.yaml" | grep -qx 3
"$OOE" place "$SRC/scenarios/small_maze.yaml" --people 2 --mode against_walls --out "$TMP/p3.yaml" > /dev/null
test -z "$("$OOE" validate --quiet "$TMP/p3.yaml" 2>&1)"
# People of a mesh file: written as objects[].mesh relative to the written file, and fair.
"$OOE" place "$SRC/scenarios/small_maze.yaml" --people 2 --seed 3 --out "$TMP/pm.yaml" \
  --mesh "$SRC/scenarios/public/people/smpl_male.obj" --mesh-up-axis y > /dev/null
test -z "$("$OOE" validate --quiet "$TMP/pm.yaml" 2>&1)"
grep -c 'mesh: ".*smpl_male.obj"' "$TMP/pm.yaml" | grep -qx 2
set +e
"$OOE" place "$SRC/scenarios/small_maze.yaml" --people 2 --out "$TMP/pn.yaml" --mesh-up-axis y \
  2> "$TMP/err.txt"
rc=$?
set -e
test "$rc" -eq 2
grep -q "only with --mesh" "$TMP/err.txt"
"$OOE" maze --seed 11 --rows 5 --cols 5 --scenario-out "$TMP/m5.yaml" --people 4 > /dev/null
test -z "$("$OOE" validate --quiet "$TMP/m5.yaml" 2>&1)"
set +e
"$OOE" place "$SRC/scenarios/small_maze.yaml" --people 40 --out "$TMP/p4.yaml" 2> "$TMP/err.txt"
rc=$?
set -e
test "$rc" -eq 2
grep -q "of 40 people fit" "$TMP/err.txt"
test ! -e "$TMP/p4.yaml"
# Bad input: exit 2 and a message naming file, line and key.
printf 'name: x\ncamra: {}\n' > "$TMP/bad.yaml"
set +e
"$OOE" validate "$TMP/bad.yaml" 2> "$TMP/err.txt"
rc=$?
set -e
test "$rc" -eq 2
grep -q "bad.yaml:2: camra: unknown key" "$TMP/err.txt"
echo "cli ok"
