# Movie: Fig 17, the same 5 s modulus drop at 1400 m/min: the web barely moves and recovers
# smoothly (21 s of video, one simulated second per second).
#   opendraw run scenes/movie_fig17_1400.yaml -> renders/movie_fig17_1400/movie.mp4
# Material: the calibration of every figure scene (docs/figures.md, "Calibration").
name: movie_fig17_1400
calibration: "E* = 25,500 N m/kg"
machine:
  speed_m_per_min: 1400
web:
  youngs_modulus_Pa: 3.0e7
perturbations:
  - {quantity: youngs_modulus, shape: step, start_s: 5.0, duration_s: 5.0, factor: 0.85}
time:
  end_s: 25.0
  sample_interval_s: 1.0e-3
  stop_at_break: false
numerics:
  rtol: 1.0e-4  # as the figure sweeps: window means of eps_T within 1e-5 (docs/integrators.md)
verdict:
  runaway_web_length_m: 1.5  # as the figure sweeps (docs/ensembles.md)
render:
  inset_plot: false
outputs:
  snapshots: [8.0]
  movie:
    start_s: 4.0
    sim_seconds_per_video_second: 1.0
    layout: {panels: [eps_T, phi1_deg, web_length_m], panel_width_px: 480}
    captions:
      - {from_s: 4.0, to_s: 5.0, text: "1400 m/min, steady."}
      - {from_s: 5.0, to_s: 10.0, text: "t = 5 s: a 15 % softer web for 5 s. At this speed the release point barely moves."}
      - {from_s: 10.0, to_s: 25.0, text: "Restored at 10 s: the web recovers smoothly, as in the paper's Fig 17."}
