#!/usr/bin/env bash
# The reliability half of the CI (docs/testing.md, "Reliability"); tools/test.sh runs it after the
# normal suite.
#  1. build/sanitize: clang-14 at -O2 -g1 with AddressSanitizer, LeakSanitizer and
#     UndefinedBehaviorSanitizer (no recovery, frame pointers kept) and the fuzzers' coverage: the
#     whole tree. Every test of every GoogleTest executable ctest knows runs
#     there, whole (golden_test's school runs and shards of the rest side by side; none skips,
#     and any that did would be listed); the count must equal ctest's. Then the script tests
#     docs_commands, tune_mpi and python_tests with this build's fishsim and Python module.
#     Any report, of a test or of a fishsim it starts, fails (Mesa's driver stays loaded: one
#     leak).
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

# 1. The sanitizer build: the whole tree (the libraries, fishsim, the Python module, every test
# executable, the fuzz targets). -O2: the step runs 20-60 times slower than normal at -O1
# under ASan here, some 3-5 times at -O2 (docs/testing.md's figures).
cmake -S . -B "$b" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1" -DFISH_SANITIZE=address,undefined \
  -DFISH_NO_SANITIZE=object-size,pointer-overflow -DFISH_BUILD_FUZZ=ON -DFISH_BUILD_TESTS=ON \
  -DFISH_BUILD_PYTHON=ON >"$b.configure.log" 2>&1 ||
  { cat "$b.configure.log"; exit 1; }
cmake --build "$b" -j"$jobs" >"$b.build.log" 2>&1 || { tail -50 "$b.build.log"; exit 1; }
phase "build/sanitize built"

# Every test ctest knows in this tree: the GoogleTest executables (gtest_discover_tests) all run
# below, whole; the script tests (the docs checks, the install and Debian packages, MPI) do not.
ctest --test-dir "$b" --show-only=json-v1 >"$b/ctest.json"
tdir="$b/tests/"
mapfile -t exes < <(jq -r --arg d "$tdir" \
  '.tests[].command[0] | select(startswith($d)) | ltrimstr($d)' "$b/ctest.json" | sort -u)
ctest_gtests="$(jq --arg d "$tdir" '[.tests[] | select(.command[0] | startswith($d))] | length' \
  "$b/ctest.json")"
not_run="$(jq -r --arg d "$tdir" '[.tests[] | select(.command[0] | startswith($d) | not) | .name]
  | join(" ")' "$b/ctest.json")"
[ "${#exes[@]}" -gt 0 ] || { echo "reliability.sh: ctest lists no test executable"; exit 1; }

# The work, longest first, two at a time (one per core): an item is an executable, a filter and
# a shard (GTEST_TOTAL_SHARDS/GTEST_SHARD_INDEX). The long tests go alone and golden_test's others
# in shards, so that no item is much longer than the rest (their normal seconds in comments; the
# order is that of their seconds under the sanitizers in the CI of 2026-12-18, lighthill_school's
# halved with its duration).
# The two 100-fish schools (school, lighthill_school) are the longest: each of their runs is an
# item of its own.
school='ShippedScenarios/*/school:ShippedScenarios/*/lighthill_school'
every='ScenarioCli.EveryShippedScenarioRuns'
items=(
  "scenario_cli_test|$every|"                                                             # 44
  "energy_test|*|"                                                                        # 17
  "golden_test|ShippedScenarios/Golden.RunsAreByteIdenticalWithTheSameStateHash/school|" # 14
  "golden_test|ShippedScenarios/Golden.RunsAreByteIdenticalWithTheSameStateHash/lighthill_school|" # 14
  "swim_behaviour_test|*|"                                                                # 20
  "golden_test|-$school|0/2"                                                              # 17
  "golden_test|-$school|1/2"                                                              # 17
  "robustness_test|*/lighthill_school|"                                                   # 9
  "golden_test|ShippedScenarios/Golden.ScenarioMatchesItsGolden/lighthill_school|"        # 7
  "world_test|School.*|"                                                                  # 18
  "golden_test|ShippedScenarios/GoldenRoundOff.*/school|"                                 # 7
  "golden_test|ShippedScenarios/GoldenRoundOff.*/lighthill_school|"                       # 7
  "golden_test|ShippedScenarios/Golden.ScenarioMatchesItsGolden/school|"                  # 7
  "render_cli_test|*|"                                                                    # 30
  "robustness_test|*/school|" "robustness_test|-*school|"
  "scenario_cli_test|-$every|"                                                            # 15
  "world_test|-School.*|"                                                                 # 8
  "init_cli_test|*|" "water_targets_test|*|" "malformed_input_test|*|" "tune_cli_test|*|"
  "tune_test|*|" "physics_test|*|"
)
# Then every other executable ctest knows, as it lists them.
for t in "${exes[@]}"; do
  case " ${items[*]} " in *" $t|"*) continue ;; esac
  items+=("$t|*|")
done
# An executable named above that ctest does not know (renamed or gone) fails here.
for it in "${items[@]}"; do
  case " ${exes[*]} " in *" ${it%%|*} "*) ;; *) echo "reliability.sh: no ${it%%|*}"; exit 1 ;; esac
done

# Every report also goes to a file (the fishsim processes the CLI tests start included, whose
# exit status a test may not look at): any file there fails the run.
reports="$b/sanitizer_reports"
rm -rf "$reports" "$b/logs"
mkdir -p "$reports" "$b/logs"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:check_initialization_order=1:strict_init_order=1:log_path=$reports/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$reports/ubsan"
# The suites that draw (their fishsim processes, the viewer's Xvfb) keep Mesa's driver loaded to
# the end: libEGL unloads it at exit, leaving 112-240 bytes it allocated that only the driver's
# own globals pointed to, reported from <unknown module> (no LSan suppression can name an
# unloaded module). Preloaded, it is never unloaded, so LSan still sees those pointers.
dri="$(compgen -G '/usr/lib/*/dri/swrast_dri.so' | head -1 || true)"
status=0
run_item() {
  local n="$1" exe filter shard rc=0 t0=$SECONDS
  IFS='|' read -r exe filter shard <<<"${items[$n]}"
  local env=()
  [ -n "$shard" ] && env=(GTEST_TOTAL_SHARDS="${shard#*/}" GTEST_SHARD_INDEX="${shard%/*}")
  case "$exe" in render_cli_test | malformed_input_test) [ -n "$dri" ] && env+=(LD_PRELOAD="$dri") ;; esac
  env "${env[@]}" "$b/tests/$exe" --gtest_brief=1 "--gtest_filter=$filter" \
    "--gtest_output=json:$b/logs/$n.json" >"$b/logs/$n.log" 2>&1 || rc=$?
  echo "$rc $((SECONDS - t0))" >"$b/logs/$n.status"
}
for n in "${!items[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  run_item "$n" &
done
wait
ran=0
for n in "${!items[@]}"; do
  read -r rc secs <"$b/logs/$n.status"
  echo "reliability.sh:   ${items[$n]}: ${secs} s$([ "$rc" = 0 ] || echo ", FAILED")"
  if [ "$rc" != 0 ]; then
    echo "reliability.sh: ${items[$n]} FAILED under the sanitizers:"
    tail -40 "$b/logs/$n.log"
    status=1
  fi
  [ -f "$b/logs/$n.json" ] && ran=$((ran + $(jq '.tests' "$b/logs/$n.json")))
done
# Each test once: as many as ctest knows, no fewer (a filter or shard lost none).
if [ "$ran" != "$ctest_gtests" ]; then
  echo "reliability.sh: $ran tests ran under the sanitizers, ctest knows $ctest_gtests"
  status=1
fi
# Two of ctest's script tests run code of their own through fishsim: the documented commands
# (tests/docs_check.sh) and tune and sweep under mpirun (tests/tune_mpi_test.sh). They run here
# with this build's fishsim. Leak checking is off for the MPI one: OpenMPI's components leave
# allocations at MPI_Finalize that LSan reports from modules it cannot name (dlclosed), so no
# suppression can hold them; fishsim's own tune and sweep code is leak-checked by
# tune_cli_test and tune_test above.
script_ok=1
bash tests/docs_check.sh "$src" "$b/tools/fishsim" >"$b/logs/docs_check.log" 2>&1 || script_ok=0
if command -v mpiexec >/dev/null; then
  ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" bash tests/tune_mpi_test.sh \
    "$b/tools/fishsim" mpiexec "$src" >"$b/logs/tune_mpi.log" 2>&1 || script_ok=0
fi
# The Python module's tests (python_tests): the interpreter is not built with ASan, so it loads
# the runtime first (LD_PRELOAD); leak checking is off for it (CPython's own allocations at exit
# would be reported) and on again for the fishsim processes the tests start, through a wrapper
# that preloads Mesa's driver instead, as for the drawing suites (a fishsim that links ASan
# itself refuses a second runtime).
asan_rt="$(clang++-14 -print-file-name=libclang_rt.asan-x86_64.so)"
python="$(sed -n 's/^_Python3_EXECUTABLE:INTERNAL=//p' "$b/CMakeCache.txt")"  # CMake's
: "${python:=python3}"
printf '#!/bin/sh\nexec env LD_PRELOAD="%s" ASAN_OPTIONS="%s" %s "$@"\n' "$dri" "$ASAN_OPTIONS" \
  "$b/tools/fishsim" >"$b/fishsim_for_python"
chmod +x "$b/fishsim_for_python"
env LD_PRELOAD="$asan_rt" ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
  PYTHONPATH="$b/python" FISHSIM_EXE="$b/fishsim_for_python" FISH_SOURCE_DIR="$src" \
  "$python" -m pytest -q -p no:cacheprovider python/tests >"$b/logs/python_tests.log" 2>&1 ||
  script_ok=0
if [ "$script_ok" = 0 ]; then
  echo "reliability.sh: a script test FAILED under the sanitizers:"
  tail -20 "$b/logs/docs_check.log" "$b/logs/tune_mpi.log" "$b/logs/python_tests.log" 2>/dev/null
  status=1
fi
skipped="$(jq -r '.testsuites[].testsuite[] | select(.result == "SKIPPED") |
  "\(.classname).\(.name)"' "$b/logs/"*.json | sort)"
echo "reliability.sh: $ran tests of ${#exes[@]} executables under the sanitizers; skipped at run" \
  "time: $(echo "$skipped" | grep -c . || true)${skipped:+ (}$(echo $skipped)${skipped:+)}; not" \
  "run here (not GoogleTest): $not_run; of those, docs_commands, tune_mpi and python_tests ran" \
  "with this build's fishsim and module"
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
fuzzers=(scenario_fuzz fish_fuzz tune_fuzz csv_fuzz)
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
  # The harness writes each input under TMPDIR (fuzz/fuzz_input.h): a folder of its own, removed
  # after, so that no run leaves files in /tmp.
  rm -rf "$d/tmp"
  mkdir -p "$d/tmp"
  if TMPDIR="$d/tmp" "$b/fuzz/$f" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 \
    -dict=fuzz/yaml.dict -print_final_stats=1 -artifact_prefix="$d/" "$d/found" \
    "${dirs[@]}" >"$d/log" 2>&1; then
    echo 0 >"$d/status"
  else
    echo 1 >"$d/status"
  fi
  rm -rf "$d/tmp"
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
