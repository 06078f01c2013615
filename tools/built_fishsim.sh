#!/usr/bin/env bash
# Prints the path of a fishsim program for the tools' scripts: $FISHSIM when set, otherwise
# build/main/tools/fishsim, built (Release, without the tests) with what it needs installed first.
# Build output goes to stderr, so `fishsim=$(tools/built_fishsim.sh)` takes only the path.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -n "${FISHSIM:-}" ]; then
  echo "$FISHSIM"
  exit 0
fi
tools/install_deps.sh >&2
cmake -S . -B build/main -DCMAKE_BUILD_TYPE=Release -DFISH_BUILD_TESTS=OFF >&2
cmake --build build/main -j"$(nproc)" --target fishsim >&2
echo "$PWD/build/main/tools/fishsim"
