# Checks of an installed fishsim tree, shared by tests/install_check.sh (cmake --install) and
# tests/deb_check.sh (the unpacked Debian package); sourced, not run. Each fails through the
# caller's fail().

# write_tune_file SCENARIOS FILE: a search of five CMA-ES evaluations of SCENARIOS's
# lighthill_cruise.yaml (0.2 s each) into FILE. CMA-ES runs in the module
# lib/fishsim/libfish_tune_cmaes.so, loaded when a search starts (tune/src/cmaes_module.h), so a
# tree whose program cannot find it fails the search.
write_tune_file() {
  cat > "$2" <<YAML
scenario: $1/lighthill_cruise.yaml
set: [simulation.duration=0.2]
parameters:
  - {path: controller.phase_lag_deg, min: 90, max: 130}
objective:
  - {maximize: mean_speed_bl_per_s}
optimizer: {method: cmaes, population: 5}
budget: 5
YAML
}

# check_python_module PYTHON PYTHONPATH TREE SCENARIOS TUNE_FILE: the module imported from
# PYTHONPATH comes from TREE, runs SCENARIOS's lighthill_cruise.yaml and the search of TUNE_FILE.
check_python_module() {
  PYTHONPATH=$2 "$1" - "$3" "$4" "$5" <<'PY' || fail "the Python module from $3"
import sys, fishsim
tree, scenarios, tune = sys.argv[1:4]
assert fishsim.__file__.startswith(tree), fishsim.__file__
r = fishsim.run(scenarios + "/lighthill_cruise.yaml", {"simulation.duration": 0.2})
assert r.complete and len(r.trajectory["t"]) > 10
t = fishsim.tune(tune, threads=1)
assert t["report"]["evaluations"] == 5, t["report"]
PY
}
