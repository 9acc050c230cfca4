#include "observe/writers.hpp"

#include <string>

namespace opendraw {

namespace {
AtomicFile open_timeseries(const std::filesystem::path& dir, bool resume) {
    if (resume) return AtomicFile(dir / "timeseries.csv", AtomicFile::Continue{});
    return AtomicFile(dir / "timeseries.csv");
}
}  // namespace

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& dir, bool resume) : file_(open_timeseries(dir, resume)) {
    if (!resume) file_.write(kTimeseriesHeader);
}

void TimeseriesWriter::on_sample(const Snapshot& s) {
    std::string row;
    for (double v : {s.t_s, s.eps_T, s.eps_max, s.phi1_deg, s.takeoff_deg, s.web_length_m})
        row += format_number(v) + ",";
    row += std::to_string(s.nodes) + "," + std::to_string(s.releases) + "," + std::to_string(s.attachments) +
           "," + format_number(s.node0_polar_deg) + "\n";
    file_.write(row);
}

std::string profile_csv(const Snapshot& s) {
    std::string out = "# t_s=" + format_number(s.t_s) +
                      "; one row per bond (i, i+1), i = 0 on roll 1; s_m = arc length from node 0 to the bond "
                      "midpoint; curvature = mean of the two end nodes' 2 cos(gamma/2)/l (0 at the roll nodes)\n";
    out += "s_m,x_m,y_m,strain,strain_rate_per_s,curvature_per_m\n";
    for (int j = 0; j + 1 < s.nodes; ++j) {
        const double sm = 0.5 * (s.arc_m[j] + s.arc_m[j + 1]);
        const double xm = 0.5 * (s.x_m[j] + s.x_m[j + 1]), ym = 0.5 * (s.y_m[j] + s.y_m[j + 1]);
        const double curv = 0.5 * (s.curvature_per_m[j] + s.curvature_per_m[j + 1]);
        out += format_number(sm) + "," + format_number(xm) + "," + format_number(ym) + "," +
               format_number(s.strain[j]) + "," + format_number(s.strain_rate_per_s[j]) + "," +
               format_number(curv) + "\n";
    }
    return out;
}

std::filesystem::path profile_path(const std::filesystem::path& dir, double t_s) {
    return dir / ("profile_" + format_number(t_s) + ".csv");
}

void ProfileWriter::commit() const {
    for (const Snapshot& s : pending_) write_file_atomically(profile_path(dir_, s.t_s), profile_csv(s));
}

}  // namespace opendraw
