# Golden frame: the 3D section of the sheet between the see-through rolls.
name: golden_perspective
web: {viscosity_m2_per_s: 30}
time: {end_s: 0.06, sample_interval_s: 1.0e-3}
outputs: {snapshots: [0.06], snapshot_width: 640, snapshot_height: 360}
render: {view: 3d}
