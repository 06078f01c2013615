#!/usr/bin/env bash
# Regenerates tests/golden/: every shipped scenario run with a row every 0.1 s (a C-start's every
# 0.01 s, a school's every 1 s), plus its provenance.
# Legitimate only for an intended change of the physics or of the outputs, stated in the commit
# message (see tests/golden/README.md). Usage: tools/update_goldens.sh [NAME...] (default: every
# scenario; NAME is a scenario's file name without .yaml, e.g. lighthill_cruise).
set -euo pipefail
cd "$(dirname "$0")/.."
# FISHSIM=path uses that binary instead of building build/main (e.g. the test build's).
fishsim=$(tools/built_fishsim.sh)
version=$($fishsim --version)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scenarios=(config/scenarios/*.yaml)
[ $# -gt 0 ] && scenarios=("${@/#/config/scenarios/}") && scenarios=("${scenarios[@]/%/.yaml}")
for sc in "${scenarios[@]}"; do
  [ -f "$sc" ] || { echo "update_goldens.sh: no scenario $sc" >&2; exit 2; }
  name=$(basename "$sc" .yaml)
  # A row every 0.1 s of simulated time (every 50th step of Tu's 2 ms), the 2 s C-start's every
  # 0.01 s, the 100-fish school's every 1 s with its trajectory on (auto leaves it off above 8
  # fish); the provenance records the overrides and golden_test runs with them.
  step=$($fishsim info "$sc" | sed -n 's/^dt: *\([0-9.e+-]*\) s$/\1/p')
  interval=0.1
  [[ "$name" = *cstart ]] && interval=0.01
  [[ "$name" = *school ]] && interval=1
  every=$(awk -v i="$interval" -v dt="$step" 'BEGIN { printf "%d", i / dt + 0.5 }')
  sets=(output.every=$every)
  [[ "$name" = *school ]] && sets+=(output.trajectory=true)
  args=()
  for s in "${sets[@]}"; do args+=(--set "$s"); done
  $fishsim run "$sc" --out "$tmp/$name" --quiet "${args[@]}" > "$tmp/$name.summary.json"
  cp "$tmp/$name/trajectory.csv" "tests/golden/$name.csv"
  dt=$(sed -n 's/^  "dt": \(.*\),$/\1/p' "$tmp/$name.summary.json")
  integrator=$(sed -n 's/^  "integrator": "\(.*\)",$/\1/p' "$tmp/$name.summary.json")
  hash=$(sed -n 's/^  "state_hash": "\(.*\)"$/\1/p' "$tmp/$name.summary.json")
  cat > "tests/golden/$name.provenance.json" <<JSON
{
  "scenario": "$sc",
  "overrides": [$(printf '"%s", ' "${sets[@]}" | sed 's/, $//')],
  "dt": $dt,
  "integrator": "$integrator",
  "program_version": "$version",
  "state_hash": "$hash",
  "compiler": "$(c++ --version | head -1)",
  "generated_by": "tools/update_goldens.sh"
}
JSON
  echo "golden: $name ($(($(wc -l < "tests/golden/$name.csv") - 1)) rows, state $hash)" >&2
done
[ $# -gt 0 ] && exit 0  # named scenarios only: the picture is left as it is
# The golden picture of the headless renderer (render_cli_test compares against it).
mkdir -p tests/golden/render
$fishsim render config/scenarios/tu_cruise.yaml --png tests/golden/render/cruise_side_t5.png \
  --time 5 --size 320x180 >&2
