# Movie: Fig 15's grammage held for 8 s at 1600 m/min, a case that runs away: the free web grows
# long and loops, the release point dives down roll 1 (16 s of video, one simulated second per second).
#   opendraw run scenes/movie_fig15_runaway.yaml -> renders/movie_fig15_runaway/movie.mp4
# Material: the calibration of every figure scene (docs/figures.md, "Calibration").
name: movie_fig15_runaway
calibration: "E* = 25,500 N m/kg"
machine:
  speed_m_per_min: 1600
web:
  youngs_modulus_Pa: 3.0e7
perturbations:
  - {quantity: grammage, shape: exponential, start_s: 5.0, duration_s: 8.0, ramp_s: 2.0, factor: 1.15}
time:
  end_s: 20.0
  sample_interval_s: 1.0e-3
  stop_at_break: false
numerics:
  rtol: 1.0e-4  # as the figure sweeps: window means of eps_T within 1e-5 (docs/integrators.md)
verdict:
  runaway_web_length_m: 1.5  # as the figure sweeps (docs/ensembles.md)
render:
  inset_plot: false
outputs:
  snapshots: [14.0]
  movie:
    start_s: 4.0
    sim_seconds_per_video_second: 1.0
    layout: {panels: [eps_T, phi1_deg, web_length_m], panel_width_px: 480}
    captions:
      - {from_s: 4.0, to_s: 5.0, text: "1600 m/min, steady."}
      - {from_s: 5.0, to_s: 9.0, text: "t = 5-7 s: the grammage rises by 15 %: more mass, more centrifugal and gravity load."}
      - {from_s: 9.0, to_s: 15.0, text: "Held for 8 s: the web grows long, the release point dives down roll 1."}
      - {from_s: 15.0, to_s: 20.0, text: "Restored at 15 s, too late: the web keeps looping, a runaway."}
