# Runnability map: the status of a 3 s run (steady, transient or break) over machine speed and
# Young's modulus, N = 40, nu = 10 m^2/s. It measures where runaway starts for the paper's
# E = 3.5e7 Pa and for the figure calibration E = 3.0e7 Pa (README, "Calibration").
#   opendraw sweep scenes/runnability_map.sweep.yaml   -> renders/runnability_map/runnability_map.{svg,png}
name: runnability_map
scene: fig11_speed.yaml
set:
  time.end_s: 3
  time.sample_interval_s: 1.0e-3
  time.stop_at_break: true
grid:
  web.youngs_modulus_Pa: [2.6e7, 2.8e7, 3.0e7, 3.2e7, 3.5e7, 3.8e7]
  machine.speed_m_per_min: [1400, 1450, 1500, 1550, 1600, 1650, 1700, 1750, 1800, 1850, 1900]
plots:
  - kind: map
    name: runnability_map
    x: machine.speed_m_per_min
    y: web.youngs_modulus_Pa
    caption: "Runnability: status of a 3 s run from the straight initial web (steady: ε_{T} and φ_{1} settled at the draw; transient: still moving; break: the largest strain crossed 4 %)."
