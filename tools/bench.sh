#!/usr/bin/env bash
# Measures fishsim's step (bench/step_bench.cpp, Google Benchmark), Release, pinned to one core:
# Tu's semi-implicit step and symplectic Euler on the same swimming fish, the lighthill step
# against the tu step, and the straightforward peer (bench/dense_tu_peer.h) against the tu step,
# run in the same rounds so that both sides of every ratio see the same load
# (the machine is shared and noisy; compare ratios from one run). fishsim's figure in a round is
# the median of 3 repetitions; prints the median steps/s of each and the ratios' medians.
# Usage: tools/bench.sh [ROUNDS]   (default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-5}
tools/install_deps.sh >/dev/null
cmake --preset release >/dev/null
cmake --build build/release -j"$(nproc)" --target fishsim_bench >/dev/null
# Pin to one core (the last one) when taskset is there: fewer migrations, less noise.
pin=()
command -v taskset >/dev/null && pin=(taskset -c "$(($(nproc) - 1))")
bench="${pin[*]} build/release/bench/fishsim_bench"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for r in $(seq "$rounds"); do
  echo "round $r/$rounds" >&2
  $bench --benchmark_filter='BM_Step/(semi_implicit|symplectic)$' --benchmark_min_time=0.5 --benchmark_repetitions=3 \
    --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null |
    awk -F, '/^"BM_Step\/semi_implicit_median"/{print $3 > "'"$tmp"'/semi.txt.tmp"} /^"BM_Step\/symplectic_median"/{print $3 > "'"$tmp"'/sym.txt.tmp"}'
  # real_time is in ns per step
  awk '{printf "%.0f\n", 1e9/$1}' "$tmp/semi.txt.tmp" >> "$tmp/semi.txt"
  awk '{printf "%.0f\n", 1e9/$1}' "$tmp/sym.txt.tmp" >> "$tmp/sym.txt"
  $bench --benchmark_filter=BM_LighthillOverTu --benchmark_format=csv 2>/dev/null |
    awk -F, 'NR==1{for(i=1;i<=NF;i++) if($i=="\"ratio\"") c=i} /^"BM_LighthillOverTu/{print $c}' >> "$tmp/lighthill.txt"
  $bench --benchmark_filter=BM_PeerOverFishsim --benchmark_format=csv 2>/dev/null |
    awk -F, 'NR==1{for(i=1;i<=NF;i++) if($i=="\"ratio\"") c=i} /^"BM_PeerOverFishsim/{print $c}' >> "$tmp/peer.txt"
done
median() { sort -g "$1" | awk '{a[NR]=$1} END{ if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2 }'; }
semi=$(median "$tmp/semi.txt"); sym=$(median "$tmp/sym.txt")
echo "median of $rounds rounds, steps/s (one fish, one core, Tu's water and muscles on):"
printf '  %-44s %10s\n' "fishsim semi-implicit (Tu's scheme, band LDLT)" "$semi"
printf '  %-44s %10s\n' "fishsim symplectic Euler" "$sym"
# Ratios within each round (both sides saw the same machine load), then their median.
paste "$tmp/semi.txt" "$tmp/sym.txt" | awk '{printf "%.4f\n", $2/$1}' > "$tmp/r_sym.txt"
sort_join() { sort -n "$1" | awk '{printf "%s%.2f", (NR>1?" ":""), $1} END{print ""}'; }
echo "semi-implicit step cost / symplectic step cost: median $(median "$tmp/r_sym.txt")x  (rounds: $(sort_join "$tmp/r_sym.txt"))"
echo "lighthill step / tu step (BM_LighthillOverTu): median $(median "$tmp/lighthill.txt")x  (rounds: $(sort_join "$tmp/lighthill.txt"))"
echo "peer's dense Tu step / fishsim's Tu step (BM_PeerOverFishsim, bench/dense_tu_peer.h): median $(median "$tmp/peer.txt")x  (rounds: $(sort_join "$tmp/peer.txt"))"
