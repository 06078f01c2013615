#!/usr/bin/env bash
# fishsim tune and sweep under MPI (docs/tuning.md, MPI): the same tune file on one process with
# one thread and on 2 ranks of mpirun on this machine must give byte-identical evaluations.csv and
# tuned.yaml, and the same report.json except wall time, rate, threads and ranks; a sweep's
# sweep.csv and sweep.json must be byte-identical too. Usage: tune_mpi_test.sh FISHSIM MPIEXEC SRC
set -euo pipefail
fishsim=$1 mpiexec=$2 src=$3
dir=$(mktemp -d /tmp/tune_mpi_test.XXXXXX)
trap 'rm -rf "$dir"' EXIT
# mpirun refuses root unless told (CI containers run as root); oversubscribe: 2 ranks on 1 core.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
cat >"$dir/tune.yaml" <<YAML
scenario: $src/config/scenarios/tu_cruise.yaml
set: [simulation.duration=1.5]
parameters:
  - {path: controller.phase_lag_deg, min: 0, max: 180, initial: 150}
  - {path: schedule.0.speed, min: 0.2, max: 1.0, initial: 0.3}
objective:
  - {maximize: mean_speed_bl_per_s}
  - {minimize: effort, weight: 0.1}
optimizer: {method: cmaes, population: 5}
budget: 15
seed: 7
YAML
"$fishsim" tune "$dir/tune.yaml" --out "$dir/one" --threads 1 --quiet >"$dir/one.out"
"$mpiexec" -np 2 "$fishsim" tune "$dir/tune.yaml" --out "$dir/two" --threads 1 --quiet \
  >"$dir/two.out"
grep -q '"ranks": 2' "$dir/two.out" || { echo "FAIL: the MPI run did not use 2 ranks"; exit 1; }
cmp "$dir/one/evaluations.csv" "$dir/two/evaluations.csv"
cmp "$dir/one/tuned.yaml" "$dir/two/tuned.yaml"
strip() { grep -v -E '"(wall_s|evaluations_per_s|threads|ranks)"' "$1"; }
diff <(strip "$dir/one/report.json") <(strip "$dir/two/report.json")
[ "$(grep -c . "$dir/one/evaluations.csv")" -eq 16 ] || { echo "FAIL: expected 15 rows"; exit 1; }
# The sweep: 5 runs, so rank 0 runs 3 and rank 1 runs 2.
vary=(--vary schedule.0.speed=0.3:0.7:0.1 --set simulation.duration=1)
"$fishsim" sweep "$src/config/scenarios/tu_cruise.yaml" "${vary[@]}" --out "$dir/s1" \
  --threads 1 >/dev/null
"$mpiexec" -np 2 "$fishsim" sweep "$src/config/scenarios/tu_cruise.yaml" "${vary[@]}" \
  --out "$dir/s2" --threads 1 >"$dir/s2.out"
grep -q 'on 2 rank' "$dir/s2.out" || { echo "FAIL: the MPI sweep did not use 2 ranks"; exit 1; }
cmp "$dir/s1/sweep.csv" "$dir/s2/sweep.csv"
cmp "$dir/s1/sweep.json" "$dir/s2/sweep.json"
echo "tune_mpi: 2 ranks = 1 thread (tune: 15 evaluations; sweep: 5 runs)"
