# The scene of the golden comparison movie (../comparison.sweep.yaml): a 15 % modulus drop from
# t = 20 ms, on a movie clock of one frame per 6 ms.
name: golden_comparison_scene
web: {viscosity_m2_per_s: 30}
perturbations:
  - {quantity: youngs_modulus, shape: step, start_s: 0.02, duration_s: 0.02, factor: 0.85}
time: {end_s: 0.06, sample_interval_s: 1.0e-3}
outputs:
  movie: {fps: 10, sim_seconds_per_video_second: 0.06}
