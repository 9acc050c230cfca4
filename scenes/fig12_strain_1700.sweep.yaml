# Fig 12 (top) and Fig 11 (bottom): eps_T(t) and phi1(t) at 1700 m/min.
#   opendraw sweep scenes/fig12_strain_1700.sweep.yaml  -> renders/fig12_strain_1700/fig12_*.{svg,png}
name: fig12_strain_1700
scene: fig11_speed.yaml
set:
  time.end_s: 10
  time.sample_interval_s: 1.0e-3
runs:
  - label: "1700 m/min"
    set: {machine.speed_m_per_min: 1700}
plots:
  - kind: overlay
    name: fig12_eps_T
    y: eps_T
    smooth_s: 0.05
    caption: "Fig 12 top: total strain ε_{T}(t) at 1700 m/min."
  - kind: overlay
    name: fig11_phi1
    y: phi1_deg
    caption: "Fig 11 bottom: release angle φ_{1}(t) at 1700 m/min."
