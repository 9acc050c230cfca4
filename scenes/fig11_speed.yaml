# Fig 11-12 of the paper: the control parameters of Sec 3 (nu = 10 m^2/s, N = 40) at one machine
# speed, recorded at t = 0.32 s. Material: the calibration of every figure scene (README).
name: fig11_speed
calibration: "E* = 25,500 N m/kg"
machine:
  speed_m_per_min: 1400
web:
  youngs_modulus_Pa: 3.0e7
numerics:
  # The paper's scheme (Sec 2.1). Every figure's acceptance numbers (README, "The paper's
  # figures") were measured with it; the adaptive integrators are more accurate, and under gbs the 4 s
  # drop of Fig 13 is slower to return (README, "Where the model ... differs").
  integrator: richardson_euler
time:
  end_s: 0.32
  sample_interval_s: 1.0e-4
  stop_at_break: false
