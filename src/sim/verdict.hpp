// P22's verdict of a run as its samples arrive (docs/ensembles.md): the runaway bounds, counted
// after the start-up and the inputs' last change, and with ensemble.stop_at_verdict whether the
// run may stop because its verdict is settled. It keeps the sampled history the status needs.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace opendraw {

class VerdictTracker {
public:
    VerdictTracker(const Scene& scene, double last_input_change_s);
    // One sample at t; `broke` whether the break test has fired. True once the run may stop.
    bool on_sample(double t, double eps_T, double phi1_deg, double web_length_m, double draw, bool broke);
    double runaway_time_s() const { return runaway_time_s_; }
    bool steady_at_stop() const { return steady_at_stop_; }
    // The status of the finished run from its samples (classify_run), "steady" if it stopped so.
    std::string status(double final_draw) const;
    // The verdict of a run that ended with this status.
    std::string verdict(const std::string& status) const;
    template <class Ar>
    void fields(Ar& ar) {
        ar(runaway_time_s_), ar(settled_), ar(steady_at_stop_), ar(t_), ar(eps_), ar(phi_), ar(length_);
    }

private:
    const VerdictRules& rules_;
    bool stop_at_verdict_, stop_at_break_;
    double runaway_from_s_, settle_from_s_;
    double runaway_time_s_ = -1;
    bool settled_ = false, steady_at_stop_ = false;
    std::vector<double> t_, eps_, phi_, length_;
};

}  // namespace opendraw
