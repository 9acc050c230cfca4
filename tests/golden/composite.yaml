# Golden frame: a composite movie frame, the side view beside plot panels of eps_T and phi1 with
# a cursor and the perturbation's window shaded (tests/test_render.cpp; a movie golden is its
# frame 7, here t = 0.042 s).
name: golden_composite
web: {viscosity_m2_per_s: 30}
perturbations:
  - {quantity: youngs_modulus, shape: step, start_s: 0.03, duration_s: 0.02, factor: 0.85}
time: {end_s: 0.06, sample_interval_s: 1.0e-3}
outputs:
  movie:
    format: png
    fps: 10
    sim_seconds_per_video_second: 0.06
    width: 640
    height: 360
    layout: {panels: [eps_T, phi1_deg], panel_width_px: 240}
render: {inset_plot: false}
