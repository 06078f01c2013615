#!/usr/bin/env bash
# fishsim's Tu step against MuJoCo's on the same body (issue 12): bench/mjcf_fish.cpp writes the
# default fish as an MJCF model (23 point masses on slide joints, 91 spatial tendons, MuJoCo's
# fluid drag; no muscles), and each round times MuJoCo 2.2.2's `mujoco-testspeed` on it (Debian's
# libmujoco-samples, one thread, Euler) and fishsim's BM_Step/semi_implicit (the default fish
# swimming in Tu's water, median of 3 repetitions), both pinned to the same core, one after the
# other. Prints each one's median steps/s and the median of the per-round ratios.
# Usage: tools/bench_mujoco.sh [ROUNDS]   (default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-5}
tools/install_deps.sh >/dev/null
if ! command -v mujoco-testspeed >/dev/null; then
  [ "$(id -u)" = 0 ] || { echo "bench_mujoco.sh: needs mujoco-testspeed: apt-get install libmujoco-samples" >&2; exit 2; }
  apt-get install -y -qq libmujoco-samples >/dev/null
fi
cmake --preset release >/dev/null
cmake --build build/release -j"$(nproc)" --target fishsim_bench fishsim_mjcf >/dev/null
pin=()
command -v taskset >/dev/null && pin=(taskset -c "$(($(nproc) - 1))")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
build/release/bench/fishsim_mjcf "$tmp/fish.xml" >/dev/null
for r in $(seq "$rounds"); do
  echo "round $r/$rounds" >&2
  "${pin[@]}" mujoco-testspeed "$tmp/fish.xml" 50000 1 2>/dev/null |
    awk '/Steps per second/{print $NF}' >>"$tmp/mujoco.txt"
  "${pin[@]}" build/release/bench/fishsim_bench --benchmark_filter='BM_Step/semi_implicit$' \
    --benchmark_min_time=0.5 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_format=csv 2>/dev/null |
    awk -F, '/^"BM_Step\/semi_implicit_median"/{printf "%.0f\n", 1e9/$3}' >>"$tmp/fishsim.txt"
done
median() { sort -g "$1" | awk '{a[NR]=$1} END{ if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2 }'; }
paste "$tmp/fishsim.txt" "$tmp/mujoco.txt" | awk '{printf "%.2f\n", $1/$2}' >"$tmp/ratio.txt"
echo "median of $rounds rounds, steps/s (one fish, one core):"
echo "  fishsim semi-implicit (Tu's water, muscles on): $(median "$tmp/fishsim.txt")"
echo "  MuJoCo 2.2.2 Euler, the same 23 nodes and 91 units: $(median "$tmp/mujoco.txt")"
echo "fishsim / MuJoCo: median $(median "$tmp/ratio.txt")x  (rounds: $(sort -g "$tmp/ratio.txt" | tr '\n' ' '))"
