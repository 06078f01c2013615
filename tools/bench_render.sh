#!/usr/bin/env bash
# Measures the display's speed on this machine (Mesa llvmpipe, headless EGL): the frame
# benchmarks of bench/render_bench.cpp (1280x720, median of 5 repetitions) and the wall time of
# `fishsim render --video` for 10 simulated seconds at 30 fps, 1280x720 (median of ROUNDS runs).
# Usage: tools/bench_render.sh [ROUNDS]   (default 3)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
tools/install_deps.sh >/dev/null
cmake --preset release >/dev/null
cmake --build build/release -j"$(nproc)" --target fishsim_render_bench fishsim >/dev/null
build/release/bench/fishsim_render_bench --benchmark_repetitions=5 --benchmark_min_time=1 \
  --benchmark_report_aggregates_only=true 2>/dev/null | grep -E "median|Benchmark|----"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for r in $(seq "$rounds"); do
  start=$(date +%s.%N)
  build/release/tools/fishsim render config/scenarios/tu_turn_left.yaml --video "$tmp/v.mp4" \
    --duration 10 --fps 30 --size 1280x720 --quiet >/dev/null
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN{printf "%.3f\n", b - a}' >> "$tmp/video.txt"
  echo "video round $r/$rounds: $(tail -1 "$tmp/video.txt") s" >&2
done
median=$(sort -g "$tmp/video.txt" | awk '{a[NR]=$1} END{ if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2 }')
printf 'video: 10 s at 30 fps (301 frames), 1280x720, tu_turn_left.yaml: median %.2f s wall over %d runs\n' "$median" "$rounds"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
