#!/bin/sh
# install.cmake_export: the installed package works from a fresh project. Installs the build tree
# into a temporary prefix, checks the tree (headers, config, binary, no build paths in the exported
# files), builds examples/map_a_depth_image against it and checks its ESDF distances and labels
# against the analytic wall, builds examples/tests/consumer (a program linking ooe::mapping alone,
# checked to link nothing of sim/, detection/ or analysis/, and one including every installed
# header and linking the whole package), builds examples/plugin and sweeps, analyses and reports
# with it through the installed ooe, and checks the version policy (0.2 and 0.0 refused).
# Usage: cmake_export_test.sh SRC_DIR BUILD_DIR CMAKE CXX GENERATOR MAKE_PROGRAM LIBDIR
set -eu
SRC="$1"
BIN="$2"
CMAKE="$3"
CXX="$4"
GEN="$5"
MAKE="$6"
LIBDIR="$7"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
P="$TMP/prefix"
t0=$(date +%s)
fail() { echo "cmake_export: $*" >&2; exit 1; }

"$CMAKE" --install "$BIN" --prefix "$P" > "$TMP/install.log" ||
  { cat "$TMP/install.log" >&2; fail "install failed"; }
for f in include/ooe/mapping/semantic_map.h include/ooe/mapping/config.h \
         include/ooe/common/frame.h include/ooe/runner/ooe_version.h \
         "$LIBDIR/cmake/ooe/ooeConfig.cmake" "$LIBDIR/cmake/ooe/ooeConfigVersion.cmake" \
         "$LIBDIR/cmake/ooe/ooeTargets.cmake" "$LIBDIR/libooe_mapping.a" \
         "$LIBDIR/libooe_runner.a"; do
  test -f "$P/$f" || fail "not installed: $f"
done
test -x "$P/bin/ooe" || fail "not installed: bin/ooe"
test ! -e "$P/include/ooe/mapping/map_impl.h" || fail "private header map_impl.h installed"
test ! -e "$P/include/ooe/mapping/tests" || fail "tests/ installed"
test ! -e "$P/include/ooe/runner/cli" || fail "runner/cli/ installed"
# The exported files name no path of the build or source tree (a leak works here, not elsewhere).
if grep -lF -e "$BIN" -e "$SRC" "$P/$LIBDIR/cmake/ooe/"*.cmake; then
  fail "exported files name the build or source tree"
fi
"$P/bin/ooe" --version | grep -q "0\.1\.0" || fail "installed ooe --version"
# The Python package, where the build made it: importable from the prefix alone (the build tree
# out of the way), its version the command's.
if [ -d "$BIN/python/ooe" ]; then
  PY_DIR=$(find "$P" -name __init__.py -path "*/ooe/__init__.py" | head -n 1)
  [ -n "$PY_DIR" ] || fail "the Python package is not installed"
  PY_DIR=$(dirname "$(dirname "$PY_DIR")")
  PY_VERSION=$(cd "$TMP" && PYTHONPATH="$PY_DIR" /usr/bin/python3 -c \
    "import ooe; assert ooe.__file__.startswith('$PY_DIR'), ooe.__file__; print(ooe.__version__)") ||
    fail "import ooe from the install"
  [ "$PY_VERSION ${PY_VERSION#0.1.0}" = "0.1.0 " ] || fail "installed ooe.__version__: $PY_VERSION"
fi

# configure NAME SOURCE_DIR: configures and builds SOURCE_DIR against the prefix in $TMP/NAME.
configure() {
  "$CMAKE" -S "$2" -B "$TMP/$1" -G "$GEN" -DCMAKE_MAKE_PROGRAM="$MAKE" \
    -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$P" \
    > "$TMP/$1.log" 2>&1 &&
    grep -qxF "ooe_DIR:PATH=$P/$LIBDIR/cmake/ooe" "$TMP/$1/CMakeCache.txt" &&
    "$CMAKE" --build "$TMP/$1" >> "$TMP/$1.log" 2>&1 ||
    { cat "$TMP/$1.log" >&2; fail "$1: configure or build failed (or found another ooe)"; }
}

configure example "$SRC/examples/map_a_depth_image"
"$TMP/example/map_a_depth_image" > "$TMP/example.txt" ||
  { cat "$TMP/example.txt" >&2; fail "example failed"; }
cat "$TMP/example.txt"
# Lines 2-5: free points in view, ESDF within a voxel of the distance to the wall, unlabelled;
# 6: the wall voxel behind the detection box, occupied, label 1 (class 0); 7: the wall outside the
# box, occupied, unlabelled; 8: behind the wall, unobserved.
awk '
  NR == 1 { r = $2; if ($1 != "voxel_size_m" || r <= 0 || $8 <= 0) bad = bad " header"; next }
  function err(what) { bad = bad " line " NR ": " what }
  NR <= 5 {
    if ($6 == "none") { err("no ESDF"); next }
    e = $6 - $8; if (e < 0) e = -e
    if (e > r) err("ESDF " $6 " vs true " $8)
    if ($10 != "free" || $12 != 0) err("expected free, unlabelled")
    next
  }
  NR == 6 { if ($10 != "occupied" || $12 != 1) err("expected occupied, label 1"); next }
  NR == 7 { if ($10 != "occupied" || $12 != 0) err("expected occupied, unlabelled"); next }
  NR == 8 { if ($6 != "none" || $10 != "unknown") err("expected unknown"); next }
  END { if (NR != 8) bad = bad " " NR " lines"; if (bad != "") { print "example:" bad; exit 1 } }
' "$TMP/example.txt" >&2 || fail "example printed wrong numbers"

configure consumer "$SRC/examples/tests/consumer"
"$TMP/consumer/mapping_only" | grep -qx "mapping_only voxel_size_m 0.20 blocks 0 known 0" ||
  fail "mapping_only printed something else"
if ldd "$TMP/consumer/mapping_only" |
  grep -E "OSMesa|libGL|Bullet|LinearMath|assimp|ceres|opencv|cairo|yaml"; then
  fail "a program linking ooe::mapping alone links the above"
fi
"$TMP/consumer/whole_package" | grep -qx "whole_package 9 functions, version 0.1.0" ||
  fail "whole_package printed something else"

# A plugin (a planner, a detector and a world source) built against the install, loaded by the
# installed ooe from a sweep file, swept beside ours, analysed and reported: no edit of ooe.
configure plugin "$SRC/examples/plugin"
cat > "$TMP/hall.yaml" <<YAML
name: hall
world: {type: pillars, pillars: {rows: 3, cols: 4}}
detector: {type: id_boxes}
bounds_max_m: [12, 9, 2.5]
start_m: [1.5, 1.5, 1.2]
objects:
  - {id: near, position_m: [4.5, 1.5, 0]}
YAML
cat > "$TMP/plugin_sweep.yaml" <<YAML
plugins: [$TMP/plugin/libooe_example_plugin.so]
scenarios: [hall.yaml]
planners: [random_hop, ours]
seeds: [1, 2]
mission_minutes: 0.3
YAML
"$P/bin/ooe" sweep "$TMP/plugin_sweep.yaml" --out "$TMP/plugin_out" --jobs 2 --quiet \
  > "$TMP/plugin.txt" 2>&1 || { cat "$TMP/plugin.txt" >&2; fail "sweep with the plugin failed"; }
for p in random_hop ours; do
  for s in 1 2; do
    grep -q '"status": "completed"' "$TMP/plugin_out/trials/hall/$p/$s/trial.json" ||
      fail "plugin sweep: $p/$s did not complete"
  done
done
grep -q ',hop,' "$TMP/plugin_out/trials/hall/random_hop/1/planner_steps.csv" ||
  fail "random_hop's actions not recorded"
"$P/bin/ooe" analyze "$TMP/plugin_out" > "$TMP/analyze.txt" 2>&1 ||
  { cat "$TMP/analyze.txt" >&2; fail "ooe analyze of the plugin sweep"; }
grep -q "ours vs random_hop:" "$TMP/analyze.txt" || fail "analyze: $(cat "$TMP/analyze.txt")"
"$P/bin/ooe" report "$TMP/plugin_out" > /dev/null 2>&1 || fail "ooe report of the plugin sweep"
grep -q "random_hop" "$TMP/plugin_out/report/index.html" || fail "report without random_hop"

# Version policy (SameMinorVersion): 0.1.0 satisfies 0.1, not 0.2 nor 0.0.
mkdir "$TMP/probe"
cat > "$TMP/probe/CMakeLists.txt" <<'PROBE'
cmake_minimum_required(VERSION 3.25)
project(ooe_version_probe LANGUAGES NONE)
find_package(ooe ${REQ} QUIET)
if(ooe_FOUND OR NOT "0.1.0" IN_LIST ooe_CONSIDERED_VERSIONS)
  message(FATAL_ERROR "find_package(ooe ${REQ}): found ${ooe_FOUND}, "
                      "considered ${ooe_CONSIDERED_VERSIONS}")
endif()
PROBE
for req in 0.2 0.0; do
  "$CMAKE" -S "$TMP/probe" -B "$TMP/probe-$req" -G "$GEN" -DCMAKE_MAKE_PROGRAM="$MAKE" \
    -DREQ=$req -DCMAKE_PREFIX_PATH="$P" > "$TMP/probe.log" 2>&1 ||
    { cat "$TMP/probe.log" >&2; fail "find_package(ooe $req) did not refuse 0.1.0"; }
done
echo "cmake_export ok in $(( $(date +%s) - t0 )) s"
