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
# Pin both to the same core (the last one) when taskset is there: fewer migrations, less noise.
pin=()
command -v taskset >/dev/null && pin=(taskset -c "$(($(nproc) - 1))")
bench="${pin[*]} build/release/bench/fishsim_bench"
peer="${pin[*]} build/release/bench/peer_ms"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for r in $(seq "$rounds"); do
  echo "round $r/$rounds" >&2
  $bench --benchmark_filter=BM_Step --benchmark_min_time=0.5 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_format=csv 2>/dev/null |
    awk -F, '/^"BM_Step\/semi_implicit_median"/{print $3 > "'"$tmp"'/semi.txt.tmp"} /^"BM_Step\/symplectic_median"/{print $3 > "'"$tmp"'/sym.txt.tmp"}'
  # real_time is in ns per step
  awk '{printf "%.0f\n", 1e9/$1}' "$tmp/semi.txt.tmp" >> "$tmp/semi.txt"
  awk '{printf "%.0f\n", 1e9/$1}' "$tmp/sym.txt.tmp" >> "$tmp/sym.txt"
  $bench --benchmark_filter=BM_LighthillOverTu --benchmark_format=csv 2>/dev/null |
    awk -F, 'NR==1{for(i=1;i<=NF;i++) if($i=="\"ratio\"") c=i} /^"BM_LighthillOverTu/{print $c}' >> "$tmp/lighthill.txt"
  $peer > "$tmp/peer.out"
  awk '/^symplectic Euler/{print $3}' "$tmp/peer.out" >> "$tmp/peer_sym.txt"
  awk '/^Tu semi-implicit/{for(i=1;i<=NF;i++) if($i=="steps/s") print $(i-1)}' "$tmp/peer.out" >> "$tmp/peer_dense.txt"
done
median() { sort -g "$1" | awk '{a[NR]=$1} END{ if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2 }'; }
semi=$(median "$tmp/semi.txt"); sym=$(median "$tmp/sym.txt")
psym=$(median "$tmp/peer_sym.txt"); pdense=$(median "$tmp/peer_dense.txt")
echo "median of $rounds rounds, steps/s (one fish, one core, water and muscles on):"
printf '  %-44s %10s\n' "fishsim semi-implicit (band LDLT)" "$semi"
printf '  %-44s %10s\n' "fishsim symplectic Euler" "$sym"
printf '  %-44s %10s\n' "peer ms.cpp Tu semi-implicit (dense LDLT)" "$pdense"
printf '  %-44s %10s\n' "peer ms.cpp symplectic Euler" "$psym"
# Ratios within each round (both sides saw the same machine load), then their median.
paste "$tmp/semi.txt" "$tmp/peer_dense.txt" | awk '{printf "%.4f\n", $1/$2}' > "$tmp/r_semi.txt"
paste "$tmp/sym.txt" "$tmp/peer_sym.txt" | awk '{printf "%.4f\n", $1/$2}' > "$tmp/r_sym.txt"
sort_join() { sort -n "$1" | awk '{printf "%s%.2f", (NR>1?" ":""), $1} END{print ""}'; }
echo "ratio semi-implicit / peer dense Tu solve: median $(median "$tmp/r_semi.txt")x  (rounds: $(sort_join "$tmp/r_semi.txt"))"
echo "ratio symplectic / peer symplectic:       median $(median "$tmp/r_sym.txt")x  (rounds: $(sort_join "$tmp/r_sym.txt"))"
echo "lighthill step / tu step (BM_LighthillOverTu): median $(median "$tmp/lighthill.txt")x  (rounds: $(sort_join "$tmp/lighthill.txt"))"
