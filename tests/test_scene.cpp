// Unit tests of the scene loader: defaults, conversions, --set overrides and one test per error class.
#include <gtest/gtest.h>
#include <stdlib.h>  // mkdtemp

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "scene/loader.hpp"

namespace opendraw {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

class SceneLoader : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern = (fs::temp_directory_path() / "opendraw_scene_XXXXXX").string();
        ASSERT_NE(mkdtemp(pattern.data()), nullptr);
        dir_ = pattern;
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string write(const std::string& text, const std::string& name = "scene.yaml") {
        path_ = (dir_ / name).string();
        std::ofstream(path_) << text;
        return path_;
    }

    Scene load(const std::string& text, const std::vector<std::string>& sets = {}) {
        return load_scene(write(text), sets);
    }

    // Expects loading `text` to throw a one-line SceneError that starts "<file>:<where>" and contains
    // every fragment; `where` is e.g. "3:machine.draw: ", "--set:machine.draw: " or "machine.draw: ".
    void expect_error(const std::string& text, const std::string& where, const std::vector<std::string>& fragments,
                      const std::vector<std::string>& sets = {}) {
        write(text);
        try {
            load_scene(path_, sets);
            ADD_FAILURE() << "no SceneError for:\n" << text;
        } catch (const SceneError& e) {
            const std::string message = e.what();
            EXPECT_EQ(message.rfind(path_ + ":" + where, 0), 0u) << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
            for (const std::string& fragment : fragments)
                EXPECT_NE(message.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << message;
        }
    }

    fs::path dir_;
    std::string path_;  // the file written last
};

void expect_defaults(const Scene& s) {
    const Scene d;
    EXPECT_EQ(s.experiment, d.experiment);
    EXPECT_EQ(s.geometry.center_distance_m, d.geometry.center_distance_m);
    EXPECT_EQ(s.geometry.roll1_radius_m, d.geometry.roll1_radius_m);
    EXPECT_EQ(s.geometry.roll2_radius_m, d.geometry.roll2_radius_m);
    EXPECT_EQ(s.geometry.machine_angle_rad, d.geometry.machine_angle_rad);
    EXPECT_EQ(s.machine.speed_m_per_s, d.machine.speed_m_per_s);
    EXPECT_EQ(s.machine.draw, d.machine.draw);
    EXPECT_EQ(s.adhesion.roll1_N_per_m, d.adhesion.roll1_N_per_m);
    EXPECT_EQ(s.adhesion.roll2_N_per_m, d.adhesion.roll2_N_per_m);
    EXPECT_EQ(s.web.density_kg_per_m3, d.web.density_kg_per_m3);
    EXPECT_EQ(s.web.thickness_m, d.web.thickness_m);
    EXPECT_EQ(s.web.width_m, d.web.width_m);
    EXPECT_EQ(s.web.youngs_modulus_Pa, d.web.youngs_modulus_Pa);
    EXPECT_EQ(s.web.viscosity_m2_per_s, d.web.viscosity_m2_per_s);
    EXPECT_EQ(s.web.break_strain, d.web.break_strain);
    EXPECT_EQ(s.forces.bending, d.forces.bending);
    EXPECT_EQ(s.forces.viscous_bending, d.forces.viscous_bending);
    EXPECT_EQ(s.forces.gravity, d.forces.gravity);
    EXPECT_EQ(s.forces.air_friction, d.forces.air_friction);
    EXPECT_EQ(s.forces.contact, d.forces.contact);
    EXPECT_EQ(s.forces.gravity_m_per_s2, d.forces.gravity_m_per_s2);
    EXPECT_EQ(s.forces.air_viscosity_Pa_s, d.forces.air_viscosity_Pa_s);
    EXPECT_EQ(s.forces.contact_radius_factor, d.forces.contact_radius_factor);
    const AirGust& g = s.forces.air_gust;
    EXPECT_EQ(g.speed_m_per_s, d.forces.air_gust.speed_m_per_s);
    EXPECT_EQ(g.direction_deg, d.forces.air_gust.direction_deg);
    EXPECT_EQ(g.frequency_Hz, d.forces.air_gust.frequency_Hz);
    EXPECT_EQ(g.drag_coefficient, d.forces.air_gust.drag_coefficient);
    EXPECT_EQ(g.air_density_kg_per_m3, d.forces.air_gust.air_density_kg_per_m3);
    EXPECT_EQ(g.shape, d.forces.air_gust.shape);
    EXPECT_EQ(g.start_s, d.forces.air_gust.start_s);
    EXPECT_EQ(g.duration_s, d.forces.air_gust.duration_s);
    EXPECT_EQ(g.ramp_s, d.forces.air_gust.ramp_s);
    EXPECT_EQ(s.numerics.nodes, d.numerics.nodes);
    EXPECT_EQ(s.numerics.integrator, d.numerics.integrator);
    EXPECT_EQ(s.numerics.macro_step_s, d.numerics.macro_step_s);
    EXPECT_EQ(s.numerics.step_safety, d.numerics.step_safety);
    EXPECT_EQ(s.numerics.extrapolations, d.numerics.extrapolations);
    EXPECT_EQ(s.time.end_s, d.time.end_s);
    EXPECT_EQ(s.time.sample_interval_s, d.time.sample_interval_s);
    EXPECT_EQ(s.time.stop_at_break, d.time.stop_at_break);
    EXPECT_EQ(s.outputs.profile_times_s, d.outputs.profile_times_s);
    EXPECT_EQ(s.buckling.compression, d.buckling.compression);
    EXPECT_EQ(s.buckling.nodes, d.buckling.nodes);
    EXPECT_EQ(s.buckling.length_m, d.buckling.length_m);
    EXPECT_EQ(s.buckling.residual_N, d.buckling.residual_N);
    EXPECT_TRUE(s.perturbations.empty());
}

// ---- defaults and conversions

TEST_F(SceneLoader, EmptyMapGivesDefaultsAndFileStemName) {
    const Scene s = load_scene(write("{}\n", "steady_state.yaml"));
    expect_defaults(s);
    EXPECT_EQ(s.name, "steady_state");
    EXPECT_EQ(s.source_file, path_);
    expect_defaults(load("machine:\n  # speed_m_per_min: 1400\n"));
}

// An empty file, one of comments only, or null is refused (more likely a wrong file than a wish
// for every default, which `{}` says); so is a second document, which would be ignored.
TEST_F(SceneLoader, EmptyFileNullAndSecondDocumentAreRefused) {
    for (const char* text : {"", "# nothing set\n", "null\n", "~\n"})
        expect_error(text, "", {"empty scene (no keys); valid: a map of scene keys, or {} for every default"});
    expect_error("name: a\n---\nname: b\n", "2:(document): ", {"a second YAML document; valid: one document per file"});
}

TEST_F(SceneLoader, ConvertsUnits) {
    const Scene s = load(
        "machine: {speed_m_per_min: 1400}\n"
        "geometry: {machine_angle_deg: 90}\n"
        "adhesion: {roll1_J_per_m2: 12.5, roll2_J_per_m2: .inf}\n"
        "numerics: {integrator: richardson_euler, macro_step_s: auto}\n");
    EXPECT_NEAR(s.machine.speed_m_per_s, 23.333, 1e-3);
    EXPECT_DOUBLE_EQ(s.geometry.machine_angle_rad, std::numbers::pi / 2);
    EXPECT_EQ(s.adhesion.roll1_N_per_m, 12.5);
    EXPECT_EQ(s.adhesion.roll2_N_per_m, kInf);
    EXPECT_EQ(s.numerics.macro_step_s, 0.0);
    EXPECT_EQ(load("numerics: {integrator: richardson_euler, macro_step_s: 2.5e-5}\n").numerics.macro_step_s, 2.5e-5);
}

// Every key lands in its own field (catches a handler wired to the wrong member).
TEST_F(SceneLoader, ReadsEveryKey) {
    const Scene s = load(R"(
name: full-1.b
experiment: buckling
geometry: {center_distance_m: 2.0, roll1_radius_m: 0.5, roll2_radius_m: 0.6, machine_angle_deg: -30}
machine: {speed_m_per_min: 600, draw: 0.05}
adhesion: {roll1_J_per_m2: 5, roll2_J_per_m2: 6}
web: {density_kg_per_m3: 1000, thickness_m: 2e-4, width_m: 5, youngs_modulus_Pa: 4e7,
      viscosity_m2_per_s: 11, break_strain: 0.05}
forces:
  bending: false
  viscous_bending: false
  gravity: false
  air_friction: false
  contact: false
  gravity_m_per_s2: 9.0
  air_viscosity_Pa_s: 2e-5
  contact_radius_factor: 0.95
  air_gust: {speed_m_per_s: 3, direction_deg: 45, frequency_Hz: 2, drag_coefficient: 1.2,
             air_density_kg_per_m3: 1.2, shape: linear, start_s: 0.1, duration_s: 0.2, ramp_s: 0.05}
numerics: {nodes: 81, integrator: richardson_euler, macro_step_s: 1e-5, step_safety: 0.5, extrapolations: 3}
time: {end_s: 2, sample_interval_s: 0.01, stop_at_break: false}
outputs: {profiles_at_s: [1.5, 0, 0.5]}
buckling: {compression: 0.3, nodes: 21, length_m: 0.2, residual_N: 1e-9}
perturbations:
  - {quantity: grammage, shape: exponential, start_s: 0.2, duration_s: .inf, ramp_s: 0.1, factor: 1.1}
)");
    EXPECT_EQ(s.name, "full-1.b");
    EXPECT_EQ(s.experiment, Experiment::buckling);
    EXPECT_EQ(s.geometry.center_distance_m, 2.0);
    EXPECT_EQ(s.geometry.roll1_radius_m, 0.5);
    EXPECT_EQ(s.geometry.roll2_radius_m, 0.6);
    EXPECT_DOUBLE_EQ(s.geometry.machine_angle_rad, -std::numbers::pi / 6);
    EXPECT_DOUBLE_EQ(s.machine.speed_m_per_s, 10.0);
    EXPECT_EQ(s.machine.draw, 0.05);
    EXPECT_EQ(s.adhesion.roll1_N_per_m, 5.0);
    EXPECT_EQ(s.adhesion.roll2_N_per_m, 6.0);
    EXPECT_EQ(s.web.density_kg_per_m3, 1000.0);
    EXPECT_EQ(s.web.thickness_m, 2e-4);
    EXPECT_EQ(s.web.width_m, 5.0);
    EXPECT_EQ(s.web.youngs_modulus_Pa, 4e7);
    EXPECT_EQ(s.web.viscosity_m2_per_s, 11.0);
    EXPECT_EQ(s.web.break_strain, 0.05);
    EXPECT_FALSE(s.forces.bending || s.forces.viscous_bending || s.forces.gravity || s.forces.air_friction ||
                 s.forces.contact);
    EXPECT_EQ(s.forces.gravity_m_per_s2, 9.0);
    EXPECT_EQ(s.forces.air_viscosity_Pa_s, 2e-5);
    EXPECT_EQ(s.forces.contact_radius_factor, 0.95);
    const AirGust& g = s.forces.air_gust;
    EXPECT_EQ(g.speed_m_per_s, 3.0);
    EXPECT_EQ(g.direction_deg, 45.0);  // kept in degrees, as the struct says
    EXPECT_EQ(g.frequency_Hz, 2.0);
    EXPECT_EQ(g.drag_coefficient, 1.2);
    EXPECT_EQ(g.air_density_kg_per_m3, 1.2);
    EXPECT_EQ(g.shape, RampShape::linear);
    EXPECT_EQ(g.start_s, 0.1);
    EXPECT_EQ(g.duration_s, 0.2);
    EXPECT_EQ(g.ramp_s, 0.05);
    EXPECT_EQ(s.numerics.nodes, 81);
    EXPECT_EQ(s.numerics.integrator, IntegratorKind::richardson_euler);
    EXPECT_EQ(s.numerics.macro_step_s, 1e-5);
    EXPECT_EQ(s.numerics.step_safety, 0.5);
    EXPECT_EQ(s.numerics.extrapolations, 3);
    EXPECT_EQ(s.time.end_s, 2.0);
    EXPECT_EQ(s.time.sample_interval_s, 0.01);
    EXPECT_FALSE(s.time.stop_at_break);
    EXPECT_EQ(s.outputs.profile_times_s, (std::vector<double>{0.0, 0.5, 1.5}));  // sorted
    EXPECT_EQ(s.buckling.compression, 0.3);
    EXPECT_EQ(s.buckling.nodes, 21);
    EXPECT_EQ(s.buckling.length_m, 0.2);
    EXPECT_EQ(s.buckling.residual_N, 1e-9);
    ASSERT_EQ(s.perturbations.size(), 1u);
    const Perturbation& p = s.perturbations[0];
    EXPECT_EQ(p.quantity, PerturbedQuantity::grammage);
    EXPECT_EQ(p.shape, RampShape::exponential);
    EXPECT_EQ(p.start_s, 0.2);
    EXPECT_EQ(p.duration_s, kInf);
    EXPECT_EQ(p.ramp_s, 0.1);
    EXPECT_EQ(p.factor, 1.1);
}

TEST_F(SceneLoader, PerturbationValuesBecomeFactorsOfTheFinalNominal) {
    const std::string text =
        "perturbations:\n"
        "  - {quantity: machine_speed, duration_s: 1, value: 1500}\n"
        "  - {quantity: draw, duration_s: 1, value: 0.05}\n"
        "machine: {speed_m_per_min: 1200, draw: 0.025}\n";  // after the perturbations on purpose
    const Scene s = load(text);
    EXPECT_DOUBLE_EQ(s.perturbations[0].factor, 1.25);
    EXPECT_DOUBLE_EQ(s.perturbations[1].factor, 2.0);
    const Scene overridden = load(text, {"machine.speed_m_per_min=1000", "machine.draw=0.1"});
    EXPECT_DOUBLE_EQ(overridden.perturbations[0].factor, 1.5);
    EXPECT_DOUBLE_EQ(overridden.perturbations[1].factor, 0.5);
}

// ---- --set overrides

TEST_F(SceneLoader, OverridesReplaceFileValues) {
    const Scene s = load("machine: {speed_m_per_min: 1400}\nnumerics: {nodes: 40}\n",
                         {"machine.speed_m_per_min=1600", "numerics.nodes=160", "forces.gravity=false"});
    EXPECT_DOUBLE_EQ(s.machine.speed_m_per_s, 1600.0 / 60.0);
    EXPECT_EQ(s.numerics.nodes, 160);
    EXPECT_FALSE(s.forces.gravity);
    EXPECT_EQ(s.machine.draw, Scene{}.machine.draw);  // the rest of the section is untouched
}

TEST_F(SceneLoader, OverridesCreateAbsentSections) {
    const Scene s = load("{}\n", {"buckling.compression=0.3", "forces.air_gust.shape=linear", "forces.air_gust.ramp_s=0.1",
                              "outputs.profiles_at_s=[0.5, 0.25]"});
    EXPECT_EQ(s.buckling.compression, 0.3);
    EXPECT_EQ(s.forces.air_gust.shape, RampShape::linear);
    EXPECT_EQ(s.outputs.profile_times_s, (std::vector<double>{0.25, 0.5}));
    EXPECT_EQ(load("machine:\n", {"machine.draw=0.1"}).machine.draw, 0.1);  // present but empty section
}

TEST_F(SceneLoader, OverridesIndexIntoPerturbations) {
    const Scene s = load(
        "perturbations:\n"
        "  - {quantity: youngs_modulus, duration_s: 1, factor: 0.5}\n"
        "  - {quantity: viscosity, duration_s: 2, factor: 1.5}\n",
        {"perturbations.1.factor=0.8", "perturbations.0.shape=linear", "perturbations.0.ramp_s=0.1"});
    EXPECT_EQ(s.perturbations[0].factor, 0.5);
    EXPECT_EQ(s.perturbations[0].shape, RampShape::linear);
    EXPECT_EQ(s.perturbations[1].factor, 0.8);
}

// ---- errors

TEST_F(SceneLoader, MissingFile) {
    const std::string path = (dir_ / "absent.yaml").string();
    try {
        load_scene(path);
        ADD_FAILURE() << "no SceneError";
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": cannot read scene file: No such file or directory");
    }
    EXPECT_THROW(load_scene(dir_.string()), SceneError);  // a directory
}

TEST_F(SceneLoader, YamlSyntaxErrorGivesLineAndColumn) {
    expect_error("machine:\n  draw: [0.03\ntime: {end_s: 1}\n", "3:5: YAML syntax error: ",
                 {"end of sequence flow not found"});
    expect_error("a: 1\n---\nb: 2\n", "2:(document): ", {"one document"});
}

TEST_F(SceneLoader, UnknownKeySuggestsClosestSibling) {
    write("time: {end_s: 1}\nmachine: {sped_m_per_min: 1}\n");
    try {
        load_scene(path_);
        ADD_FAILURE() << "no SceneError";
    } catch (const SceneError& e) {
        // The near miss first, then every valid key of that level (the line's promised "; valid:").
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(path_ + ":2:machine.sped_m_per_min: unknown key; did you mean 'speed_m_per_min'; valid: ", 0),
                  0u)
            << message;
        EXPECT_NE(message.find("speed_m_per_min, "), std::string::npos) << message;
    }
    expect_error("forces:\n  air_gust:\n    sped_m_per_s: 1\n", "3:forces.air_gust.sped_m_per_s: ",
                 {"did you mean 'speed_m_per_s'; valid: "});
    expect_error("geometri: {}\n", "1:geometri: ", {"did you mean 'geometry'; valid: "});
}

TEST_F(SceneLoader, UnknownKeyFarFromAllListsValidKeys) {
    expect_error("machine:\n  colour: red\n", "2:machine.colour: ", {"unknown key; valid: speed_m_per_min, draw"});
    expect_error("machine: {draw: 0.1, draw: 0.2}\n", "1:machine.draw: ", {"duplicate key"});
}

TEST_F(SceneLoader, UnknownEnumValueSuggestsClosest) {
    expect_error("forces:\n  air_gust: {shape: exponentail}\n", "2:forces.air_gust.shape: ",
                 {"unknown value 'exponentail'; did you mean 'exponential'; valid: "});
    expect_error("experiment: tensile\n", "1:experiment: ", {"valid: open_draw | buckling"});
    expect_error("perturbations:\n  - {quantity: grammar, duration_s: 1, factor: 2}\n", "2:perturbations.0.quantity: ",
                 {"did you mean 'grammage'; valid: "});
}

TEST_F(SceneLoader, WrongTypeNamesTheExpectedType) {
    write("\nmachine:\n  speed_m_per_min: abc\n");
    try {
        load_scene(path_);
        ADD_FAILURE() << "no SceneError";
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()), path_ + ":3:machine.speed_m_per_min: must be a finite number > 0 (got 'abc'); "
                                                 "valid: > 0 m/min");
    }
    expect_error("machine: {speed_m_per_min: '1400'}\n", "1:machine.speed_m_per_min: ", {"quoted string '1400'"});
    expect_error("web: {width_m: [1, 2]}\n", "1:web.width_m: ", {"got a sequence", "valid: > 0 m"});
    expect_error("numerics: {nodes: 40.5}\n", "1:numerics.nodes: ",
                 {"must be an integer", "(got '40.5')", "valid: integers in [3, 100000]"});
    expect_error("forces: {gravity: yes}\n", "1:forces.gravity: ", {"must be a boolean", "valid: true | false"});
    expect_error("machine: 5\n", "1:machine: ", {"must be a map", "valid: keys speed_m_per_min, draw"});
    expect_error("- 1\n", "1:(document): ", {"must be a map"});
    expect_error("outputs: {profiles_at_s: 0.5}\n", "1:outputs.profiles_at_s: ", {"must be a sequence of times"});
    expect_error("numerics: {integrator: richardson_euler, macro_step_s: automatic}\n", "1:numerics.macro_step_s: ",
                 {"valid: auto or > 0 s"});
    // One integrator's keys given to another would be ignored: an error, naming the default.
    expect_error("numerics:\n  macro_step_s: 1.0e-6\n", "2:numerics.macro_step_s: ",
                 {"applies to numerics.integrator: richardson_euler only", "is seulex (the default)"});
    expect_error("numerics: {integrator: seulex, extrapolations: 3}\n", "1:numerics.extrapolations: ",
                 {"richardson_euler only", "integrator is seulex;"});
    expect_error("numerics: {integrator: richardson_euler, rtol: 1.0e-8}\n", "1:numerics.rtol: ",
                 {"adaptive integrators (gbs, seulex, rkc, dop853, rodas) only"});
    expect_error("numerics: {integrator: rkc, stages: 6}\n", "1:numerics.stages: ", {"gbs and seulex only", "is rkc;"});
    expect_error("time:\n  end_s:\n", "2:time.end_s: ", {"got an empty value"});
}

// Issue 24, deliverable 6: a key that only repeats its default does not block a switch of
// integrator, and an explicit non-default value of another integrator's key is still an error.
TEST_F(SceneLoader, AKeyThatRepeatsItsDefaultDoesNotBlockASwitchOfIntegrator) {
    const std::string paper = "numerics: {integrator: richardson_euler, macro_step_s: auto, extrapolations: 2, step_safety: 0.8}\n";
    const std::pair<const char*, IntegratorKind> kinds[] = {{"seulex", IntegratorKind::seulex},
                                                            {"gbs", IntegratorKind::gbs},
                                                            {"rodas", IntegratorKind::rodas},
                                                            {"dop853", IntegratorKind::dop853},
                                                            {"rkc", IntegratorKind::rkc}};
    for (const auto& [to, kind] : kinds)
        EXPECT_EQ(load(paper, {std::string("numerics.integrator=") + to}).numerics.integrator, kind) << to;
    EXPECT_EQ(load("numerics: {integrator: seulex, rtol: 1.0e-6}\n", {"numerics.integrator=richardson_euler"})
                  .numerics.integrator,
              IntegratorKind::richardson_euler);
    expect_error("numerics: {integrator: richardson_euler, extrapolations: 3}\n", "1:numerics.extrapolations: ",
                 {"richardson_euler only", "integrator is gbs;"}, {"numerics.integrator=gbs"});
}

TEST_F(SceneLoader, NonPositiveMaterialAndLengthValues) {
    const std::vector<std::pair<std::string, std::string>> keys = {
        {"web", "density_kg_per_m3"},   {"web", "thickness_m"},        {"web", "width_m"},
        {"web", "youngs_modulus_Pa"},   {"web", "viscosity_m2_per_s"}, {"buckling", "length_m"},
        {"geometry", "roll1_radius_m"}, {"time", "end_s"}};
    for (const auto& [section, key] : keys) {
        for (const char* bad : {"0", "-1e-3"}) {
            SCOPED_TRACE(section + "." + key + " = " + bad);
            expect_error(section + ":\n  " + key + ": " + bad + "\n", "2:" + section + "." + key + ": ",
                         {"must be a finite number > 0", std::string("(got '") + bad + "')", "valid: > 0"});
        }
    }
}

TEST_F(SceneLoader, IntegerRanges) {
    expect_error("numerics:\n  nodes: 2\n", "2:numerics.nodes: ", {"valid: integers in [3, 100000]"});
    expect_error("numerics: {extrapolations: 11}\n", "1:numerics.extrapolations: ", {"valid: integers in [0, 10]"});
    expect_error("buckling: {nodes: 40}\n", "1:buckling.nodes: ", {"must be an odd integer", "(got '40')"});
}

TEST_F(SceneLoader, OtherRanges) {
    expect_error("machine:\n  draw: -1\n", "2:machine.draw: ", {"(got '-1')", "valid: > -1"});
    expect_error("forces: {contact_radius_factor: 1.5}\n", "1:forces.contact_radius_factor: ", {"valid: (0, 1]"});
    expect_error("buckling: {compression: 1}\n", "1:buckling.compression: ", {"valid: (0, 1)"});
    expect_error("name: my/run\n", "1:name: ", {"'my/run'", "valid: 1-100 characters of [A-Za-z0-9_.-]"});
    expect_error("name: ..\n", "1:name: ", {"not '.' or '..'"});
}

TEST_F(SceneLoader, CentreDistanceMustExceedRadii) {
    expect_error("geometry:\n  center_distance_m: 1.3\n  roll1_radius_m: 0.65\n", "2:geometry.center_distance_m: ",
                 {"L must exceed r1 + r2 = 1.325 m", "valid: > 1.325 m"});
    // L from the defaults: no line to point at.
    expect_error("geometry: {roll1_radius_m: 1}\n", "geometry.center_distance_m (default): ",
                 {"L must exceed r1 + r2 = 1.675 m", "(got 1.38 m)"});
}

TEST_F(SceneLoader, NonFiniteNumbers) {
    expect_error("time:\n  end_s: .nan\n", "2:time.end_s: ", {"must be a finite number > 0 (got '.nan')"});
    expect_error("time:\n  end_s: .inf\n", "2:time.end_s: ", {"(got '.inf')", "valid: > 0 s"});
    expect_error("time: {end_s: 1e999}\n", "1:time.end_s: ", {"(got '1e999')"});
    expect_error("adhesion: {roll1_J_per_m2: -.inf}\n", "1:adhesion.roll1_J_per_m2: ",
                 {"must be a number > 0 or .inf", "valid: > 0 J/m^2 or .inf"});
}

TEST_F(SceneLoader, SampleIntervalAndProfilesWithinEndTime) {
    expect_error("time:\n  end_s: 0.5\n  sample_interval_s: 1\n", "3:time.sample_interval_s: ",
                 {"must not exceed time.end_s = 0.5 s", "valid: (0, 0.5] s"});
    expect_error("outputs:\n  profiles_at_s:\n    - 0.5\n    - 2\n", "4:outputs.profiles_at_s.1: ",
                 {"valid: [0, 1] s"});
    expect_error("outputs: {profiles_at_s: [-0.5]}\n", "1:outputs.profiles_at_s.0: ", {"valid: >= 0 s"});
}

TEST_F(SceneLoader, PerturbationRules) {
    expect_error("perturbations:\n  - {quantity: draw, duration_s: 1}\n", "2:perturbations.0: ",
                 {"needs a factor or a value"});
    expect_error("perturbations:\n  - {quantity: draw, duration_s: 1, factor: 2, value: 0.1}\n", "2:perturbations.0: ",
                 {"has both factor and value"});
    expect_error("perturbations:\n  - {quantity: grammage, duration_s: 1, value: 2}\n", "2:perturbations.0.value: ",
                 {"only for draw and machine_speed"});
    expect_error("perturbations:\n  - {quantity: draw, factor: 2}\n", "2:perturbations.0.duration_s: ",
                 {"missing", "valid: > 0 s or .inf"});
    expect_error("perturbations:\n  - {duration_s: 1, factor: 2}\n", "2:perturbations.0.quantity: ", {"missing"});
    expect_error("perturbations:\n  - {quantity: draw, shape: linear, duration_s: 1, factor: 2}\n",
                 "2:perturbations.0.ramp_s: ", {"must be > 0 for shape linear"});
    expect_error("machine: {draw: 0}\nperturbations:\n  - {quantity: draw, duration_s: 1, value: 0.05}\n",
                 "3:perturbations.0.value: ", {"nominal machine.draw = 0"});
    expect_error("perturbations:\n  - {quantity: draw, duration_s: 1, value: -1}\n", "2:perturbations.0.value: ",
                 {"valid: > -1"});
    expect_error("machine: {draw: -0.5}\nperturbations:\n  - {quantity: draw, duration_s: 1, factor: 3}\n",
                 "3:perturbations.0.factor: ", {"valid: (0, 2)"});
    expect_error("forces: {air_gust: {shape: linear}}\n", "forces.air_gust.ramp_s (default): ", {"valid: > 0 s"});
}

TEST_F(SceneLoader, OverriddenValuesAreCheckedAndLocatedAsSet) {
    expect_error("machine: {speed_m_per_min: 1400}\n", "--set:machine.speed_m_per_min: ", {"valid: > 0 m/min"},
                 {"machine.speed_m_per_min=-5"});
    expect_error("{}\n", "--set:geometry.center_distance_m: ", {"L must exceed"}, {"geometry.center_distance_m=1"});
}

TEST_F(SceneLoader, UnknownSetPath) {
    expect_error("machine: {draw: 0.03}\n", "--set:machine.sped_m_per_min: ", {"did you mean 'speed_m_per_min'; valid: "},
                 {"machine.sped_m_per_min=1600"});
    expect_error("{}\n", "--set:machin: ", {"did you mean 'machine'; valid: "}, {"machin.draw=0.1"});
    expect_error("perturbations:\n  - {quantity: draw, duration_s: 1, factor: 2}\n", "--set:perturbations.1: ",
                 {"valid: indices 0..0"}, {"perturbations.1.factor=0.8"});
    expect_error("{}\n", "--set:perturbations.0: ", {"no such entry"}, {"perturbations.0.factor=0.8"});
    expect_error("{}\n", "--set:machine.draw.x: ", {"machine.draw is a single value"},
                 {"machine.draw=0.1", "machine.draw.x=1"});
}

TEST_F(SceneLoader, SetWithoutEquals) {
    expect_error("{}\n", "--set:machine.speed_m_per_min: ", {"expected KEY=VALUE", "machine.speed_m_per_min=1600"},
                 {"machine.speed_m_per_min"});
    expect_error("{}\n", "--set:machine..draw: ", {"empty key segment"}, {"machine..draw=1"});
}

// outputs.movie.captions: read in order, each with its window and text; bad entries name their key.
TEST_F(SceneLoader, MovieCaptionsAreReadAndCheckedPerEntry) {
    const Scene s = load(
        "outputs:\n  movie:\n    enabled: false\n    captions:\n"
        "      - {from_s: 0.5, to_s: 2, text: Node 0 lets go}\n      - {from_s: 0, to_s: 0.1, text: start}\n");
    ASSERT_EQ(s.outputs.movie.captions.size(), 2u);
    EXPECT_DOUBLE_EQ(s.outputs.movie.captions[0].from_s, 0.5);
    EXPECT_DOUBLE_EQ(s.outputs.movie.captions[0].to_s, 2.0);
    EXPECT_EQ(s.outputs.movie.captions[0].text, "Node 0 lets go");
    EXPECT_EQ(s.outputs.movie.captions[1].text, "start");
    const std::string head = "outputs:\n  movie:\n    captions:\n";
    expect_error(head + "      - {from_s: 2, to_s: 1, text: a}\n", "4:outputs.movie.captions.0.to_s: ",
                 {"must be later than from_s = 2 s", "valid: > 2 s"});
    expect_error(head + "      - {from_s: 0, to_s: 1}\n", "4:outputs.movie.captions.0.text: ", {"missing"});
    expect_error(head + "      - {from_s: -1, to_s: 1, text: a}\n", "4:outputs.movie.captions.0.from_s: ", {">= 0 s"});
    expect_error(head + "      - {from_s: 0, to_s: 1, text: [a]}\n", "4:outputs.movie.captions.0.text: ", {"must be text"});
    expect_error(head + "      - {from_s: 0, to_s: 1, text: \"a\\nb\"}\n", "4:outputs.movie.captions.0.text: ",
                 {"line break", "valid: one line of 1-200 characters"});
    expect_error(head + "      - {from_s: 0, to_s: 1, text: " + std::string(201, 'x') + "}\n",
                 "4:outputs.movie.captions.0.text: ", {"is 201 characters"});
    expect_error(head + "      - {from_s: 0, to_s: 1, txt: a}\n", "4:outputs.movie.captions.0.txt: ",
                 {"did you mean 'text'"});
    expect_error(head + "    - 3\n", "4:outputs.movie.captions.0: ", {"must be a map"});
}

// A caption that no frame or snapshot can show, and slow-down windows the scene lists that overlap,
// are bad input; the teaching arrows belong to the side view.
TEST_F(SceneLoader, CaptionsOutsideTheRunOverlappingSlowDownsAndArrowsIn3dAreRefused) {
    const std::string head = "time: {end_s: 0.02}\noutputs:\n  movie:\n    fps: 10\n    sim_seconds_per_video_second: 0.01\n";
    expect_error(head + "    captions: [{from_s: 0.5, to_s: 0.6, text: late}]\n", "6:outputs.movie.captions.0: ",
                 {"shows in no frame and no snapshot", "valid: an interval that holds a frame, inside [0, 0.02] s"});
    // Between two frames (t = 0, 1, 2 ms ...): no frame shows it either.
    expect_error(head + "    captions: [{from_s: 0.0102, to_s: 0.0108, text: between}]\n", "6:outputs.movie.captions.0: ",
                 {"shows in no frame and no snapshot"});
    // A snapshot inside the window is enough.
    EXPECT_EQ(load("time: {end_s: 0.02}\noutputs:\n  snapshots: [0.0105]\n  movie:\n    fps: 10\n"
                   "    sim_seconds_per_video_second: 0.01\n    captions: [{from_s: 0.0102, to_s: 0.0108, text: x}]\n")
                  .outputs.movie.captions.size(),
              1u);
    expect_error(head + "    slow_down: {at_s: [0.01, 0.011], sim_seconds_per_video_second: 0.001, width_s: 0.003}\n",
                 "6:outputs.movie.slow_down.at_s: ",
                 {"windows around 0.01 s and 0.011 s overlap", "valid: instants at least 2 width_s apart, or a smaller width_s"});
    EXPECT_TRUE(load(head + "    slow_down: {at_s: [0.004, 0.011], sim_seconds_per_video_second: 0.001, width_s: 0.003}\n")
                    .outputs.movie.slow_down.active());
    expect_error("render:\n  view: 3d\n  force_arrows: true\n", "3:render.force_arrows: ",
                 {"applies to render.view: side only"});
    expect_error("render:\n  view: 3d\n  velocity_arrows: true\n", "3:render.velocity_arrows: ",
                 {"applies to render.view: side only"});
}

TEST_F(SceneLoader, ZoomInsetIsForTheSideViewOnly) {
    EXPECT_DOUBLE_EQ(load("render: {zoom_inset_m: 0.03}\n").render.zoom_inset_m, 0.03);
    expect_error("render: {zoom_inset_m: -0.01}\n", "1:render.zoom_inset_m: ", {">= 0 m"});
    expect_error("render:\n  view: 3d\n  zoom_inset_m: 0.03\n", "3:render.zoom_inset_m: ",
                 {"applies to render.view: side only", "valid: 0, or render.view: side"});
}

TEST_F(SceneLoader, MovieLayoutNamesTimeseriesColumnsAndLeavesTheViewRoom) {
    const Scene s = load("outputs:\n  movie:\n    layout: {panels: [eps_T, web_length_m], panel_width_px: 400}\n");
    ASSERT_EQ(s.outputs.movie.layout.panels.size(), 2u);
    EXPECT_EQ(s.outputs.movie.layout.panels[1], PanelQuantity::web_length_m);
    EXPECT_EQ(s.outputs.movie.layout.panel_width_px, 400);
    expect_error("outputs:\n  movie:\n    layout: {panels: [eps_T, strain]}\n", "3:outputs.movie.layout.panels.1: ",
                 {"valid: eps_T | eps_max | phi1_deg | takeoff_deg | web_length_m | nodes"});
    expect_error("outputs:\n  movie:\n    layout: {panels: [eps_T, eps_T, eps_T, eps_T, eps_T]}\n",
                 "3:outputs.movie.layout.panels: ", {"5 panels; valid: at most 4"});
    expect_error("outputs:\n  movie:\n    width: 640\n    layout: {panels: [eps_T], panel_width_px: 500}\n",
                 "4:outputs.movie.layout.panel_width_px: ",
                 {"leaves the view 140 of the movie's 640 pixels", "valid: at most 480"});
    expect_error("outputs:\n  movie:\n    layout: {panel: [eps_T]}\n", "3:outputs.movie.layout.panel: ",
                 {"did you mean 'panels'"});
}

TEST_F(SceneLoader, SlowDownIsSlowerThanTheMovieAndSomewhere) {
    const std::string head = "outputs:\n  movie:\n    sim_seconds_per_video_second: 0.5\n    slow_down: ";
    const Scene s = load(head + "{at_s: [0.2], sim_seconds_per_video_second: 0.01}\n");
    EXPECT_TRUE(s.outputs.movie.slow_down.active());
    EXPECT_DOUBLE_EQ(s.outputs.movie.slow_down.width_s, 0.5);
    expect_error(head + "{at_s: [0.2], sim_seconds_per_video_second: 0.5}\n",
                 "4:outputs.movie.slow_down.sim_seconds_per_video_second: ", {"must be slower than the movie's rate", "valid: (0, 0.5) s"});
    EXPECT_FALSE(load(head + "{at_s: [0.2]}\n").outputs.movie.slow_down.active());  // no slow rate: none
    expect_error(head + "{sim_seconds_per_video_second: 0.01}\n", "4:outputs.movie.slow_down: ", {"slows down nowhere"});
    expect_error(head + "{at_s: [-1], sim_seconds_per_video_second: 0.01}\n", "4:outputs.movie.slow_down.at_s.0: ", {">= 0 s"});
    expect_error(head + "{at_s: [0.2], sim_seconds_per_video_second: 0.01, width_s: 0}\n",
                 "4:outputs.movie.slow_down.width_s: ", {"> 0 s"});
}

}  // namespace
}  // namespace opendraw
