#!/usr/bin/env bash
# Measures fishsim's step against the peer ../shared/bench/peers/ms.cpp in the same run: both are
# built Release with the same flags, then run alternately ROUNDS times (fishsim's figure in a round
# is the median of 3 repetitions); prints the median steps/s of each and the ratios. Usage: tools/bench.sh [ROUNDS]   (default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-5}
tools/install_deps.sh >/dev/null
cmake --preset release >/dev/null
cmake --build build/release -j"$(nproc)" --target fishsim_bench peer_ms >/dev/null
bench=build/release/bench/fishsim_bench
peer=build/release/bench/peer_ms
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for r in $(seq "$rounds"); do
  echo "round $r/$rounds" >&2
  "$bench" --benchmark_min_time=0.5 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_format=csv 2>/dev/null |
    awk -F, '/^"BM_Step\/semi_implicit_median"/{print $3 > "'"$tmp"'/semi.txt.tmp"} /^"BM_Step\/symplectic_median"/{print $3 > "'"$tmp"'/sym.txt.tmp"}'
  # real_time is in ns per step
  awk '{printf "%.0f\n", 1e9/$1}' "$tmp/semi.txt.tmp" >> "$tmp/semi.txt"
  awk '{printf "%.0f\n", 1e9/$1}' "$tmp/sym.txt.tmp" >> "$tmp/sym.txt"
  "$peer" > "$tmp/peer.out"
  awk '/^symplectic Euler/{print $3}' "$tmp/peer.out" >> "$tmp/peer_sym.txt"
  awk '/^Tu semi-implicit/{for(i=1;i<=NF;i++) if($i=="steps/s") print $(i-1)}' "$tmp/peer.out" >> "$tmp/peer_dense.txt"
done
median() { sort -n "$1" | awk '{a[NR]=$1} END{ if (NR%2) print a[(NR+1)/2]; else printf "%.0f\n", (a[NR/2]+a[NR/2+1])/2 }'; }
semi=$(median "$tmp/semi.txt"); sym=$(median "$tmp/sym.txt")
psym=$(median "$tmp/peer_sym.txt"); pdense=$(median "$tmp/peer_dense.txt")
echo "median of $rounds rounds, steps/s (one fish, one core, water and muscles on):"
printf '  %-44s %10s\n' "fishsim semi-implicit (band LDLT)" "$semi"
printf '  %-44s %10s\n' "fishsim symplectic Euler" "$sym"
printf '  %-44s %10s\n' "peer ms.cpp Tu semi-implicit (dense LDLT)" "$pdense"
printf '  %-44s %10s\n' "peer ms.cpp symplectic Euler" "$psym"
awk -v a="$semi" -v b="$pdense" 'BEGIN{printf "ratio semi-implicit / peer dense Tu solve: %.2fx\n", a/b}'
awk -v a="$sym" -v b="$psym" 'BEGIN{printf "ratio symplectic / peer symplectic:       %.2fx\n", a/b}'
