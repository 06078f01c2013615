#!/usr/bin/env bash
# Installs what the build and tests need, builds (RelWithDebInfo: optimised, asserts on) and runs
# the whole test suite. This is the README's test command; .ci/run runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh
cmake -S . -B build/test -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFISH_BUILD_TESTS=ON
cmake --build build/test -j"$(nproc)"
ctest --test-dir build/test --output-on-failure -j"$(nproc)"
