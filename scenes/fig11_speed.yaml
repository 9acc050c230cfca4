# Fig 11-12 of the paper: the control parameters of Sec 3 (nu = 10 m^2/s, N = 40) at one machine
# speed, recorded at t = 0.32 s. Material: the calibration of every figure scene (docs/figures.md).
name: fig11_speed
calibration: "E* = 25,500 N m/kg"
machine:
  speed_m_per_min: 1400
web:
  youngs_modulus_Pa: 3.0e7
time:
  end_s: 0.32
  sample_interval_s: 1.0e-4
  stop_at_break: false
