# turn_left.yaml's routine 180 degree turn to the right: the mirror image (the fish is symmetric
# left to right, so the path mirrors turn_left.yaml's to round-off).
base: turn_left.yaml
schedule:
  - {at: 0, action: swim, speed: 0.6}
  - {at: 8, action: turn, direction: right, angle: 180}
