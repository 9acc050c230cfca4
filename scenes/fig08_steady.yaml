# Fig 8-10 of the paper: the steady state at 1400 m/min with nu = 30 m^2/s (Sec 3.1), the strain,
# strain rate and curvature along the web at t = 0.5 s (steady within 0.05 s, as in the paper).
# Material: the one calibration of every figure scene (docs/figures.md, "Calibration"): E = 3.0e7 Pa.
name: fig08_steady
calibration: "E* = 25,500 N m/kg"
machine:
  speed_m_per_min: 1400
  draw: 0.03
web:
  youngs_modulus_Pa: 3.0e7
  viscosity_m2_per_s: 30
numerics:
  nodes: 40
time:
  end_s: 0.5
  sample_interval_s: 1.0e-4
outputs:
  profiles_at_s: [0.5]
