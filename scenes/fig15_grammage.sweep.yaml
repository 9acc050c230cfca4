# Fig 15: excess grammage held for 6, 7, 8, 9 and 10 s.
#   opendraw sweep scenes/fig15_grammage.sweep.yaml    -> renders/fig15_grammage/fig15_*.{svg,png}
name: fig15_grammage
scene: fig15_grammage.yaml
runs:
  - label: "6 s"
    set: {perturbations.0.duration_s: 6}
  - label: "7 s"
    set: {perturbations.0.duration_s: 7}
  - label: "8 s"
    set: {perturbations.0.duration_s: 8}
  - label: "9 s"
    set: {perturbations.0.duration_s: 9}
  - label: "10 s"
    set: {perturbations.0.duration_s: 10}
plots:
  - kind: overlay
    name: fig15_eps_T
    y: eps_T
    smooth_s: 0.05
    caption: "Fig 15: total strain ε_{T}(t); the grammage rises by 15 % during t = 5-7 s, is held, and is restored over 2 s."
  - kind: overlay
    name: fig15_phi1
    y: phi1_deg
    caption: "Release angle φ_{1}(t) of the runs of Fig 15."
