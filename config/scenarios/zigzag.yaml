# Zigzag (docs/water.md): cruise at speed 0.6, then four 45 degree turns alternating left and
# right every 3 s from 6 s, with cruise.yaml's routine turn controller; 18 s.
base: cruise.yaml
simulation: {duration: 18}
schedule:
  - {at: 0, action: swim, speed: 0.6}
  - {at: 6, action: turn, direction: left, angle: 45}
  - {at: 9, action: turn, direction: right, angle: 45}
  - {at: 12, action: turn, direction: left, angle: 45}
  - {at: 15, action: turn, direction: right, angle: 45}
