#include "observe/summary.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "model/formation_noise.hpp"
#include "observe/atomic_file.hpp"
#include "scene/enum_names.hpp"

namespace opendraw {

namespace {

// A flat JSON object; values are pre-rendered JSON text.
class JsonObject {
public:
    void text(const std::string& key, const std::string& value) { fields_.emplace_back(key, quote(value)); }
    void number(const std::string& key, double value) { fields_.emplace_back(key, format_number(value)); }
    void integer(const std::string& key, long value) { fields_.emplace_back(key, std::to_string(value)); }
    void boolean(const std::string& key, bool value) { fields_.emplace_back(key, value ? "true" : "false"); }
    void null(const std::string& key) { fields_.emplace_back(key, "null"); }
    std::string str() const {
        std::string out = "{\n";
        for (std::size_t i = 0; i < fields_.size(); ++i)
            out += "  " + quote(fields_[i].first) + ": " + fields_[i].second + (i + 1 < fields_.size() ? ",\n" : "\n");
        return out + "}\n";
    }

private:
    static std::string quote(const std::string& s) {
        std::string out = "\"";
        for (char c : s) {
            if (c == '"' || c == '\\') out += '\\', out += c;
            else if (static_cast<unsigned char>(c) < 0x20) out += ' ';
            else out += c;
        }
        return out + "\"";
    }
    std::vector<std::pair<std::string, std::string>> fields_;
};

}  // namespace

std::string integrator_name(IntegratorKind kind) { return std::string(name_of(kIntegratorNames, kind)); }

std::string open_draw_summary_json(const Scene& scene, const RunResult& r) {
    const Snapshot& f = r.final_state;
    JsonObject j;
    j.text("scene", scene.name);
    j.text("experiment", "open_draw");
    j.text("status", r.status);
    j.text("verdict", r.verdict);
    j.number("t_end_s", r.t_end_s);
    j.number("eps_T_final", f.eps_T);
    j.number("eps_max", f.eps_max);
    j.number("phi1_deg_final", f.phi1_deg);
    j.number("takeoff_deg_final", f.takeoff_deg);
    j.number("web_length_m_final", f.web_length_m);
    j.integer("nodes_final", f.nodes);
    j.integer("releases", f.releases);
    j.integer("attachments", f.attachments);
    if (r.break_time_s >= 0) j.number("break_time_s", r.break_time_s);
    else j.null("break_time_s");
    j.number("break_strain", scene.web.break_strain);
    if (r.runaway_time_s >= 0) j.number("runaway_time_s", r.runaway_time_s);
    else j.null("runaway_time_s");
    if (r.stopped_at_verdict) j.boolean("stopped_at_verdict", true);
    if (scene.verdict.startup_s > 0) j.number("break_test_from_s", scene.verdict.startup_s);
    j.text("take_up", std::string(name_of(kTakeUpNames, scene.boundary.take_up)));
    const Ensemble& e = scene.ensemble;
    if (e.members > 1 || e.member >= 0 || e.formation.active() || e.initial_jitter > 0) {
        j.integer("member", std::max(0, e.member));
        j.text("member_seed", std::to_string(member_seed(e.seed, std::max(0, e.member))));
        if (e.initial_jitter > 0) j.text("initial_jitter", format_number(e.initial_jitter) + " (sensitivity probe, P21: not physical)");
        if (e.formation.active()) {
            j.number("formation_cv", e.formation.cv);
            j.number("formation_correlation_length_m", e.formation.correlation_length_m);
            j.integer("formation_clipped", r.formation_clipped);
        }
    }
    j.text("integrator", integrator_name(scene.numerics.integrator));
    if (scene.numerics.integrator == IntegratorKind::richardson_euler) {
        j.integer("extrapolations", scene.numerics.extrapolations);
        j.number("macro_step_s", r.macro_step_s);
    } else {
        j.number("rtol", scene.numerics.rtol);
        if (scene.numerics.has_stages()) j.integer("stages", scene.numerics.effective_stages());
        j.integer("jacobian_evaluations", r.jacobian_evaluations);
        j.integer("rejected_steps", r.rejected_steps);
    }
    j.integer("steps", r.steps);
    j.integer("rhs_evaluations", r.rhs_evaluations);
    j.number("wall_s", r.wall_s);
    if (!r.message.empty()) j.text("message", r.message);
    return j.str();
}

std::string buckling_summary_json(const Scene& scene, const BucklingResult& r, double wall_s) {
    JsonObject j;
    j.text("scene", scene.name);
    j.text("experiment", "buckling");
    j.text("status", r.converged ? "completed" : "diverged");
    j.number("Fx_N", r.Fx_N);
    j.number("yR_m2", r.yR_m2);
    j.number("yR_actual_arm_m2", r.yR_actual_arm_m2);
    j.number("centre_offset_m", r.centre_offset_m);
    j.number("residual_N", r.residual_N);
    j.number("compression", scene.buckling.compression);
    j.integer("nodes", scene.buckling.nodes);
    j.number("length_m", scene.buckling.length_m);
    j.text("integrator", "newton_static");
    j.integer("steps", r.newton_iterations);
    j.integer("rhs_evaluations", r.force_evaluations);
    j.number("wall_s", wall_s);
    return j.str();
}

}  // namespace opendraw
