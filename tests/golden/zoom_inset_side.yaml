# Golden frame: the steady side view with a zoom inset on the release point (tests/test_render.cpp).
name: golden_zoom_inset_side
web: {viscosity_m2_per_s: 30}
time: {end_s: 0.06, sample_interval_s: 1.0e-3}
outputs: {snapshots: [0.06], snapshot_width: 640, snapshot_height: 360}
render: {zoom_inset_m: 0.03}
