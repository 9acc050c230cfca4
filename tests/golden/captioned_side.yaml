# Golden frame: the steady side view with a timed caption that wraps (tests/test_render.cpp).
name: golden_captioned_side
web: {viscosity_m2_per_s: 30}
time: {end_s: 0.06, sample_interval_s: 1.0e-3}
outputs:
  snapshots: [0.06]
  snapshot_width: 640
  snapshot_height: 360
  movie:
    enabled: false
    captions:
      - {from_s: 0.05, to_s: 0.07, text: "Node 0 lets go of roll 1 when the pull normal to the roll exceeds the adhesion limit W_a' W: the release point."}
      - {from_s: 0.0, to_s: 0.05, text: "An earlier caption, gone by t = 0.05 s."}
