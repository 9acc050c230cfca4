# Fig 13-14 of the paper: at 1600 m/min a 15 % softer web enters the draw at t = 5 s for 3 s (the
# sweep varies the duration: 3, 4, 5 s). The run goes on after a break-strain crossing, as the
# paper's curves do. Material: the calibration of every figure scene (docs/figures.md, "Calibration").
name: fig13_modulus_drop
calibration: "E* = 25,500 N m/kg"
machine:
  speed_m_per_min: 1600
web:
  youngs_modulus_Pa: 3.0e7
perturbations:
  - quantity: youngs_modulus
    shape: step
    start_s: 5.0
    duration_s: 3.0
    factor: 0.85
time:
  end_s: 45.0
  sample_interval_s: 1.0e-3
  stop_at_break: false
