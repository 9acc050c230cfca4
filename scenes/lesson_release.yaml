# Lesson 1: what holds the web on roll 1, and what lets it go. The steady draw at 1400 m/min in
# slow motion (one simulated 0.2 ms per second of video, about 18 release cycles in 30 s): at node 0,
# the web's pull off the roll (orange) against the adhesion limit W_a'W (blue), both arrows to one
# scale, and a gauge that fills to the release; a zoom inset on the release point.
#   opendraw run scenes/lesson_release.yaml -> renders/lesson_release/movie.mp4
name: lesson_release
machine:
  speed_m_per_min: 1400
  draw: 0.03
web:
  viscosity_m2_per_s: 30  # as steady_state.yaml
numerics:
  nodes: 40
time:
  end_s: 0.506
  sample_interval_s: 1.0e-4
render:
  force_arrows: true
  zoom_inset_m: 0.03
  inset_plot: false
outputs:
  snapshots: [0.50035]
  movie:
    start_s: 0.5
    sim_seconds_per_video_second: 0.0002
    captions:
      - {from_s: 0.5, to_s: 0.5012, text: "Node 0 rides on roll 1. Two forces meet there across the roll's surface: the web pulling it off (orange) and the adhesion holding it (blue), drawn to one scale."}
      - {from_s: 0.5012, to_s: 0.5024, text: "The pull is the free web's tension and bending on node 0, plus its centrifugal force m v1²/r1. It grows as the node rides on towards the free span."}
      - {from_s: 0.5024, to_s: 0.5036, text: "When the pull outgrows the adhesion limit Wa'W (the gauge at 100 %), the node lets go: that is the release point, at the angle φ1."}
      - {from_s: 0.5036, to_s: 0.5048, text: "The next node on the roll becomes node 0. Its pull starts low and grows again: at 1400 m/min the web lets go about every 0.33 ms."}
      - {from_s: 0.5048, to_s: 0.506, text: "Less adhesion, or more pull (speed, tension), moves the release point: the subject of the next lessons."}
