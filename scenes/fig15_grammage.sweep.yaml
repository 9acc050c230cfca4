# Fig 15: excess grammage held for 5 (below the paper's range: it brackets the threshold), 6, 7,
# 8, 9 and 10 s.
#   opendraw sweep scenes/fig15_grammage.sweep.yaml    -> renders/fig15_grammage/fig15_*.{svg,png}
name: fig15_grammage
scene: fig15_grammage.yaml
set:
  # The threshold figure as an ensemble (docs/ensembles.md): 5 members per case with 1 %
  # formation noise of grammage, E and roll-1 adhesion. A member stops at its verdict: at a break
  # (its largest strain past 4 %: a break is a break, whatever the web would do next), or at a
  # runaway once, after the inputs' last change, phi1 is below -60 deg or the free web is
  # longer than 1.5 m (5x the steady web; recovering members stay under 1.05 m, failing ones
  # pass 1.5 m within 3 s of the change: docs/ensembles.md). A steady verdict
  # needs a settled 5 s window after the inputs' last change with a free web shorter than 0.5 m:
  # the steady webs are 0.23-0.3 m, the slow plateau near phi1 = -40 deg that the drops pass
  # through (and leave either way) holds its means for seconds with a web of 0.7-1.1 m.
  # rtol 1e-4 keeps the window means of eps_T within 1e-5 (bench (c)).
  ensemble.members: 5
  ensemble.seed: 1
  ensemble.formation.cv: 0.01
  ensemble.stop_at_verdict: true
  time.stop_at_break: true
  verdict.runaway_web_length_m: 1.5
  verdict.settle_window_s: 5
  verdict.steady_web_length_max_m: 0.5
  numerics.rtol: 1.0e-4
runs:
  - label: "5 s"
    set: {perturbations.0.duration_s: 5}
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
