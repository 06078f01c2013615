# A fast-start (C-start) from rest in Taylor's water (issue 11; docs/water.md, C-start): at
# 0.5 s every segment of the left side contracts at once on its fast fibres (to 0.5 of the
# natural length, the fish's fast_contracted_ratio) for 0.09 s (stage 1: the body bends into a
# C), then every segment of the right side at 0.6 of that for 0.03 s (stage 2: the return
# stroke), then the fish coasts. Domenici & Blake (1997): peak speed within about 0.2 s, a turn
# of 30-180 degrees on a radius under 0.3 body lengths. The fin rays of tu_25cm.yaml keep the
# tail fin right side out. The 120 ms stroke is twice a real fish's 40-60 ms: shorter strokes at
# full activation fold the peduncle or the back segment (docs/water.md). Fish, water and fins of
# cruise.yaml; the implicit midpoint at dt 0.5 ms for the fast stroke (heading, distance and
# final speed within 0.5 % of Tu's scheme at 62.5 us; at 2 ms the heading 2.9 %; the W-method of
# cruise.yaml misses the heading by 0.3 deg at 0.5 ms and 3.9 deg at 2 ms: docs/results.md).
base: cruise.yaml
simulation: {dt: 0.0005, duration: 2, integrator: implicit-midpoint}
controller:
  cstart_stage1_s: 0.09
  cstart_stage2_s: 0.03
  cstart_depth: 1
  cstart_return_fraction: 0.6
schedule:
  - {at: 0, action: glide}
  - {at: 0.5, action: c_start, direction: left}
fins: {enabled: true, coefficient: 940}
output: {every: 2}
