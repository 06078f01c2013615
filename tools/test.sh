#!/usr/bin/env bash
# Installs what the build and tests need, builds (RelWithDebInfo: optimised, asserts on) and runs
# the whole test suite; then the reliability half, tools/reliability.sh (ASan, UBSan and LSan,
# libFuzzer, valgrind; docs/testing.md, Reliability). This is the README's test command; .ci/run
# runs it. FISH_SKIP_RELIABILITY=1 stops after the normal suite (a quick local check).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh
cmake -S . -B build/test -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFISH_BUILD_TESTS=ON
cmake --build build/test -j"$(nproc)"
ctest --test-dir build/test --output-on-failure -j"$(nproc)"
[ "${FISH_SKIP_RELIABILITY:-0}" = 1 ] || tools/reliability.sh build/test/tools/fishsim
