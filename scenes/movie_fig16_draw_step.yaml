# Movie: Fig 16's countermeasure. After Fig 13's 5 s modulus drop at 1600 m/min the web runs away;
# raising the draw to 3.5 % at 15 s pulls it back, and the draw returns to 3 % in two steps
# (36 s of video, one simulated second per second).
#   opendraw run scenes/movie_fig16_draw_step.yaml -> renders/movie_fig16_draw_step/movie.mp4
# Material: the calibration of every figure scene (docs/figures.md, "Calibration").
name: movie_fig16_draw_step
calibration: "E* = 25,500 N m/kg"
machine:
  speed_m_per_min: 1600
web:
  youngs_modulus_Pa: 3.0e7
perturbations:
  - {quantity: youngs_modulus, shape: step, start_s: 5.0, duration_s: 5.0, factor: 0.85}
  - {quantity: draw, shape: step, start_s: 15.0, duration_s: 10.0, value: 0.035}
  - {quantity: draw, shape: step, start_s: 25.0, duration_s: 5.0, value: 0.0325}
time:
  end_s: 40.0
  sample_interval_s: 1.0e-3
  stop_at_break: false
numerics:
  rtol: 1.0e-4  # as the figure sweeps: window means of eps_T within 1e-5 (docs/integrators.md)
verdict:
  runaway_web_length_m: 1.5  # as the figure sweeps (docs/ensembles.md)
render:
  inset_plot: false
outputs:
  snapshots: [17.0]
  movie:
    start_s: 4.0
    sim_seconds_per_video_second: 1.0
    layout: {panels: [eps_T, phi1_deg, web_length_m], panel_width_px: 480}
    captions:
      - {from_s: 4.0, to_s: 5.0, text: "1600 m/min, draw 3 %, steady."}
      - {from_s: 5.0, to_s: 10.0, text: "t = 5 s: a 15 % softer web for 5 s. The web starts to run away."}
      - {from_s: 10.0, to_s: 15.0, text: "Restored at 10 s, but the long web keeps looping: a runaway."}
      - {from_s: 15.0, to_s: 25.0, text: "t = 15 s: the operator raises the draw to 3.5 %. The web is pulled back."}
      - {from_s: 25.0, to_s: 30.0, text: "t = 25 s: draw 3.25 %."}
      - {from_s: 30.0, to_s: 40.0, text: "t = 30 s: draw 3 % again, and the draw stays steady."}
