# The scene of the movie sweep movie_fig13_compare.sweep.yaml: Fig 13's modulus drop at 1600 m/min
# (E falls by 15 % at t = 5 s), its movie clock (a time-lapse from t = 4 s that slows down
# around the perturbations) and the verdict stops of the figure sweeps (docs/ensembles.md).
# Material: the calibration of every figure scene (docs/figures.md, "Calibration").
name: movie_fig13_compare
calibration: "E* = 25,500 N m/kg"
machine:
  speed_m_per_min: 1600
web:
  youngs_modulus_Pa: 3.0e7
perturbations:
  - {quantity: youngs_modulus, shape: step, start_s: 5.0, duration_s: 3.0, factor: 0.85}
time:
  end_s: 35.0
  sample_interval_s: 1.0e-3
  stop_at_break: false
numerics:
  rtol: 1.0e-4  # as the figure sweeps: window means of eps_T within 1e-5 (docs/integrators.md)
verdict:
  runaway_web_length_m: 1.5
  settle_window_s: 5
  steady_web_length_max_m: 0.5
ensemble:
  stop_at_verdict: true  # a run that has run away (a free web past 1.5 m) ends there
render:
  inset_plot: false
outputs:
  movie:
    start_s: 4.0
    # A time-lapse of 2 simulated seconds per second of video, slowing to 0.75 around the
    # perturbations' starts and ends (every run's: the sweep shares one clock).
    sim_seconds_per_video_second: 2.0
    slow_down: {at_perturbations: true, sim_seconds_per_video_second: 0.75, width_s: 2.5}
