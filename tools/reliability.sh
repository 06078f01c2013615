#!/usr/bin/env bash
# The reliability half of the CI (docs/testing.md, "Reliability"); tools/test.sh runs it after the
# normal suite.
#  1. build/sanitize: clang-14 at -O1 -g1 with AddressSanitizer, LeakSanitizer and
#     UndefinedBehaviorSanitizer (no recovery) and the fuzzers' coverage: the libraries, the fast
#     test executables, fishsim and the fuzz targets only. The fast suites and every shipped
#     scenario's golden run there (not the school, the behaviour and real-fish target suites, or
#     GL); any report, of a test or of a fishsim it starts, fails.
#  2. Each fuzz target replays its corpus (the shipped files, tests/malformed, fuzz/corpus) and
#     then fuzzes for FISH_FUZZ_SECONDS (default 60).
#  3. valgrind memcheck of a short `fishsim run` and a small `fishsim render --png` of the normal
#     build (FISHSIM, default build/test/tools/fishsim): no error, no definite or indirect leak.
# Usage: tools/reliability.sh [FISHSIM]
set -euo pipefail
cd "$(dirname "$0")/.."
src="$PWD"
fishsim_plain="$(realpath "${1:-build/test/tools/fishsim}")"
jobs="$(nproc)"
fuzz_seconds="${FISH_FUZZ_SECONDS:-60}"
b="$src/build/sanitize"
start=$SECONDS
phase() { echo "reliability.sh: $1 ($((SECONDS - start)) s so far)"; }

# 1. The sanitizer build. Only these targets: a test executable not listed here is not built.
unit_tests=(golden_test model_test band_ldlt_test added_mass_test block_band_ldlt_test unit_force_test
  water_force_test muscle_test metrics_test step_test physics_test controller_test
  reactive_force_test resistive_force_test pectoral_fin_test config_test layout_test
  beat_meter_test energy_test world_test skin_test trails_test base_yaml_test search_test
  sweep_test)
cli_tests=(cli_test scenario_cli_test malformed_input_test tune_cli_test)
fuzzers=(scenario_fuzz fish_fuzz tune_fuzz csv_fuzz)
cmake -S . -B "$b" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DFISH_SANITIZE=address,undefined \
  -DFISH_BUILD_FUZZ=ON -DFISH_BUILD_TESTS=ON >"$b.configure.log" 2>&1 ||
  { cat "$b.configure.log"; exit 1; }
cmake --build "$b" -j"$jobs" --target "${unit_tests[@]}" "${cli_tests[@]}" "${fuzzers[@]}" \
  fishsim >"$b.build.log" 2>&1 || { tail -50 "$b.build.log"; exit 1; }
phase "build/sanitize built"

# Every report also goes to a file (the fishsim processes the CLI tests start included, whose
# exit status a test may not look at): any file there fails the run.
reports="$b/sanitizer_reports"
rm -rf "$reports" "$b/logs"
mkdir -p "$reports" "$b/logs"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:check_initialization_order=1:strict_init_order=1:log_path=$reports/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$reports/ubsan"
# Left out under the sanitizers, which run the step 20-60 times slower here: the school, repeat
# runs of code already run, and 1e6-step runs; peak RSS means nothing under ASan.
declare -A skip=(
  # Every shipped scenario's full run against its golden (7 min at 1 core here), first so that
  # it overlaps the rest; not the 100-fish school's (some 15 min here), nor the repeat and
  # round-off runs of the same code.
  [golden_test]='*/school:ShippedScenarios/Golden.RunsAreByteIdentical*:ShippedScenarios/GoldenRoundOff.*:GoldenMutation.*'
  [energy_test]='NoSelfExcitation.*'
  [physics_test]='PhysicsIntegrators.AgreeAtSmallDt*'
  [world_test]='School.*:World.MemoryDoesNotGrowWithSimulatedTime'
  [scenario_cli_test]='ScenarioCli.EveryShippedScenarioRuns'
  # Draws through Mesa, whose driver leaves 240 bytes allocated at exit (docs/testing.md).
  [malformed_input_test]='Corpus/MalformedInput.*/RenderPngUnwritable'
)
status=0
run_suite() {
  local t="$1" rc=0
  "$b/tests/$t" --gtest_brief=1 "--gtest_filter=-${skip[$t]:-}" >"$b/logs/$t.log" 2>&1 || rc=$?
  echo "$rc" >"$b/logs/$t.status"
}
for t in "${unit_tests[@]}" "${cli_tests[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  run_suite "$t" &
done
wait
for t in "${unit_tests[@]}" "${cli_tests[@]}"; do
  if [ "$(cat "$b/logs/$t.status")" != 0 ]; then
    echo "reliability.sh: $t FAILED under the sanitizers:"
    tail -40 "$b/logs/$t.log"
    status=1
  fi
done
if compgen -G "$reports/*" >/dev/null; then
  echo "reliability.sh: sanitizer reports:"
  for f in "$reports"/*; do
    echo "--- $f"
    cat "$f"
  done
  status=1
fi
phase "sanitizer suites $([ "$status" = 0 ] && echo passed || echo FAILED)"
unset ASAN_OPTIONS UBSAN_OPTIONS

# 2. Fuzzing: the first folder collects what the fuzzer finds (build/sanitize, not committed);
# the others are the seeds, replayed first. A crash, a leak, a sanitizer report, an input taking
# over 10 s or 2 GB fails, and its input is left in build/sanitize/fuzz/NAME/.
declare -A seeds=(
  [scenario_fuzz]="config/scenarios tests/malformed fuzz/corpus/scenario"
  [fish_fuzz]="config/fish tests/malformed fuzz/corpus/fish"
  [tune_fuzz]="config/tune tests/malformed fuzz/corpus/tune"
  [csv_fuzz]="tests/malformed fuzz/corpus/csv"
)
# The fuzzers run side by side, one per core (each is single-threaded).
fuzz_one() {
  local f="$1" d="$b/fuzz/${1%_fuzz}" dirs=() s
  mkdir -p "$d/found"
  # The seed folders that exist (fuzz/corpus/NAME holds the inputs that once crashed, if any).
  for s in ${seeds[$f]}; do [ -d "$s" ] && dirs+=("$s"); done
  if "$b/fuzz/$f" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 \
    -dict=fuzz/yaml.dict -print_final_stats=1 -artifact_prefix="$d/" "$d/found" \
    "${dirs[@]}" >"$d/log" 2>&1; then
    echo 0 >"$d/status"
  else
    echo 1 >"$d/status"
  fi
}
for f in "${fuzzers[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  fuzz_one "$f" &
done
wait
for f in "${fuzzers[@]}"; do
  d="$b/fuzz/${f%_fuzz}"
  if [ "$(cat "$d/status")" = 0 ]; then
    echo "reliability.sh: $f: $(grep -E '^stat::number_of_executed_units' "$d/log" |
      awk '{print $2}') inputs in ${fuzz_seconds} s, $(grep -cE '^#[0-9]+.*(NEW|REDUCE)' "$d/log") new"
  else
    echo "reliability.sh: $f FAILED:"
    tail -60 "$d/log"
    status=1
  fi
done
phase "fuzzing $([ "$status" = 0 ] && echo done || echo FAILED)"

# 3. valgrind memcheck of the normal build: a short run (1 s of tu_cruise, one thread) and one
# small picture (render --png through Mesa's llvmpipe; tools/valgrind.supp holds the two reports
# from loading Mesa's driver, none of them in fishsim). No error, no definite or indirect leak.
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
memcheck=(valgrind -q --error-exitcode=99 --keep-debuginfo=yes --suppressions=tools/valgrind.supp
  --leak-check=full --show-leak-kinds=definite,indirect --errors-for-leak-kinds=definite,indirect)
for what in run render; do
  if [ "$what" = run ]; then
    args=(run config/scenarios/tu_cruise.yaml --set simulation.duration=1 --threads 1 --quiet
      --out "$tmp/out")
  else
    args=(render config/scenarios/tu_cruise.yaml --time 0.5 --size 64x48 --png "$tmp/a.png"
      --quiet)
  fi
  if "${memcheck[@]}" "$fishsim_plain" "${args[@]}" >"$tmp/valgrind.log" 2>&1; then
    phase "valgrind: fishsim $what clean"
  else
    echo "reliability.sh: valgrind of fishsim $what FAILED:"
    cat "$tmp/valgrind.log"
    status=1
  fi
done
exit "$status"
