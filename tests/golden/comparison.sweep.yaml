# Golden frame: a sweep's comparison movie (plot kind movie), two runs' views stacked on one clock
# beside one plot of eps_T with a cursor; the second run ends at 50 ms and its pane says so. The
# golden is the movie's still at still_at_s (tests/test_render.cpp); the plot's name is the file's.
name: golden_comparison
scene: comparison/scene.yaml
runs:
  - {label: "20 ms drop", set: {perturbations.0.duration_s: 0.02}}
  - {label: "30 ms drop", set: {perturbations.0.duration_s: 0.03, time.end_s: 0.05}}
plots:
  - {kind: movie, name: comparison, y: eps_T, pane_width_px: 480, pane_height_px: 270, plot_size_px: 400, still_at_s: 0.054}
