# Movie: Fig 15's grammage rise held for 5 s (the web recovers) beside the same rise held for 8 s
# (it runs away), on one clock, with one plot of the release angle phi1 below them.
#   opendraw sweep scenes/movie_fig15_compare.sweep.yaml --render
#     -> renders/movie_fig15_compare/fig15_pair.mp4 (and fig15_pair.png, a still at 14 s)
name: movie_fig15_compare
scene: movie_fig15_compare.yaml
runs:
  - label: "held 5 s: recovers"
    set: {perturbations.0.duration_s: 5}
  - label: "held 8 s: runs away"
    set: {perturbations.0.duration_s: 8}
plots:
  - kind: movie
    name: fig15_pair
    y: phi1_deg
    panes: row
    pane_width_px: 640
    pane_height_px: 360
    plot_size_px: 320
    still_at_s: 14
    title: "Fig 15: grammage +15 % from t = 5 s, held 5 s or 8 s, restored over 2 s"
