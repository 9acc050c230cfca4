#include "scene/movie_timing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace opendraw {

std::vector<double> slow_down_instants(const Scene& scene) {
    const SlowDown& sd = scene.outputs.movie.slow_down;
    std::vector<double> out = sd.at_s;
    if (sd.at_perturbations)
        for (const Perturbation& p : scene.perturbations) {
            out.push_back(p.start_s);
            const double end = p.start_s + p.duration_s + (p.shape == RampShape::step ? 0.0 : p.ramp_s);
            if (std::isfinite(end)) out.push_back(end);
        }
    std::sort(out.begin(), out.end());
    return out;
}

void share_movie_clock(Scene& scene, const std::vector<double>& instants) {
    SlowDown& sd = scene.outputs.movie.slow_down;
    if (!sd.active()) return;
    sd.at_s = instants;
    sd.at_perturbations = false;
    sd.at_break = false;
}

double movie_rate(const MovieOutput& movie, const std::vector<double>& instants, double t) {
    const double base = movie.sim_seconds_per_video_second;
    if (!movie.slow_down.active() || instants.empty()) return base;
    const SlowDown& sd = movie.slow_down;
    double near = 0.0;
    for (double ti : instants) {
        const double z = (t - ti) / sd.width_s;
        near = std::max(near, std::exp(-z * z));
    }
    return base - (base - sd.sim_seconds_per_video_second) * near;
}

std::vector<double> movie_frame_times(const Scene& scene, long max_frames) {
    const MovieOutput& m = scene.outputs.movie;
    const double end_s = scene.time.end_s;
    std::vector<double> times;
    if (!m.slow_down.active()) {
        const double interval = m.sim_seconds_per_video_second / m.fps;
        for (long k = 0; static_cast<long>(times.size()) <= max_frames; ++k) {
            const double t = m.start_s + k * interval;
            if (t > end_s) break;
            times.push_back(t);
        }
        return times;
    }
    const std::vector<double> instants = slow_down_instants(scene);
    for (double t = m.start_s; t <= end_s && static_cast<long>(times.size()) <= max_frames;
         t += movie_rate(m, instants, t) / m.fps)
        times.push_back(t);
    return times;
}

}  // namespace opendraw
