# Fig 11 (top, middle) and Fig 12 (bottom): eps_T, phi1 and the take-off angle at t = 0.32 s
# against machine speed.
#   opendraw sweep scenes/fig11_speed_sweep.sweep.yaml  -> renders/fig11_speed_sweep/fig11_speed.{svg,png}
name: fig11_speed_sweep
scene: fig11_speed.yaml
grid:
  machine.speed_m_per_min: [1000, 1100, 1200, 1300, 1400, 1500, 1600, 1700, 1800, 1900]
plots:
  - kind: versus
    name: fig11_speed
    x: machine.speed_m_per_min
    y: [eps_T_tail_mean, phi1_deg_tail_mean, takeoff_deg_final]
    fit_quadratic: [eps_T_tail_mean]
    fit_x_min: 1600
    caption: "Fig 11 (a, b) and Fig 12 bottom (c): total strain, release angle and take-off angle at t = 0.32 s against machine speed, one run per speed (ε_{T} and φ_{1} are means over the last 32 ms, which spans 50-100 release cycles); the dashed curve in (a) is a least-squares quadratic through the points from 1600 m/min up."
