# Glide (issue 11's glide target, docs/water.md): cruise at speed 0.45 (1.5 Hz; about 1.15
# BL/s) for 12 s, then relax every muscle and coast for 10 s, the pectoral fins balancing. The
# speed halves in 2-7 s for a real fish of this shape (drag coefficient on wetted area
# 0.0075-0.03). Fish, water and controller of cruise.yaml.
base: cruise.yaml
simulation: {duration: 22}
schedule:
  - {at: 0, action: swim, speed: 0.45}
  - {at: 12, action: glide}
