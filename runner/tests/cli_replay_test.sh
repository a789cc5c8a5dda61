#!/bin/sh
# `ooe replay`: a short trial replayed as one PNG frame and as a PNG sequence; bad input is exit 2
# naming the folder, file or flag; output that cannot be written exit 4.
# Usage: cli_replay_test.sh OOE SRC_DIR
set -eu
OOE="$1"
SRC="$2"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
SC="$SRC/scenarios/small_maze.yaml"
"$OOE" run "$SC" --planner ours --seed 1 --minutes 0.2 --out "$TMP/r" > /dev/null 2>&1
TRIAL="$TMP/r/trials/small_maze/ours/1"
test -f "$TRIAL/trial.json"
expect() {  # expect RC "message" ooe-args...
  want_rc="$1"
  want="$2"
  shift 2
  set +e
  "$OOE" "$@" > "$TMP/out.txt" 2> "$TMP/err.txt"
  rc=$?
  set -e
  if [ "$rc" -ne "$want_rc" ]; then
    echo "ooe $*: exit $rc, expected $want_rc" >&2
    cat "$TMP/err.txt" >&2
    exit 1
  fi
  if ! grep -qF -- "$want" "$TMP/out.txt" "$TMP/err.txt"; then
    echo "ooe $*: output lacks '$want':" >&2
    cat "$TMP/out.txt" "$TMP/err.txt" >&2
    exit 1
  fi
}
expect 0 "usage: ooe replay" replay --help
expect 2 "not a folder" replay "$TMP/nowhere" --out "$TMP/v.mp4"
mkdir "$TMP/empty"
expect 2 "trial.json: missing" replay "$TMP/empty" --out "$TMP/v.mp4"
expect 2 "--speed" replay "$TRIAL" --out "$TMP/v.mp4" --speed 0
expect 2 "--speed" replay "$TRIAL" --out "$TMP/v.mp4" --speed fast
expect 2 "--fps" replay "$TRIAL" --out "$TMP/v.mp4" --fps 0
expect 2 "--out: required" replay "$TRIAL"
expect 2 "must end in .mp4 or .avi" replay "$TRIAL" --out "$TMP/v.mkv"
expect 2 "from_s (--from)" replay "$TRIAL" --out "$TMP/v.mp4" --from 1000
expect 2 "--frame T and --png FILE go together" replay "$TRIAL" --frame 3
expect 2 "outside the trial" replay "$TRIAL" --frame 1000 --png "$TMP/f.png"
expect 2 "unknown option" replay "$TRIAL" --out "$TMP/v.mp4" --sped 2
expect 2 "--scenario: '$TMP/none.yaml' cannot be found" \
  replay "$TRIAL" --out "$TMP/v.mp4" --scenario "$TMP/none.yaml"
expect 0 "wrote $TMP/f.png" replay "$TRIAL" --frame 3 --png "$TMP/f.png"
test -s "$TMP/f.png"
# 12 s at 4 x and 5 fps: frames at 0, 0.8, ..., 12.
expect 0 "16 frames" replay "$TRIAL" --out "$TMP/seq.mp4" --speed 4 --fps 5 --png-sequence
test "$(ls "$TMP/seq_frames" | grep -c '^frame_.*\.png$')" -eq 16
: > "$TMP/file"
expect 4 "cannot write output" replay "$TRIAL" --frame 3 --png "$TMP/file/sub/f.png"
echo "cli replay ok"
