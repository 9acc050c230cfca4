# Fig 10: curvature along the web, N = 160 (the paper gives no closed form; compare its figure).
#   opendraw sweep scenes/fig10_curvature.sweep.yaml    -> renders/fig10_curvature/fig10_curvature.{svg,png}
name: fig10_curvature
scene: fig08_steady.yaml
runs:
  - label: "N = 160"
    set: {numerics.nodes: 160, numerics.integrator: seulex}
plots:
  - kind: profile
    name: fig10_curvature
    quantity: curvature
    caption: "Fig 10: curvature κ_{i} = 2 cos(γ_{i}/2)/a of the nodes (mean of each bond's two ends) at t = 0.5 s."
