// Whole-run statistics of the sampled quantities, for the sweep table: peaks and the mean over
// the run's tail (its last second, or its last tenth if the run is shorter than 10 s).
#pragma once

#include <vector>

#include "sim/observer.hpp"

namespace opendraw {

struct RunStats {
    long samples = 0;
    double eps_T_max = 0, eps_max_peak = 0, web_length_m_max = 0;
    double eps_T_tail_mean = 0, phi1_deg_tail_mean = 0;
    template <class Ar>
    void fields(Ar& ar) {
        ar(samples), ar(eps_T_max), ar(eps_max_peak), ar(web_length_m_max), ar(eps_T_tail_mean), ar(phi1_deg_tail_mean);
    }
};

class RunStatsObserver final : public Observer {
public:
    void on_sample(const Snapshot& s) override;
    // Computed from the samples so far; the tail is measured back from the last sample.
    RunStats stats() const;
    void save(ArchiveWriter& ar) const override { ar(t_), ar(eps_T_), ar(phi1_deg_), ar(peaks_); }
    void restore(ArchiveReader& ar) override { ar(t_), ar(eps_T_), ar(phi1_deg_), ar(peaks_); }

private:
    std::vector<double> t_, eps_T_, phi1_deg_;
    RunStats peaks_;
};

}  // namespace opendraw
