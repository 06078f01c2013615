# A school (issue 10): 100 fish of cruise.yaml cruising at speed 0.6 (2 Hz) for 5 s, each
# holding its own initial heading. Their centres of mass are laid out at random (seed 1) in a
# box of 10 x 2 x 10 body lengths (2.5 x 0.5 x 2.5 m) so that no two fish overlap; headings
# spread +-20 degrees about +x and each fish's speed command by +-0.1. The fish do not interact
# through the water (or in any other way): each is an independent body in one world. Fish,
# water, fins, controller, time step and output of cruise.yaml, for 5 s, as
# lighthill_school.yaml (the school's golden runs three times in the tests, under the
# sanitizers too).
base: cruise.yaml
simulation: {duration: 5}
school:
  count: 100
  shape: box
  center: [0, 0, 0]
  size: [2.5, 0.5, 2.5]      # m
  heading_deg: 0
  heading_spread_deg: 20
  speed_spread: 0.1
  seed: 1
