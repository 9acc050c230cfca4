# The paper's control parameters of Sec 3 as they stand (nu = 10 m^2/s, 1400 m/min, draw 3%).
name: nominal_1400
time:
  end_s: 0.5
  sample_interval_s: 1.0e-4
