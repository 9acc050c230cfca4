# Lesson 3: why speed destabilises. The same web at 1400 and 1800 m/min side by side on one clock,
# with the release angle phi1 of both below: at 1400 m/min the release point settles, at 1800 it
# drifts down roll 1 and the free web grows (20 s of video).
#   opendraw sweep scenes/lesson_speed.sweep.yaml --render -> renders/lesson_speed/lesson_speed.mp4
name: lesson_speed
scene: lesson_speed.yaml
runs:
  - label: "1400 m/min"
    set: {machine.speed_m_per_min: 1400}
  - label: "1800 m/min"
    set: {machine.speed_m_per_min: 1800}
plots:
  - kind: movie
    name: lesson_speed
    y: phi1_deg
    panes: row
    pane_width_px: 640
    pane_height_px: 360
    plot_size_px: 300
    still_at_s: 3.0
    title: "Release angle φ_{1}: the same web at two speeds"
