# A routine 180 degree left turn (docs/water.md): cruise at speed 0.6, turn at 8 s with
# cruise.yaml's turn controller (a 3 Hz turn wave, the tail biased fully to the turn side with a
# swing of 0.7), so the turn is not a sprint: the speed during it stays within 0.5-1.1 x the
# speed before it (docs/water.md, Calibration). Then cruise on the new heading.
base: cruise.yaml
simulation: {duration: 18}
schedule:
  - {at: 0, action: swim, speed: 0.6}
  - {at: 8, action: turn, direction: left, angle: 180}
