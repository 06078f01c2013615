#!/usr/bin/env bash
# The installed package (CTest: install_package; docs/install.md, docs/testing.md).
#   tests/install_check.sh SOURCE_DIR BUILD_DIR [PYTHON]   (PYTHON: the interpreter the module
#                                                         was built for; without it, no module)
# 1. cmake --install BUILD_DIR into a scratch prefix: the program, libraries, headers, data,
#    CMake package and Python module are where docs/install.md says.
# 2. examples/embed built against it with find_package(fishsim), run on an installed scenario.
# 3. The installed fishsim finds fish files in its own share/fishsim (a file only there), and
#    `fishsim init` writes a scenario that the installed program runs from an empty folder; the
#    installed program runs render (the display module) and a CMA-ES tune (its module).
# 4. The installed Python module imports and runs an installed scenario.
# 5. examples/embed built with add_subdirectory of the source tree, with every package but
#    Eigen, yaml-cpp, oneTBB and nlohmann-json disabled (a program that wants the simulation needs
#    no GL, GLFW or ImGui); and the sim library alone configures with only Eigen.
set -euo pipefail
src=$(cd "${1:?usage: install_check.sh SOURCE_DIR BUILD_DIR}" && pwd)
build=$(cd "${2:?usage: install_check.sh SOURCE_DIR BUILD_DIR}" && pwd)
scratch=$(mktemp -d "${TMPDIR:-/tmp}/fishsim-install.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
prefix=$scratch/prefix
python=${3:-}
step() { echo "install_check: $*"; }
fail() { echo "install_check: FAILED: $*" >&2; exit 1; }
source "$(dirname "$0")/installed_tree_checks.sh"

step "cmake --install into $prefix"
cmake --install "$build" --prefix "$prefix" > "$scratch/install.log"
for f in bin/fishsim include/fish/sim/step.h include/fish/config/scenario.h \
         include/fish/world/world.h include/fish/render/skin_mesh.h \
         lib/cmake/fishsim/fishsimConfig.cmake lib/cmake/fishsim/fishsimConfigVersion.cmake \
         lib/cmake/fishsim/fishsimTargets.cmake share/fishsim/scenarios/lighthill_cruise.yaml \
         share/fishsim/fish/tu_lighthill.yaml share/fishsim/scenarios/cruise.yaml \
         share/fishsim/scenarios/sprint.yaml share/fishsim/fish/tu_25cm.yaml; do
  [ -e "$prefix/$f" ] || fail "missing $f"
done
ls "$prefix"/lib*/libfish_sim.a "$prefix"/lib*/libfish_world.a > /dev/null || fail "missing libraries"
if [ -n "$python" ]; then
  pymod=$(ls "$prefix"/lib/python3/dist-packages/fishsim*.so 2> /dev/null || true)
  [ -n "$pymod" ] || fail "missing the Python module under lib/python3/dist-packages"
fi

# A short run of the shipped cruise: its base, only the duration changed.
cat > "$scratch/short.yaml" <<YAML
base: $prefix/share/fishsim/scenarios/lighthill_cruise.yaml
simulation: {duration: 0.2}
YAML

step "examples/embed against the installed package"
cmake -S "$src/examples/embed" -B "$scratch/embed-installed" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$scratch/embed-installed.log" || { cat "$scratch/embed-installed.log"; fail "configure"; }
cmake --build "$scratch/embed-installed" > "$scratch/embed-installed-build.log" || { cat "$scratch/embed-installed-build.log"; fail "build"; }
out=$("$scratch/embed-installed/embed" "$scratch/short.yaml" 25)
grep -q '^t = 0.1000 s, fish 0 of 1, 23 nodes' <<< "$out" || fail "embed printed: $out"
grep -q '"state_hash"' <<< "$out" || fail "embed printed no summary: $out"

step "the installed fishsim finds its own share/fishsim"
cp "$prefix/share/fishsim/fish/tu_lighthill.yaml" "$prefix/share/fishsim/fish/only_installed.yaml"
mkdir "$scratch/user"
cat > "$scratch/user/mine.yaml" <<YAML
base: scenarios/lighthill_cruise.yaml
fish: fish/only_installed.yaml
simulation: {duration: 0.2}
YAML
(cd "$scratch/user" && "$prefix/bin/fishsim" run mine.yaml --out o --quiet > /dev/null) ||
  fail "the installed fishsim did not find scenarios/lighthill_cruise.yaml and fish/only_installed.yaml"
(cd "$scratch/user" && "$prefix/bin/fishsim" init --kind turn turn.yaml > /dev/null &&
  "$prefix/bin/fishsim" run turn.yaml --set simulation.duration=0.2 --out t --quiet > /dev/null) ||
  fail "fishsim init's scenario did not run with the installed program"

# The search's CMA-ES module: the installed program must find it (installed_tree_checks.sh).
write_tune_file "$prefix/share/fishsim/scenarios" "$scratch/user/tune.yaml"
[ -f "$prefix/lib/fishsim/libfish_tune_cmaes.so" ] || fail "missing lib/fishsim/libfish_tune_cmaes.so"
# render and view's display module (tools/fishsim/display_commands.h): the installed program runs it.
[ -f "$prefix/lib/fishsim/libfishsim_display.so" ] || fail "missing lib/fishsim/libfishsim_display.so"
"$prefix/bin/fishsim" render "$scratch/user/mine.yaml" --plot "$scratch/user/path.png" --size 320x240 \
  --quiet > /dev/null && [ -s "$scratch/user/path.png" ] ||
  fail "the installed fishsim render (the display module) did not run"
# The MPI module, when the build makes it (FISH_MPI_MODULE=1, from CTest): beside CMA-ES's.
if [ "${FISH_MPI_MODULE:-0}" = 1 ]; then
  [ -f "$prefix/lib/fishsim/libfish_tune_mpi.so" ] || fail "missing lib/fishsim/libfish_tune_mpi.so"
fi
"$prefix/bin/fishsim" tune "$scratch/user/tune.yaml" --out "$scratch/user/tuned" --threads 1 \
  --quiet > /dev/null || fail "the installed fishsim tune (CMA-ES) did not run"

if [ -n "$python" ]; then
  step "the installed Python module"
  check_python_module "$python" "$prefix/lib/python3/dist-packages" "$prefix" \
    "$prefix/share/fishsim/scenarios" "$scratch/user/tune.yaml"
fi

step "examples/embed with add_subdirectory, no GUI packages"
disabled=()
for p in OpenGL glfw3 glm PkgConfig CLI11 GTest benchmark pybind11 Python3; do
  disabled+=("-DCMAKE_DISABLE_FIND_PACKAGE_$p=ON")
done
cmake -S "$src/examples/embed" -B "$scratch/embed-sub" -DFISHSIM_SOURCE_DIR="$src" \
  -DCMAKE_BUILD_TYPE=Release --no-warn-unused-cli "${disabled[@]}" > "$scratch/embed-sub.log" || { cat "$scratch/embed-sub.log"; fail "configure"; }
cmake --build "$scratch/embed-sub" -j"$(nproc)" > "$scratch/embed-sub-build.log" || { tail -30 "$scratch/embed-sub-build.log"; fail "build"; }
out2=$("$scratch/embed-sub/embed" "$scratch/short.yaml" 25)
[ "$(grep state_hash <<< "$out")" = "$(grep state_hash <<< "$out2")" ] ||
  fail "the two builds of embed differ: $(grep state_hash <<< "$out") / $(grep state_hash <<< "$out2")"

step "sim alone configures with Eigen only"
cmake -S "$src" -B "$scratch/sim-only" -DFISH_BUILD_CONFIG=OFF -DFISH_BUILD_WORLD=OFF \
  -DFISH_BUILD_RENDER=OFF -DFISH_BUILD_TOOLS=OFF -DFISH_BUILD_PYTHON=OFF -DFISH_BUILD_TESTS=OFF \
  --no-warn-unused-cli "${disabled[@]}" -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON -DCMAKE_DISABLE_FIND_PACKAGE_TBB=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON > "$scratch/sim-only.log" || { cat "$scratch/sim-only.log"; fail "configure"; }
step "ok"
