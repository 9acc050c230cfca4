# Golden frame: the side view's teaching arrows (tests/test_render.cpp): at node 0 the pull off
# roll 1 against the adhesion limit with the release gauge, and the free nodes' speed above v1.
name: golden_arrows
web: {viscosity_m2_per_s: 30}
time: {end_s: 0.06, sample_interval_s: 1.0e-3}
render: {force_arrows: true, velocity_arrows: true, inset_plot: false}
outputs: {snapshots: [0.06], snapshot_width: 640, snapshot_height: 360}
