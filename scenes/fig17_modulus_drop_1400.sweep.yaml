# Fig 17: the modulus drop of Fig 13 (5 s, from t = 5 s) at 1400 m/min.
#   opendraw sweep scenes/fig17_modulus_drop_1400.sweep.yaml -> renders/fig17_modulus_drop_1400/fig17_*.{svg,png}
name: fig17_modulus_drop_1400
scene: fig13_modulus_drop.yaml
set:
  machine.speed_m_per_min: 1400
  time.end_s: 25
runs:
  - label: "1400 m/min, 5 s drop"
    set: {perturbations.0.duration_s: 5}
plots:
  - kind: overlay
    name: fig17_eps_T
    y: eps_T
    smooth_s: 0.05
    caption: "Fig 17: total strain ε_{T}(t) at 1400 m/min; E falls by 15 % during t = 5-10 s."
  - kind: overlay
    name: fig17_phi1
    y: phi1_deg
    caption: "Release angle φ_{1}(t) of the run of Fig 17."
