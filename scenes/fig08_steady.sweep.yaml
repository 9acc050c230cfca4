# Fig 8: strain along the web for N = 40 and N = 160 against the continuum law P18.
#   opendraw sweep scenes/fig08_steady.sweep.yaml      -> renders/fig08_steady/fig08_strain.{svg,png}
# N = 160 uses the linearly implicit extrapolation integrator (docs/integrators.md): the same
# steady state as richardson_euler (tests/long_steady_state.cpp) in a sixth of the time.
name: fig08_steady
scene: fig08_steady.yaml
runs:
  - label: "N = 40"
    set: {numerics.nodes: 40}
  - label: "N = 160"
    set: {numerics.nodes: 160, numerics.integrator: seulex}
plots:
  - kind: profile
    name: fig08_strain
    quantity: strain
    caption: "Fig 8: strain of each bond along the free web at t = 0.5 s (a snapshot, not a time average), against the continuum law P18 on the same free length."
