#!/usr/bin/env bash
# Installs what the build and tests need, builds (RelWithDebInfo: optimised, asserts on) and runs
# the whole test suite; then builds the same suite with AddressSanitizer, LeakSanitizer and
# UndefinedBehaviorSanitizer into build/asan and runs it again, failing on any sanitizer report
# (docs/testing.md, "Sanitizers"). This is the README's test command; .ci/run runs it.
#   FISH_SKIP_SANITIZERS=1 tools/test.sh   only the normal build and suite (a quick local check)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
start=$SECONDS
phase() { echo "test.sh: $1 ($((SECONDS - start)) s so far)"; }

tools/install_deps.sh
cmake -S . -B build/test -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFISH_BUILD_TESTS=ON
cmake --build build/test -j"$jobs"
phase "build/test built"
ctest --test-dir build/test --output-on-failure -j"$jobs"
phase "build/test suite passed"

if [ "${FISH_SKIP_SANITIZERS:-0}" = 1 ]; then
  echo "test.sh: FISH_SKIP_SANITIZERS=1: sanitizer build skipped"
  exit 0
fi

# RelWithDebInfo, not Debug: at -O0 Eigen and the scenario runs are too slow for the CI budget
# (docs/testing.md has the measured times).
cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFISH_BUILD_TESTS=ON \
  -DFISH_SANITIZE=address,undefined
cmake --build build/asan -j"$jobs"
phase "build/asan built"

# Every report also goes to a file (the fishsim processes the tests start included, whose exit
# status a test may not look at): any file there fails the run. UBSan does not recover
# (-fno-sanitize-recover=all in CMakeLists.txt) and leaks are checked at every exit.
reports="$PWD/build/asan/sanitizer_reports"
rm -rf "$reports"
mkdir -p "$reports"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:check_initialization_order=1:strict_init_order=1:log_path=$reports/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$reports/ubsan"
# Not under the sanitizers: the tests that run whole shipped scenarios (goldens, the 100-fish
# school, the behaviour and real-fish targets, 1e6-step runs). They step the same code as the rest
# for minutes each and, 20-60 times slower here, would take the CI past its limit; peak RSS
# (World.MemoryDoesNotGrowWithSimulatedTime) means nothing under ASan's quarantine either.
slow='Golden|School\.TheShippedSchool|ScenarioCli\.EveryShippedScenarioRuns|NoSelfExcitation'
slow+='|SwimBehaviour\.|TaylorWater\.|World\.MemoryDoesNotGrowWithSimulatedTime'
slow+='|PhysicsIntegrators\.AgreeAtSmallDt'
# The tests that draw through Mesa (EGL, llvmpipe) run with leak checking off: Mesa's DRI driver
# leaves 240 bytes allocated when libEGL unloads it at exit, reported from "<unknown module>" so
# that no suppression can name it (kept loaded with LD_PRELOAD, the same run reports nothing).
# Address and undefined-behaviour errors still fail them.
gl='RenderCli\.|BadRenderInput'
status=0
ctest --test-dir build/asan --output-on-failure -j"$jobs" -E "$slow|$gl" || status=$?
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" \
  ctest --test-dir build/asan --output-on-failure -j"$jobs" -R "$gl" -E "$slow" || status=$?
if compgen -G "$reports/*" >/dev/null; then
  echo "test.sh: sanitizer reports:"
  for f in "$reports"/*; do
    echo "--- $f"
    cat "$f"
  done
  status=1
fi
phase "build/asan suite $([ "$status" = 0 ] && echo passed || echo FAILED)"
exit "$status"
