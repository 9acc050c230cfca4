# Lesson 2: why the draw stretches the web. Roll 2 runs faster than roll 1 by the draw, so each
# piece of the free web speeds up from v1 to v2 as it crosses the gap: arrows of the speed above
# roll 1's (to one scale) and the strain colours. At t = 0.25 s the draw falls from 3 % to 1.5 %:
# the arrows shorten and the web relaxes (eps_T from 3 % to 2 % within 40 ms, then creeping on).
# 30 s of video, 5 ms of the draw per second, beside a live plot of eps_T.
#   opendraw run scenes/lesson_draw.yaml -> renders/lesson_draw/movie.mp4
name: lesson_draw
machine:
  speed_m_per_min: 1400
  draw: 0.03
web:
  viscosity_m2_per_s: 30  # as steady_state.yaml
numerics:
  nodes: 40
perturbations:
  - {quantity: draw, shape: linear, start_s: 0.25, duration_s: .inf, ramp_s: 0.02, factor: 0.5}
time:
  end_s: 0.35
  sample_interval_s: 1.0e-4
render:
  velocity_arrows: true
  zoom_inset_m: 0.03
  inset_plot: false
outputs:
  snapshots: [0.24]
  movie:
    start_s: 0.2
    sim_seconds_per_video_second: 0.005
    layout: {panels: [eps_T], panel_width_px: 400}
    captions:
      - {from_s: 0.2, to_s: 0.225, text: "Roll 2 runs 3 % faster than roll 1 (the draw). The arrows show how much faster than roll 1's surface each piece of the free web moves."}
      - {from_s: 0.225, to_s: 0.25, text: "Each piece speeds up from v1 to v2 as it crosses: its front end moves faster than its back, so it stretches, here by about 3 % (the colours)."}
      - {from_s: 0.25, to_s: 0.28, text: "t = 0.25 s: the draw falls to 1.5 % over 20 ms. Roll 2 now pulls less: the arrows shorten."}
      - {from_s: 0.28, to_s: 0.35, text: "The web relaxes: εT falls from 3 % to 2 % within 40 ms, then creeps on towards the new draw, while the release point moves down roll 1."}
