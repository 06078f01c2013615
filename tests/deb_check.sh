#!/usr/bin/env bash
# The Debian package (CTest: deb_package; docs/install.md, The Debian package).
#   tests/deb_check.sh BUILD_DIR [PYTHON]   (PYTHON: the interpreter the module was built for;
#                                           without it, the package has no module to check)
# 1. cpack -G DEB in BUILD_DIR makes fishsim_VERSION_ARCH.deb (in a scratch folder).
# 2. Its control fields: the package's name, version, architecture, and dependencies on the
#    shared libraries the program and its modules link (found by dpkg-shlibdeps: GLFW, EGL and
#    OpenGL come from the display module) and on ffmpeg (and numpy).
# 3. Its dependencies are satisfiable here: `apt-get install --simulate ./fishsim_*.deb`.
# 4. Its files: the program, the shipped scenarios and fish, headers, libraries, the CMake
#    package and the Python module, all under /usr, and no file outside /usr.
# 5. Unpacked into a scratch root (dpkg -x), the program runs the shipped lighthill_cruise.yaml as the
#    issue's user would run /usr/share/fishsim/scenarios/lighthill_cruise.yaml, finds the shipped fish from
#    an empty folder through its own share/fishsim, render (the display module) and a CMA-ES
#    tune run, and the module imports and runs.
set -euo pipefail
build=$(cd "${1:?usage: deb_check.sh BUILD_DIR [PYTHON]}" && pwd)
python=${2:-}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/fishsim-deb.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
step() { echo "deb_check: $*"; }
fail() { echo "deb_check: FAILED: $*" >&2; exit 1; }
source "$(dirname "$0")/installed_tree_checks.sh"

step "cpack -G DEB"
(cd "$scratch" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/pkg" \
  > "$scratch/cpack.log" 2>&1) || { tail -30 "$scratch/cpack.log"; fail "cpack"; }
mapfile -t debs < <(ls "$scratch"/pkg/fishsim_*.deb 2> /dev/null)
[ "${#debs[@]}" -eq 1 ] || fail "expected one fishsim_*.deb in $scratch/pkg, found ${#debs[@]}"
deb=${debs[0]}
step "made $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"

step "control fields"
field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = fishsim ] || fail "Package: $(field Package)"
arch=$(dpkg --print-architecture)
[ "$(field Architecture)" = "$arch" ] || fail "Architecture: $(field Architecture), not $arch"
[ "$(basename "$deb")" = "fishsim_$(field Version)_$arch.deb" ] || fail "file name $(basename "$deb")"
depends=$(field Depends)
wanted=(libc6 libstdc++6 libyaml-cpp0.7 libtbb12 libglfw3 libegl1 libopengl0 ffmpeg)
[ -n "$python" ] && wanted+=(python3 python3-numpy)
# The package names of Depends, one a line (versions dropped).
names=$(sed 's/([^)]*)//g; s/, */\n/g; s/ //g' <<< "$depends")
for p in "${wanted[@]}"; do
  grep -qxF "$p" <<< "$names" || fail "Depends lacks $p: $depends"
done

step "dependencies satisfiable: apt-get install --simulate"
apt-get install --simulate --no-install-recommends "$deb" > "$scratch/apt.log" 2>&1 ||
  { cat "$scratch/apt.log"; fail "apt-get cannot install the package's dependencies"; }
grep -qE "^Inst fishsim " "$scratch/apt.log" || { cat "$scratch/apt.log"; fail "apt-get would not install fishsim"; }

step "file list"
dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' > "$scratch/files.txt"
for f in /usr/bin/fishsim /usr/share/fishsim/scenarios/lighthill_cruise.yaml \
         /usr/share/fishsim/fish/tu_lighthill.yaml /usr/share/fishsim/scenarios/cruise.yaml \
         /usr/share/fishsim/scenarios/sprint.yaml /usr/share/fishsim/fish/tu_25cm.yaml \
         /usr/include/fish/sim/step.h \
         /usr/include/fish/world/world.h; do
  grep -qxF "$f" "$scratch/files.txt" || fail "the package lacks $f"
done
# The libraries and the CMake package: in /usr/lib/<multiarch> when the tree was configured for
# prefix /usr (GNUInstallDirs), else in /usr/lib; find_package(fishsim) looks in both.
multiarch=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2> /dev/null || gcc -print-multiarch)
libdir=
for d in "/usr/lib/$multiarch" /usr/lib; do
  grep -qxF "$d/libfish_sim.a" "$scratch/files.txt" && { libdir=$d; break; }
done
[ -n "$libdir" ] || fail "the package lacks libfish_sim.a in /usr/lib/$multiarch or /usr/lib"
for f in libfish_config.a libfish_world.a cmake/fishsim/fishsimConfig.cmake \
         cmake/fishsim/fishsimConfigVersion.cmake cmake/fishsim/fishsimTargets.cmake; do
  grep -qxF "$libdir/$f" "$scratch/files.txt" || fail "the package lacks $libdir/$f"
done
if [ -n "$python" ]; then
  grep -qE '^/usr/lib/python3/dist-packages/fishsim.*\.so$' "$scratch/files.txt" ||
    fail "the package lacks the Python module under /usr/lib/python3/dist-packages"
fi
# The modules: CMA-ES and display always, MPI when the build has it.
grep -qxF /usr/lib/fishsim/libfish_tune_cmaes.so "$scratch/files.txt" ||
  fail "the package lacks /usr/lib/fishsim/libfish_tune_cmaes.so"
grep -qxF /usr/lib/fishsim/libfishsim_display.so "$scratch/files.txt" ||
  fail "the package lacks /usr/lib/fishsim/libfishsim_display.so"
if [ "${FISH_MPI_MODULE:-0}" = 1 ]; then  # from CTest: the build makes the MPI module
  grep -qxF /usr/lib/fishsim/libfish_tune_mpi.so "$scratch/files.txt" ||
    fail "the package lacks /usr/lib/fishsim/libfish_tune_mpi.so"
fi
outside=$(grep -vE '^/$|^/usr(/|$)' "$scratch/files.txt" || true)
[ -z "$outside" ] || fail "files outside /usr: $outside"

step "unpacked with dpkg -x: the program runs the shipped cruise"
root=$scratch/root
dpkg -x "$deb" "$root"
"$root/usr/bin/fishsim" --version > /dev/null || fail "the packaged fishsim does not start"
"$root/usr/bin/fishsim" run "$root/usr/share/fishsim/scenarios/lighthill_cruise.yaml" --out "$scratch/cruise" \
  --quiet > /dev/null || fail "fishsim run usr/share/fishsim/scenarios/lighthill_cruise.yaml"
grep -q '"complete": true' "$scratch/cruise/summary.json" ||
  fail "the cruise did not complete: $(cat "$scratch/cruise/summary.json")"
mkdir "$scratch/empty"
(cd "$scratch/empty" && "$root/usr/bin/fishsim" run scenarios/lighthill_turn_left.yaml \
  --set simulation.duration=0.2 --out o --quiet > /dev/null) ||
  fail "the packaged fishsim did not find scenarios/lighthill_turn_left.yaml in its share/fishsim"
# The default sprint is `base: cruise.yaml`: the chain resolves inside the installed share/fishsim.
(cd "$scratch/empty" && "$root/usr/bin/fishsim" run scenarios/sprint.yaml \
  --set simulation.duration=0.2 --out s --quiet > /dev/null) ||
  fail "the packaged fishsim could not run scenarios/sprint.yaml (base: cruise.yaml) from its share/fishsim"

# render's display module is found beside the unpacked program.
"$root/usr/bin/fishsim" render "$root/usr/share/fishsim/scenarios/lighthill_cruise.yaml" \
  --set simulation.duration=0.2 --plot "$scratch/path.png" --size 320x240 --quiet > /dev/null &&
  [ -s "$scratch/path.png" ] || fail "the packaged fishsim render (the display module) did not run"

# The search's CMA-ES module is found beside the unpacked program (installed_tree_checks.sh).
write_tune_file "$root/usr/share/fishsim/scenarios" "$scratch/tune.yaml"
"$root/usr/bin/fishsim" tune "$scratch/tune.yaml" --out "$scratch/tuned" --threads 1 --quiet \
  > /dev/null || fail "the packaged fishsim tune (CMA-ES) did not run"

if [ -n "$python" ]; then
  step "unpacked: the Python module"
  check_python_module "$python" "$root/usr/lib/python3/dist-packages" "$root" \
    "$root/usr/share/fishsim/scenarios" "$scratch/tune.yaml"
fi
step "ok"
