# The scene of lesson 3 (lesson_speed.sweep.yaml): the figure scenes' material at 1400 m/min, run
# for 4 s from the straight web, shown from t = 0.1 s at 0.2 simulated seconds per second of video.
# Material: the calibration of every figure scene (docs/figures.md, "Calibration").
name: lesson_speed
calibration: "E* = 25,500 N m/kg"
machine:
  speed_m_per_min: 1400
web:
  youngs_modulus_Pa: 3.0e7
time:
  end_s: 4.0
  sample_interval_s: 1.0e-3
  stop_at_break: false
numerics:
  rtol: 1.0e-4  # as the figure sweeps: window means of eps_T within 1e-5 (docs/integrators.md)
verdict:
  startup_s: 0.05  # as the runnability map: the start-up's overshoot is not the draw's verdict
render:
  inset_plot: false
  zoom_inset_m: 0.03
outputs:
  movie:
    start_s: 0.1
    sim_seconds_per_video_second: 0.2
    captions:
      - {from_s: 0.1, to_s: 1.0, text: "The same web, the same draw, at two speeds: 1400 and 1800 m/min."}
      - {from_s: 1.0, to_s: 2.5, text: "At 1400 m/min the release point settles near φ1 = +7°. At 1800 m/min it leaves roll 1 lower and keeps falling."}
      - {from_s: 2.5, to_s: 4.0, text: "The curved web's centrifugal force grows with speed (the paper's Sec 3): the faster web's free span keeps growing, and it runs away."}
