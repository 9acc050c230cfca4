#include "sim/verdict.hpp"

#include <algorithm>

#include "sim/status.hpp"

namespace opendraw {

VerdictTracker::VerdictTracker(const Scene& scene, double last_input_change_s)
    : rules_(scene.verdict),
      stop_at_verdict_(scene.ensemble.stop_at_verdict),
      stop_at_break_(scene.time.stop_at_break),
      // A runaway bound decides only after the start-up and the inputs' last change: Fig 16's web
      // passes -60 deg before the draw step that saves it. A steady verdict is sought only over
      // windows after that change (a run is not steady before its perturbation has come and gone).
      runaway_from_s_(std::max(scene.verdict.startup_s, last_input_change_s)),
      settle_from_s_(last_input_change_s + scene.verdict.settle_window_s) {}

bool VerdictTracker::on_sample(double t, double eps_T, double phi1_deg, double web_length_m, double draw, bool broke) {
    t_.push_back(t);
    eps_.push_back(eps_T);
    phi_.push_back(phi1_deg);
    length_.push_back(web_length_m);
    if (runaway_time_s_ < 0 && t >= runaway_from_s_ &&
        (phi1_deg < rules_.runaway_phi1_deg || web_length_m > rules_.runaway_web_length_m))
        runaway_time_s_ = t;
    if (!stop_at_verdict_ || settled_) return settled_;
    // A break ends a member only where breaks end runs (time.stop_at_break): the figure scenes
    // run on past one, to show whether the web recovers.
    if (runaway_time_s_ >= 0 || (broke && stop_at_break_)) return settled_ = true;
    if (t >= settle_from_s_ && t_.size() % 100 == 0) {
        // Steady once the last settle window, all of it after the inputs' last change, is.
        const std::size_t i0 =
            static_cast<std::size_t>(std::lower_bound(t_.begin(), t_.end(), t - rules_.settle_window_s) - t_.begin());
        const std::vector<double> wt(t_.begin() + i0, t_.end()), we(eps_.begin() + i0, eps_.end()),
            wp(phi_.begin() + i0, phi_.end()), wl(length_.begin() + i0, length_.end());
        if (settled_over_window(wt, we, wp, wl, draw, rules_.steady_web_length_max_m)) settled_ = steady_at_stop_ = true;
    }
    return settled_;
}

std::string VerdictTracker::status(double final_draw) const {
    return steady_at_stop_ ? "steady" : classify_run(t_, eps_, phi_, final_draw);
}

std::string VerdictTracker::verdict(const std::string& status) const {
    if (status == "break" || status == "diverged" || status == "interrupted" || status == "checkpointed") return status;
    if (runaway_time_s_ >= 0 || status == "transient") return "runaway";  // past a bound, or still drifting at the end
    if (status == "steady") return "steady";
    return "undecided";
}

}  // namespace opendraw
