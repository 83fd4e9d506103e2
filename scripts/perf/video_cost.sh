#!/bin/sh
# The cost of --video (docs/performance.md "Video frames"): ROUNDS interleaved pairs of
# runs of the default scenario for SECONDS simulated seconds, without and with --video FPS
# (no plots; ffmpeg kept off the PATH, so the MP4 encoding is not counted), then the
# run loop's wall seconds of each (summary.json). Never run it beside another benchmark.
# usage: scripts/perf/video_cost.sh VIBWALK_RUN [SECONDS] [FPS] [ROUNDS]
set -eu
run=$1
seconds=${2:-3}
fps=${3:-30}
rounds=${4:-3}
src=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
wall() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['wall_seconds'])" "$1"; }
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
i=1
while [ "$i" -le "$rounds" ]; do
  for mode in plain video; do
    extra=""
    [ "$mode" = video ] && extra="--video $fps"
    # shellcheck disable=SC2086
    PATH=/nonexistent "$run" "$src/models/scenarios/default.xml" --out "$out/$mode" \
      --plots none --set duration="$seconds" $extra 2>/dev/null || true
    frames=$(ls "$out/$mode/frames" 2>/dev/null | wc -l)
    echo "round $i $mode: wall $(wall "$out/$mode/summary.json") s, $frames frames"
  done
  i=$((i + 1))
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
