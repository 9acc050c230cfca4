# Movie: Fig 13's three modulus drops (3, 4 and 5 s at 1600 m/min) side by side on one clock,
# stacked, beside one plot of eps_T for all three (about 26 s of video).
#   opendraw sweep scenes/movie_fig13_compare.sweep.yaml --render
#     -> renders/movie_fig13_compare/fig13_drops.mp4 (and fig13_drops.png, a still at 12 s)
name: movie_fig13_compare
scene: movie_fig13_compare.yaml
runs:
  - label: "3 s drop"
    set: {perturbations.0.duration_s: 3}
  - label: "4 s drop"
    set: {perturbations.0.duration_s: 4}
  - label: "5 s drop"
    set: {perturbations.0.duration_s: 5}
plots:
  - kind: movie
    name: fig13_drops
    y: eps_T
    smooth_s: 0.05
    panes: column
    pane_width_px: 640
    pane_height_px: 360
    plot_size_px: 640
    still_at_s: 10.5
    title: "Fig 13: E falls by 15 % at t = 5 s for 3, 4 or 5 s"
