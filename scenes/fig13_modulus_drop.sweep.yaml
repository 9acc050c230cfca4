# Fig 13 (eps_T) and Fig 14 (phi1): the modulus drop of 3, 4 and 5 s at 1600 m/min.
#   opendraw sweep scenes/fig13_modulus_drop.sweep.yaml -> renders/fig13_modulus_drop/fig1{3,4}_*.{svg,png}
name: fig13_modulus_drop
scene: fig13_modulus_drop.yaml
runs:
  - label: "3 s drop"
    set: {perturbations.0.duration_s: 3}
  - label: "4 s drop"
    set: {perturbations.0.duration_s: 4}
  - label: "5 s drop"
    set: {perturbations.0.duration_s: 5}
plots:
  - kind: overlay
    name: fig13_eps_T
    y: eps_T
    smooth_s: 0.05
    caption: "Fig 13: total strain ε_{T}(t); E falls by 15 % at t = 5 s for 3, 4 or 5 s."
  - kind: overlay
    name: fig14_phi1
    y: phi1_deg
    caption: "Fig 14: release angle φ_{1}(t) of the runs of Fig 13."
