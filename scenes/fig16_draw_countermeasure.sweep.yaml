# Fig 16: the draw countermeasure.
#   opendraw sweep scenes/fig16_draw_countermeasure.sweep.yaml -> renders/fig16_draw_countermeasure/fig16_*.{svg,png}
name: fig16_draw_countermeasure
scene: fig16_draw_countermeasure.yaml
set:
  # The threshold figure as an ensemble (docs/ensembles.md): 6 members per case with 1 %
  # formation noise of grammage, E and roll-1 adhesion, running on past a break. A member stops
  # at a runaway past phi1 -60 deg (the web length is no bound here: Fig 13's 4 s drop grows
  # past 1 m and returns). No steady verdict ends one early: the plateau near phi1 = -40 deg
  # that the drops pass through holds phi1, eps_T and the web length for more than 4 s and is
  # left either way, so the settle window is 20 s: a steady verdict ends a member no sooner than
  # 20 s after the inputs' last change.
  # rtol 1e-4 keeps the window means of eps_T within 1e-5 (bench (c)).
  ensemble.members: 6
  ensemble.seed: 1
  ensemble.formation.cv: 0.01
  ensemble.stop_at_verdict: true
  verdict.runaway_web_length_m: 100
  verdict.settle_window_s: 20
  numerics.rtol: 1.0e-4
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
