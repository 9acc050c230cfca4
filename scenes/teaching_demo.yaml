# Teaching demo: the 3D section (see-through rolls) in slow motion through two release cycles (a0/v1 = 0.32 ms each at
# N = 40 and 1400 m/min): 0.7 ms of the draw become 10 s of video, with the parts named.
#   opendraw run scenes/teaching_demo.yaml      -> renders/teaching_demo/movie.mp4 (+ snapshot)
# Material: the calibration of every figure scene (docs/figures.md, "Calibration").
name: teaching_demo
calibration: "E* = 25,500 N m/kg"
machine:
  speed_m_per_min: 1400
web:
  youngs_modulus_Pa: 3.0e7
numerics:
  nodes: 40
time:
  end_s: 0.3007
  sample_interval_s: 1.0e-5
outputs:
  movie:
    fps: 30
    sim_seconds_per_video_second: 7.0e-5
    start_s: 0.3
    width: 1280
    height: 720
  snapshots: [0.3]
  snapshot_width: 1280
  snapshot_height: 720
render:
  view: 3d
  labels: true
  inset_plot: false
