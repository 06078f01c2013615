# Sprint (docs/water.md): cruise.yaml's fish, water and controller at speed command 1 (4 Hz,
# depth 0.6) for 20 s, holding the heading: about 3.0 BL/s (0.75 m/s) at a stride of 0.75 BL.
base: cruise.yaml
schedule:
  - {at: 0, action: swim, speed: 1.0}
