#!/bin/sh
# Plugins end to end (examples/plugin: planner random_hop, detector id_boxes, world pillars):
# validate prints their sections, a sweep file's plugins: sweeps random_hop beside ours in the
# pillars hall with id_boxes, trial.json records their sections and the plugin, analyze and report
# read the results without the plugin; every way of getting a plugin wrong is exit 2 with a message.
# Usage: cli_plugin_test.sh OOE SRC PLUGIN NOT_A_PLUGIN OTHER_VERSION
set -eu
OOE="$1"
SRC="$2"
PLUGIN="$3"
NOT_A_PLUGIN="$4"
OTHER="$5"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
fail() { echo "cli_plugin_test: $*" >&2; exit 1; }
# expect_error RC TEXT CMD...: CMD exits RC and says TEXT on stderr.
expect_error() {
  rc=$1 text=$2
  shift 2
  set +e
  "$@" > "$TMP/out.txt" 2> "$TMP/err.txt"
  got=$?
  set -e
  test "$got" -eq "$rc" || fail "exit $got (not $rc): $* : $(cat "$TMP/err.txt")"
  grep -qF -- "$text" "$TMP/err.txt" || fail "no '$text' from $*: $(cat "$TMP/err.txt")"
}

# ooe detect --help lists the detector types from the registry: the built-ins, and a plugin's.
"$OOE" detect --help | grep -q -- "--detector color|dnn|ground_truth|hog]" || fail "detect --help"
"$OOE" detect --help --plugin "$PLUGIN" 2> /dev/null | grep -q "|hog|id_boxes]" ||
  fail "detect --help does not list the plugin's detector"

cat > "$TMP/hall.yaml" <<YAML
name: hall
world: {type: pillars, pillars: {rows: 3, cols: 4, spacing_m: 3}}
detector: {type: id_boxes, id_boxes: {min_pixels: 30}}
planner: {random_hop: {hop_radius_m: 2}}
bounds_max_m: [12, 9, 2.5]
start_m: [1.5, 1.5, 1.2]
objects:
  - {id: near, position_m: [4.5, 1.5, 0]}
  - {id: far, position_m: [10.5, 7.5, 0]}
YAML

# validate: the plugin's sections with their defaults; without the plugin, its keys are errors.
"$OOE" validate "$TMP/hall.yaml" --plugin "$PLUGIN" > "$TMP/resolved.txt"
grep -q "^  pillars:$" "$TMP/resolved.txt" || fail "validate: no world.pillars section"
grep -q "pillar_m: 0.6  # pillar side \[m\]" "$TMP/resolved.txt" || fail "validate: no default"
grep -q "min_pixels: 30  # smallest object" "$TMP/resolved.txt" || fail "validate: id_boxes"
grep -q "samples: 200  # random points" "$TMP/resolved.txt" || fail "validate: random_hop"
expect_error 2 "hall.yaml:2: world.pillars: unknown key" "$OOE" validate "$TMP/hall.yaml"
sed 's/spacing_m: 3/spacing: 3/' "$TMP/hall.yaml" > "$TMP/typo.yaml"
expect_error 2 "typo.yaml:2: world.pillars.spacing: unknown key" \
  "$OOE" validate "$TMP/typo.yaml" --plugin "$PLUGIN"
sed 's/hop_radius_m: 2/hop_radius_m: 50/' "$TMP/hall.yaml" > "$TMP/range.yaml"
expect_error 2 "planner.random_hop.hop_radius_m: must be in [0.3, 20]" \
  "$OOE" validate "$TMP/range.yaml" --plugin="$PLUGIN"
sed 's/spacing_m: 3/spacing_m: 1.5/' "$TMP/hall.yaml" > "$TMP/narrow.yaml"
expect_error 2 "world.pillars: pillar_m: leaves less than 1 m between pillars" \
  "$OOE" validate "$TMP/narrow.yaml" --plugin "$PLUGIN"

# A sweep file that loads the plugin itself; workers are forked after loading it.
cat > "$TMP/sweep.yaml" <<YAML
plugins: [$PLUGIN]
scenarios: [hall.yaml]
planners: [random_hop, ours]
seeds: [1, 2]
mission_minutes: 0.5
YAML
"$OOE" sweep "$TMP/sweep.yaml" --out "$TMP/out" --jobs 2 --quiet > "$TMP/sweep.txt" 2>&1 ||
  { cat "$TMP/sweep.txt" >&2; fail "sweep with plugins: failed"; }
for p in random_hop ours; do
  for s in 1 2; do
    j="$TMP/out/trials/hall/$p/$s/trial.json"
    grep -q '"status": "completed"' "$j" || fail "$p/$s did not complete: $(head -c 600 "$j")"
    grep -q '"pillars": {' "$j" || fail "$p/$s: world.pillars not in the config"
    grep -q '"id_boxes": {' "$j" || fail "$p/$s: detector.id_boxes not in the config"
    grep -q '"plugins": \[' "$j" || fail "$p/$s: plugin not in the provenance"
    grep -qF "$(basename "$PLUGIN")" "$j" || fail "$p/$s: plugin path not recorded"
  done
done
grep -q '"hop_radius_m": 2.0' "$TMP/out/trials/hall/random_hop/1/trial.json" ||
  fail "random_hop's parameter not recorded"
grep -q ',hop,' "$TMP/out/trials/hall/random_hop/1/planner_steps.csv" ||
  fail "random_hop's actions not recorded"
# The id_boxes detector finds the near person for ours.
grep -q '"time_s": [0-9]' "$TMP/out/trials/hall/ours/1/trial.json" ||
  fail "ours found nobody with id_boxes: $(grep -A3 '"found"' "$TMP/out/trials/hall/ours/1/trial.json")"
# Resume: nothing left to run (the plugin is loaded again by the sweep file).
"$OOE" sweep "$TMP/sweep.yaml" --out "$TMP/out" --resume --quiet > "$TMP/resume.txt" 2>&1 ||
  { cat "$TMP/resume.txt" >&2; fail "resume failed"; }
# A sweep given the plugin by --plugin alone resumes without it: the manifest names it.
grep -v "^plugins:" "$TMP/sweep.yaml" | sed "s/seeds: \[1, 2\]/seeds: [1]/" > "$TMP/sweep_cli.yaml"
"$OOE" sweep "$TMP/sweep_cli.yaml" --plugin "$PLUGIN" --out "$TMP/out_cli" --quiet > /dev/null 2>&1 ||
  fail "sweep with --plugin failed"
rm -r "$TMP/out_cli/trials/hall/random_hop/1"
"$OOE" sweep "$TMP/sweep_cli.yaml" --out "$TMP/out_cli" --resume --quiet > "$TMP/resume_cli.txt" 2>&1 ||
  { cat "$TMP/resume_cli.txt" >&2; fail "resume without --plugin failed"; }
grep -q "resuming with plugin .*$(basename "$PLUGIN")" "$TMP/resume_cli.txt" ||
  fail "resume did not say it loaded the plugin: $(cat "$TMP/resume_cli.txt")"
grep -q '"status": "completed"' "$TMP/out_cli/trials/hall/random_hop/1/trial.json" ||
  fail "resumed random_hop/1 did not complete"
# A recorded plugin that no longer loads is refused, naming the manifest.
sed "s|$PLUGIN|$TMP/gone.so|" "$TMP/out_cli/manifest.json" > "$TMP/m.json" &&
  mv "$TMP/m.json" "$TMP/out_cli/manifest.json"
expect_error 2 "out_cli/manifest.json: the sweep was run with a plugin that does not load now" \
  "$OOE" sweep "$TMP/sweep_cli.yaml" --out "$TMP/out_cli" --resume
# Results need no plugin to be read.
"$OOE" analyze "$TMP/out" > "$TMP/analyze.txt" 2>&1 || { cat "$TMP/analyze.txt" >&2; fail "analyze"; }
grep -q "ours vs random_hop:" "$TMP/analyze.txt" || fail "analyze: $(cat "$TMP/analyze.txt")"
"$OOE" report "$TMP/out" > /dev/null 2>&1 || fail "report"
grep -q "random_hop" "$TMP/out/report/index.html" || fail "report without random_hop"
# A grid over a plugin's own parameter: one variant per value, recorded in each trial's config.
cat > "$TMP/grid.yaml" <<YAML
plugins: [$PLUGIN]
scenarios: [hall.yaml]
planners: [random_hop]
seeds: [1]
mission_minutes: 0.1
grid:
  planner.random_hop.hop_radius_m: [1, 3]
YAML
"$OOE" sweep "$TMP/grid.yaml" --out "$TMP/grid" --quiet > /dev/null
grep -q '"hop_radius_m": 3.0' "$TMP/grid/trials/hall/hop_radius_m=3/random_hop/1/trial.json" ||
  fail "grid over planner.random_hop.hop_radius_m: $(ls "$TMP/grid/trials/hall")"
# ooe run with --plugin (and the same plugin twice: loaded once).
"$OOE" run "$TMP/hall.yaml" --plugin "$PLUGIN" --planner random_hop --seed 3 --minutes 0.2 \
  --out "$TMP/run" --plugin "$PLUGIN" > "$TMP/run.txt" 2>&1 || { cat "$TMP/run.txt" >&2; fail "run"; }
grep -q "^hall: completed" "$TMP/run.txt" || fail "run: $(cat "$TMP/run.txt")"

# Refusals: exit 2 with the reason.
expect_error 2 "plugin $TMP/nope.so: file not found" "$OOE" validate "$TMP/hall.yaml" --plugin "$TMP/nope.so"
expect_error 2 "not an ooe plugin" "$OOE" validate "$TMP/hall.yaml" --plugin "$NOT_A_PLUGIN"
expect_error 2 "built against ooe 0.0.9, this is ooe 0.1" "$OOE" run "$TMP/hall.yaml" --planner ours --plugin "$OTHER"
echo "garbage" > "$TMP/garbage.so"
expect_error 2 "cannot load" "$OOE" sweep "$TMP/sweep.yaml" --plugin "$TMP/garbage.so"
expect_error 2 "--plugin: needs a path" "$OOE" validate "$TMP/hall.yaml" --plugin
sed "s|plugins: \[.*\]|plugins: [missing.so]|" "$TMP/sweep.yaml" > "$TMP/sweep_missing.yaml"
expect_error 2 "sweep_missing.yaml:1: plugins: plugin file not found: $TMP/missing.so" \
  "$OOE" sweep "$TMP/sweep_missing.yaml" --out "$TMP/x"
sed "s|plugins: \[.*\]|plugins: {a: 1}|" "$TMP/sweep.yaml" > "$TMP/sweep_map.yaml"
expect_error 2 "sweep_map.yaml:1: plugins:" "$OOE" sweep "$TMP/sweep_map.yaml" --out "$TMP/x"
# A sweep of the plugin's planner without the plugin names the planner.
grep -v "^plugins:" "$TMP/sweep.yaml" > "$TMP/sweep_without.yaml"
expect_error 2 "unknown planner 'random_hop'" "$OOE" sweep "$TMP/sweep_without.yaml" --out "$TMP/x"
echo "cli_plugin_test ok"
