# Movie: Fig 13's 3 s modulus drop at 1600 m/min as it happens, the draw view beside live plots of
# eps_T, phi1 and the free web's length (26 s of video, one simulated second per second).
#   opendraw run scenes/movie_fig13_drop.yaml -> renders/movie_fig13_drop/movie.mp4
# Material: the calibration of every figure scene (docs/figures.md, "Calibration").
name: movie_fig13_drop
calibration: "E* = 25,500 N m/kg"
machine:
  speed_m_per_min: 1600
web:
  youngs_modulus_Pa: 3.0e7
perturbations:
  - {quantity: youngs_modulus, shape: step, start_s: 5.0, duration_s: 3.0, factor: 0.85}
time:
  end_s: 30.0
  sample_interval_s: 1.0e-3
  stop_at_break: false
numerics:
  rtol: 1.0e-4  # as the figure sweeps: window means of eps_T within 1e-5 (docs/integrators.md)
verdict:
  runaway_web_length_m: 1.5  # as the figure sweeps (docs/ensembles.md)
render:
  inset_plot: false
outputs:
  snapshots: [12.0]
  movie:
    start_s: 4.0
    sim_seconds_per_video_second: 1.0
    layout: {panels: [eps_T, phi1_deg, web_length_m], panel_width_px: 480}
    captions:
      - {from_s: 4.0, to_s: 5.0, text: "1600 m/min, steady: the web leaves roll 1 at phi1 = +1 deg."}
      - {from_s: 5.0, to_s: 8.0, text: "t = 5 s: a 15 % softer web enters. The release point moves down roll 1."}
      - {from_s: 8.0, to_s: 14.0, text: "t = 8 s: the modulus is back, but the web stays long and sharply bent."}
      - {from_s: 14.0, to_s: 26.0, text: "The release point climbs back slowly as the free web shortens."}
      - {from_s: 26.0, to_s: 30.0, text: "Recovered: a steady draw again, phi1 near -0.7 deg."}
