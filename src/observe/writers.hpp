// Observers that write the run's files (docs/outputs.md): timeseries.csv and profile_<t>.csv.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "observe/atomic_file.hpp"
#include "sim/observer.hpp"

namespace opendraw {

inline constexpr const char* kTimeseriesHeader =
    "t_s,eps_T,eps_max,phi1_deg,takeoff_deg,web_length_m,nodes,releases,attachments,node0_polar_deg\n";

class TimeseriesWriter final : public Observer {
public:
    // resume: continue the .partial of a checkpointed run (restore() cuts it back).
    explicit TimeseriesWriter(const std::filesystem::path& dir, bool resume = false);
    void on_sample(const Snapshot& s) override;
    void save(ArchiveWriter& ar) const override { ar(const_cast<AtomicFile&>(file_).written()); }
    void restore(ArchiveReader& ar) override {
        long bytes = 0;
        ar(bytes);
        file_.resume_at(bytes);
    }
    void commit() { file_.commit(); }

private:
    AtomicFile file_;
};

// One row per bond (header comment says so): arc position of the bond midpoint, midpoint
// coordinates, strain, strain rate and the mean curvature of its two end nodes.
std::string profile_csv(const Snapshot& s);
std::filesystem::path profile_path(const std::filesystem::path& dir, double t_s);

class ProfileWriter final : public Observer {
public:
    explicit ProfileWriter(std::filesystem::path dir) : dir_(std::move(dir)) {}
    void on_profile_time(const Snapshot& s) override { pending_.push_back(s); }
    void save(ArchiveWriter& ar) const override { ar(pending_); }
    void restore(ArchiveReader& ar) override { ar(pending_); }
    // Profiles are written with the other files once the run has ended well.
    void commit() const;

private:
    std::filesystem::path dir_;
    std::vector<Snapshot> pending_;
};

}  // namespace opendraw
