# Fig 8-10 of the paper: the steady open draw at 1400 m/min with a 3% draw and nu = 30 m^2/s.
# Everything not given here takes the paper's Sec 3 values (docs/scene-keys.md).
name: steady_state
machine:
  speed_m_per_min: 1400
  draw: 0.03
web:
  viscosity_m2_per_s: 30
numerics:
  nodes: 40
time:
  end_s: 1.0
  sample_interval_s: 1.0e-4
outputs:
  profiles_at_s: [0.5, 1.0]
  movie:
    fps: 30
    sim_seconds_per_video_second: 0.005   # 1 ms of the draw per 6 frames: ~3 release cycles per second of video
    start_s: 0.9
    width: 1280
    height: 720
  snapshots: [1.0]
render:
  view: side
  colormap: viridis
