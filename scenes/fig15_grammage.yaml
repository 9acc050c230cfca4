# Fig 15 of the paper: at 1600 m/min the grammage of the incoming web rises by 15 % over 2 s from
# t = 5 s (exponential ramp), stays for the duration (the sweep: 6-10 s, counted from t = 5 s to
# the start of the 2 s exponential restoration). Material: the figure calibration (docs/figures.md).
name: fig15_grammage
calibration: "E* = 25,500 N m/kg"
machine:
  speed_m_per_min: 1600
web:
  youngs_modulus_Pa: 3.0e7
perturbations:
  - quantity: grammage
    shape: exponential
    start_s: 5.0
    duration_s: 6.0
    ramp_s: 2.0
    factor: 1.15
time:
  end_s: 60.0
  sample_interval_s: 1.0e-3
  stop_at_break: false
