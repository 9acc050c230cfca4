// Physics fuzz (label "fuzz", in the default suite): random parameter sets inside the documented
// valid ranges, under every integrator, in short runs watched for progress. What must hold for
// each: the run ends (no hang: a watchdog stops a case that has not finished in its wall budget),
// no sampled value is NaN or infinite, and a `diverged` run names its cause. A set the loader
// refuses must say why with file:line:key and a valid range. The cases are drawn from a fixed
// seed, so a failure reproduces; every one found is kept in kRegressions below.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cli_helpers.hpp"
#include "scene/loader.hpp"
#include "sim/observer.hpp"
#include "sim/simulation.hpp"

using namespace opendraw;
using namespace opendraw::testing;
namespace fs = std::filesystem;

namespace {

constexpr int kCasesPerShard = 25;
constexpr int kShards = 12;
// Cases take 0.01-2 s in a Release build; a case past this is a hang. Sanitizer builds run
// the same cases about ten times slower.
#ifdef OPENDRAW_SANITIZED
constexpr double kWallBudgetS = 200.0;
#else
constexpr double kWallBudgetS = 20.0;
#endif

// Every value must be finite (a NaN or an inf in a CSV is a defect).
struct FiniteCheck final : Observer {
    long samples = 0, bad = 0;
    double first_bad_t = -1;
    void on_sample(const Snapshot& s) override {
        ++samples;
        const double v[] = {s.eps_T, s.eps_max, s.phi1_deg, s.takeoff_deg, s.web_length_m, s.node0_polar_deg};
        for (double x : v)
            if (!std::isfinite(x)) {
                if (bad++ == 0) first_bad_t = s.t_s;
                return;
            }
    }
};

// A scene drawn at random inside the documented ranges (docs/scene-keys.md), kept to what a
// short run can cover: up to 80 nodes and 25 ms.
std::string random_scene(std::mt19937_64& rng, int index) {
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    auto log_uniform = [&](double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); };
    auto pick = [&](std::initializer_list<const char*> options) {
        std::vector<const char*> v(options);
        return std::string(v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)]);
    };
    auto number = [](double v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", v);
        return std::string(text);
    };
    auto flag = [&] { return uniform(0, 1) < 0.5 ? "true" : "false"; };
    char buf[4096];
    const char* integrators[] = {"seulex", "rodas", "gbs", "dop853", "rkc", "richardson_euler"};
    std::string perturbation;
    if (uniform(0, 1) < 0.5) {
        const std::string q = pick({"youngs_modulus", "grammage", "viscosity", "adhesion_roll1", "draw", "machine_speed"});
        const double factor = q == "draw" ? uniform(0.5, 2.0) : q == "machine_speed" ? uniform(0.9, 1.1) : uniform(0.7, 1.3);
        std::snprintf(buf, sizeof buf,
                      "perturbations:\n  - {quantity: %s, shape: %s, start_s: %.6g, duration_s: %.6g, ramp_s: %.6g, factor: %.6g}\n",
                      q.c_str(), pick({"step", "linear", "exponential"}).c_str(), uniform(0, 0.01), uniform(0.001, 0.02),
                      uniform(0.0005, 0.005), factor);
        perturbation = buf;
    }
    const bool roll2_finite = uniform(0, 1) < 0.25;
    const std::string integrator = integrators[std::uniform_int_distribution<int>(0, 5)(rng)];
    // rtol is the adaptive integrators' key; the paper's scheme refuses it.
    const std::string rtol =
        integrator == "richardson_euler" ? "" : ", rtol: " + number(log_uniform(1e-8, 1e-3));
    std::snprintf(
        buf, sizeof buf,
        "name: fuzz_%d\n"
        "machine: {speed_m_per_min: %.6g, draw: %.6g}\n"
        "web: {youngs_modulus_Pa: %.6g, viscosity_m2_per_s: %.6g, density_kg_per_m3: %.6g, thickness_m: %.6g}\n"
        "adhesion: {roll1_J_per_m2: %s, roll2_J_per_m2: %s}\n"
        "boundary: {take_up: %s}\n"
        "forces: {bending: %s, viscous_bending: %s, gravity: %s, air_friction: %s, contact: %s}\n"
        "numerics: {nodes: %d, integrator: %s%s}\n"
        "time: {end_s: %.6g, sample_interval_s: 1.0e-4, stop_at_break: %s}\n"
        "%s",
        index, uniform(300, 2500), uniform(0, 0.08), log_uniform(3e6, 3e8), log_uniform(0.3, 100), uniform(600, 1500),
        log_uniform(5e-5, 3e-4), uniform(0, 1) < 0.15 ? ".inf" : number(log_uniform(2, 40)).c_str(),
        roll2_finite ? number(log_uniform(2, 100)).c_str() : ".inf", pick({"any_node", "last_node"}).c_str(),
        flag(), flag(), flag(), flag(), flag(), std::uniform_int_distribution<int>(10, 80)(rng),
        integrator.c_str(), rtol.c_str(), uniform(0.005, 0.025),
        flag(), perturbation.c_str());
    return buf;
}

// Causes a diverged run may name (simulation.cpp): each is a diagnosis, not a shrug.
bool names_a_cause(const std::string& message) {
    for (const char* cause : {"numerical divergence at t = ", "release cascade at t = ", "attach cascade at t = ",
                              "numerical failure at t = "})
        if (message.rfind(cause, 0) == 0) return message.size() > std::string(cause).size() + 5;
    return false;
}

struct Outcome {
    bool refused = false, hung = false;
    std::string status, message;
    long bad_samples = 0;
    double wall_s = 0, t_end_s = 0;
};

Outcome run_case(const fs::path& dir, const std::string& yaml, int index) {
    Outcome out;
    const fs::path file = dir / ("fuzz_" + std::to_string(index) + ".yaml");
    write_text(file, yaml);
    Scene scene;
    try {
        scene = load_scene(file.string());
    } catch (const SceneError& e) {
        out.refused = true;
        out.message = e.what();
        return out;
    }
    volatile std::sig_atomic_t cancel = 0;
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
    std::thread watchdog([&] {
        std::unique_lock lock(m);
        if (!cv.wait_for(lock, std::chrono::duration<double>(kWallBudgetS), [&] { return done; })) cancel = 1;
    });
    FiniteCheck finite;
    RunOptions opts;
    opts.images = false;
    opts.cancel = &cancel;
    const auto t0 = std::chrono::steady_clock::now();
    const RunResult r = simulate(scene, {&finite}, opts);
    {
        const std::lock_guard lock(m);
        done = true;
    }
    cv.notify_one();
    watchdog.join();
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.hung = r.status == "interrupted";
    out.status = r.status;
    out.message = r.message;
    out.bad_samples = finite.bad;
    out.t_end_s = r.t_end_s;
    return out;
}

void expect_sound(const Outcome& o, const std::string& yaml) {
    if (o.refused) {
        // Refused as input: the loader's promise (file:line:key and a valid range).
        EXPECT_NE(o.message.find(".yaml:"), std::string::npos) << o.message;
        EXPECT_NE(o.message.find("valid"), std::string::npos) << o.message << "\n" << yaml;
        return;
    }
    EXPECT_FALSE(o.hung) << "no end within " << kWallBudgetS << " s (reached t = " << o.t_end_s << " s):\n" << yaml;
    EXPECT_EQ(o.bad_samples, 0) << "non-finite samples:\n" << yaml;
    if (o.status == "diverged") EXPECT_TRUE(names_a_cause(o.message)) << "'" << o.message << "'\n" << yaml;
}

class PhysicsFuzz : public ::testing::TestWithParam<int> {};

// Found by this fuzz and fixed; each stays a case (issue 29: an infinite roll-1 adhesion under the
// adaptive integrators, a roll-2 adhesion below what the roll can hold).
const char* const kRegressions[] = {
    "name: r1\ntime: {end_s: 0.005}\nadhesion: {roll1_J_per_m2: .inf}\nnumerics: {integrator: seulex}\n",
    "name: r2\ntime: {end_s: 0.005}\nadhesion: {roll1_J_per_m2: .inf}\nnumerics: {integrator: rkc}\n",
    "name: r3\ntime: {end_s: 0.005}\nadhesion: {roll2_J_per_m2: 0.9}\n",
};

}  // namespace

TEST_P(PhysicsFuzz, RandomValidSetsEndSoundly) {
    const int shard = GetParam();
    const fs::path dir = scratch_dir("physics_fuzz");
    std::mt19937_64 rng(20261221u + static_cast<unsigned>(shard));
    int refused = 0, diverged = 0;
    double slowest = 0;
    for (int k = 0; k < kCasesPerShard; ++k) {
        const int index = shard * kCasesPerShard + k;
        const std::string yaml = random_scene(rng, index);
        const Outcome o = run_case(dir, yaml, index);
        expect_sound(o, yaml);
        refused += o.refused;
        diverged += o.status == "diverged";
        if (std::getenv("OPENDRAW_FUZZ_VERBOSE") && (o.status == "diverged" || o.refused))
            std::printf("case %d %s: %s\n%s", index, o.refused ? "refused" : "diverged", o.message.c_str(), yaml.c_str());
        slowest = std::max(slowest, o.wall_s);
    }
    std::printf("shard %d: %d cases, %d refused as input, %d diverged (each with its cause), slowest %.2f s\n", shard,
                kCasesPerShard, refused, diverged, slowest);
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Shards, PhysicsFuzz, ::testing::Range(0, kShards));

TEST(PhysicsFuzz, FoundCasesStaySound) {
    const fs::path dir = scratch_dir("physics_fuzz_regressions");
    int index = 0;
    for (const char* yaml : kRegressions) expect_sound(run_case(dir, yaml, index++), yaml);
    fs::remove_all(dir);
}
