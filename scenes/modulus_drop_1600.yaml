# Fig 13 of the paper: at 1600 m/min a 15% softer web enters the draw at t = 5 s for 3 s.
# The paper's control parameters otherwise (nu = 10 m^2/s, E = 3.5e7 Pa, N = 40). With these
# nominal values the run recovers (docs/figures.md: runaway starts near 1780 m/min, not 1500-1700).
name: modulus_drop_1600
machine:
  speed_m_per_min: 1600
perturbations:
  - quantity: youngs_modulus
    shape: step
    start_s: 5.0
    duration_s: 3.0
    factor: 0.85
time:
  end_s: 20.0
  sample_interval_s: 1.0e-3
  stop_at_break: true
