// When a movie's frames are taken: at a constant rate (outputs.movie.sim_seconds_per_video_second
// simulated seconds per second of video), or at a rate that bends (outputs.movie.slow_down): a
// time-lapse far from the instants the scene names, slowing smoothly to a slow motion around them.
// The loader (frame count) and the simulation (the instants it lands on) read the same schedule.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace opendraw {

// The instants a movie slows down around: slow_down.at_s, and with slow_down.at_perturbations each
// perturbation's start and end (of its ramp back), sorted.
std::vector<double> slow_down_instants(const Scene& scene);

// Simulated seconds per second of video at simulated time t (instants from slow_down_instants):
// R - (R - S) max_i exp(-((t - t_i) / w)^2), R the base rate, S the slow-down's, w its width.
double movie_rate(const MovieOutput& movie, const std::vector<double>& instants, double t);

// A sweep's movie plot puts every run on one clock: the slow-down (if any) keeps to `instants`
// (the union of the runs' own) instead of each run's perturbations and break (which differ).
void share_movie_clock(Scene& scene, const std::vector<double>& instants);

// The frames' simulated times from outputs.movie.start_s up to time.end_s. At a constant rate,
// start_s + k * rate / fps; with a slow-down, t_{k+1} = t_k + rate(t_k) / fps. Stops after
// max_frames + 1 entries (a caller checking a limit sees that it is exceeded).
std::vector<double> movie_frame_times(const Scene& scene, long max_frames);

}  // namespace opendraw
