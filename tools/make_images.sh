#!/usr/bin/env bash
# Makes the README's pictures in docs/images/ from the shipped scenarios, headless (Mesa's EGL
# surfaceless platform: no display, no GPU):
#   docs/images/cruise_side.png     the fish of config/scenarios/cruise.yaml at t = 5 s, side view
#   docs/images/turn_left_path.png  the path of config/scenarios/turn_left.yaml seen from above
# Usage: tools/make_images.sh   (FISHSIM=path uses that binary instead of building build/main)
# Rerun it when the physics, the shipped scenarios or the renderer change, and commit the
# pictures with that change.
set -euo pipefail
cd "$(dirname "$0")/.."
fishsim=$(tools/built_fishsim.sh)
mkdir -p docs/images
# The commands are the ones the README quotes under each picture.
"$fishsim" render config/scenarios/cruise.yaml --png docs/images/cruise_side.png --time 5 \
  --size 960x400 --quiet
"$fishsim" render config/scenarios/turn_left.yaml --plot docs/images/turn_left_path.png \
  --size 960x540 --quiet
ls -l docs/images/cruise_side.png docs/images/turn_left_path.png
