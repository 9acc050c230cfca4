# Runnability map: the status of a 3 s run (steady, transient or break) over machine speed and
# Young's modulus, N = 40, nu = 10 m^2/s. It measures where runaway starts for the paper's
# E = 3.5e7 Pa and for the figure calibration E = 3.0e7 Pa (docs/figures.md, "Calibration").
#   opendraw sweep scenes/runnability_map.sweep.yaml   -> renders/runnability_map/runnability_map.{svg,png}
name: runnability_map
scene: fig11_speed.yaml
set:
  time.end_s: 3
  time.sample_interval_s: 1.0e-3
  time.stop_at_break: true
  # Verdicts of the draw, not of the start-up from the straight web: the overshoot of the first
  # 20-40 ms crosses the break strain at high speeds, so the break and runaway tests start at
  # 50 ms. Each cell is an ensemble of 5 members with 1 % formation noise (grammage, E and
  # roll-1 adhesion, correlated over 5 cm of web); a member stops once its verdict is settled:
  # runaway when phi1 falls below -20 deg or the web passes 0.5 m (no steady state of these
  # runs lies below -1 deg or above 0.3 m), steady when 1.5 s of samples has settled (a drift of
  # phi1 faster than 0.42 deg/s fails that, where the status over a whole 3 s run lets up to
  # 0.83 deg/s pass). rtol 1e-4
  # keeps the window means of eps_T within 1e-5 on the 30 s transient of bench (c).
  verdict.startup_s: 0.05
  verdict.runaway_phi1_deg: -20
  verdict.runaway_web_length_m: 0.5
  verdict.settle_window_s: 1.5
  numerics.rtol: 1.0e-4
  ensemble.members: 5
  ensemble.seed: 1
  ensemble.formation.cv: 0.01
  ensemble.formation.correlation_length_m: 0.05
  ensemble.stop_at_verdict: true
grid:
  web.youngs_modulus_Pa: [2.6e7, 2.8e7, 3.0e7, 3.2e7, 3.5e7, 3.8e7]
  machine.speed_m_per_min: [1400, 1450, 1500, 1550, 1600, 1650, 1700, 1750, 1800, 1850, 1900]
plots:
  - kind: map
    name: runnability_map
    x: machine.speed_m_per_min
    y: web.youngs_modulus_Pa
    caption: "Runnability: each cell's verdicts over 3 s from the straight initial web (steady: ε_{T} and φ_{1} settled at the draw; runaway: φ_{1} below −20°, a web longer than 0.5 m, or still moving at 3 s; break: the largest strain crossed 4 % after the start-up's first 50 ms)."
