# Fig 16 of the paper: the runaway of Fig 13 (5 s modulus drop at 1600 m/min) with the draw raised
# to 3.5 % at t = 15 s, lowered to 3.25 % at 25 s and restored to 3 % at 30 s.
# Material: the calibration of every figure scene (docs/figures.md, "Calibration").
name: fig16_draw_countermeasure
calibration: "E* = 25,500 N m/kg"
machine:
  speed_m_per_min: 1600
web:
  youngs_modulus_Pa: 3.0e7
perturbations:
  - quantity: youngs_modulus
    shape: step
    start_s: 5.0
    duration_s: 5.0
    factor: 0.85
  - quantity: draw
    shape: step
    start_s: 15.0
    duration_s: 10.0
    value: 0.035
  - quantity: draw
    shape: step
    start_s: 25.0
    duration_s: 5.0
    value: 0.0325
time:
  end_s: 45.0
  sample_interval_s: 1.0e-3
  stop_at_break: false
