# Fig 16: the draw countermeasure.
#   opendraw sweep scenes/fig16_draw_countermeasure.sweep.yaml -> renders/fig16_draw_countermeasure/fig16_*.{svg,png}
name: fig16_draw_countermeasure
scene: fig16_draw_countermeasure.yaml
runs:
  - label: "draw 3.5 % at 15 s, 3.25 % at 25 s, 3 % at 30 s"
    set: {}
plots:
  - kind: overlay
    name: fig16_eps_T
    y: eps_T
    smooth_s: 0.05
    caption: "Fig 16: total strain ε_{T}(t) after the 5 s modulus drop of Fig 13, with the draw raised to 3.5 % at t = 15 s, 3.25 % at 25 s and 3 % again at 30 s."
  - kind: overlay
    name: fig16_phi1
    y: phi1_deg
    caption: "Release angle φ_{1}(t) of the run of Fig 16."
