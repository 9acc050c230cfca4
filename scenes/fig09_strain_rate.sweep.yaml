# Fig 9: strain rate along the web, N = 160, against the continuum law P18.
#   opendraw sweep scenes/fig09_strain_rate.sweep.yaml  -> renders/fig09_strain_rate/fig09_strain_rate.{svg,png}
name: fig09_strain_rate
scene: fig08_steady.yaml
runs:
  - label: "N = 160"
    set: {numerics.nodes: 160, numerics.integrator: seulex}
plots:
  - kind: profile
    name: fig09_strain_rate
    quantity: strain_rate
    caption: "Fig 9: material strain rate of each bond at t = 0.5 s against k (v_{2} - v_{1}) e^{-kx}/(1 - e^{-kL_{w}})."
