#!/usr/bin/env bash
# Installs what the build needs, builds fishsim (Release) and runs the main job: until the
# scenario runner lands, the built-in swim of the default fish, printing its summary (JSON).
# Extra arguments go to `fishsim swim` (see `fishsim swim --help`).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh >&2
cmake -S . -B build/main -DCMAKE_BUILD_TYPE=Release -DFISH_BUILD_TESTS=OFF >&2
cmake --build build/main -j"$(nproc)" --target fishsim >&2
build/main/tools/fishsim swim "$@"
