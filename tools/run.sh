#!/usr/bin/env bash
# Installs what the build needs, builds fishsim (Release) and runs the main job: a scenario
# (default config/scenarios/cruise.yaml) into out/, printing its summary (JSON).
# Usage: tools/run.sh [SCENARIO.yaml] [fishsim run options...]   (see `fishsim run --help`)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh >&2
cmake -S . -B build/main -DCMAKE_BUILD_TYPE=Release -DFISH_BUILD_TESTS=OFF >&2
cmake --build build/main -j"$(nproc)" --target fishsim >&2
scenario=config/scenarios/cruise.yaml
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then scenario=$1; shift; fi
build/main/tools/fishsim run "$scenario" --out out "$@"
