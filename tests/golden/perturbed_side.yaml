# Golden frame: a faster machine pulls the release point down the roll (Fig 11), side view with
# node dots; the break check is off so the picture shows whatever strain the ramp produces.
name: golden_perturbed_side
web: {viscosity_m2_per_s: 30}
machine: {speed_m_per_min: 1400}
perturbations:
  - {quantity: machine_speed, shape: linear, start_s: 0.01, ramp_s: 0.03, duration_s: 1.0, value: 1800}
time: {end_s: 0.06, sample_interval_s: 1.0e-3, stop_at_break: false}
outputs: {snapshots: [0.06], snapshot_width: 640, snapshot_height: 360}
render: {node_dots: true}
