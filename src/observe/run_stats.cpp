#include "observe/run_stats.hpp"

#include <algorithm>

namespace opendraw {

void RunStatsObserver::on_sample(const Snapshot& s) {
    if (t_.empty()) peaks_.eps_T_max = s.eps_T, peaks_.eps_max_peak = s.eps_max, peaks_.web_length_m_max = s.web_length_m;
    peaks_.eps_T_max = std::max(peaks_.eps_T_max, s.eps_T);
    peaks_.eps_max_peak = std::max(peaks_.eps_max_peak, s.eps_max);
    peaks_.web_length_m_max = std::max(peaks_.web_length_m_max, s.web_length_m);
    t_.push_back(s.t_s);
    eps_T_.push_back(s.eps_T);
    phi1_deg_.push_back(s.phi1_deg);
}

RunStats RunStatsObserver::stats() const {
    RunStats out = peaks_;
    out.samples = static_cast<long>(t_.size());
    if (t_.empty()) return out;
    const double window = std::min(1.0, 0.1 * (t_.back() - t_.front()));
    double eps = 0, phi = 0;
    long n = 0;
    for (std::size_t i = t_.size(); i-- > 0 && t_[i] >= t_.back() - window;) eps += eps_T_[i], phi += phi1_deg_[i], ++n;
    out.eps_T_tail_mean = eps / n;
    out.phi1_deg_tail_mean = phi / n;
    return out;
}

}  // namespace opendraw
