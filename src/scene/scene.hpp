// The validated, immutable description of one run, in SI units. Only scene/loader.cpp builds it
// from YAML; everything downstream reads these typed values.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "render/view_kind.hpp"

namespace opendraw {

enum class Experiment { open_draw, buckling };
enum class IntegratorKind { richardson_euler, seulex, gbs, rkc, dop853, rodas };

// Time envelope of a perturbation (Sec 3.3, Fig 13/15): 0 before start_s, ramps in over ramp_s,
// stays at 1 until start_s + duration_s, ramps out over ramp_s, 0 afterwards.
enum class RampShape { step, linear, exponential };

// Which quantity a perturbation scales. Material quantities (E, grammage, nu, roll-1 adhesion)
// apply to material entering at roll 1 while active (P6); roll quantities act at once.
enum class PerturbedQuantity { youngs_modulus, grammage, viscosity, adhesion_roll1, draw, machine_speed };

struct Perturbation {
    PerturbedQuantity quantity = PerturbedQuantity::youngs_modulus;
    RampShape shape = RampShape::step;
    double start_s = 0.0;
    double duration_s = 0.0;  // from start_s to the beginning of the ramp-out
    double ramp_s = 0.0;      // ramp-in and ramp-out time (ignored for step)
    double factor = 1.0;      // value at full strength relative to nominal
};

// Air gust of Eq. (16) / P12, switched on by a positive speed.
struct AirGust {
    double speed_m_per_s = 0.0;
    double direction_deg = 90.0;  // direction of the air flow, counter-clockwise from +x
    double frequency_Hz = 0.0;    // pressure oscillation cos(2 pi f t); 0 = steady
    double drag_coefficient = 1.17;
    double air_density_kg_per_m3 = 1.293;
    RampShape shape = RampShape::step;
    double start_s = 0.0;
    double duration_s = std::numeric_limits<double>::infinity();
    double ramp_s = 0.0;
};

struct Geometry {
    double center_distance_m = 1.38;  // L
    double roll1_radius_m = 0.675;    // r1
    double roll2_radius_m = 0.675;    // r2
    double machine_angle_rad = 0.0;   // theta (YAML in degrees)
};

struct Machine {
    double speed_m_per_s = 1400.0 / 60.0;  // v2 (YAML in m/min)
    double draw = 0.03;                    // (v2 - v1)/v1
};

struct Adhesion {
    double roll1_N_per_m = 7.8;  // W_a' of roll 1 (J/m^2 = N/m)
    double roll2_N_per_m = std::numeric_limits<double>::infinity();
};

// P15's two readings of the paper's take-up rule (Sec 2.7).
enum class TakeUp {
    any_node,   // the first free node within r2 of roll 2's centre attaches; every node downstream is dropped
    last_node,  // only the last free node attaches; others that reach roll 2 feel P13's contact and stay free
};

struct BoundaryRules {
    TakeUp take_up = TakeUp::any_node;
};

struct WebMaterial {
    double density_kg_per_m3 = 1176.0;
    double thickness_m = 100e-6;
    double width_m = 8.6;
    double youngs_modulus_Pa = 3.5e7;
    double viscosity_m2_per_s = 10.0;
    double break_strain = 0.04;
};

struct Forces {
    bool bending = true;
    bool viscous_bending = true;
    bool gravity = true;
    bool air_friction = true;
    bool contact = true;
    double gravity_m_per_s2 = 9.81;
    double air_viscosity_Pa_s = 18.7e-6;
    double contact_radius_factor = 0.99;  // P13
    AirGust air_gust;
};

struct Numerics {
    int nodes = 40;
    // seulex: the fastest method that meets issue 4's accuracy on (b) at N = 40 and N = 160, and
    // the fastest on (c) (docs/integrators.md).
    IntegratorKind integrator = IntegratorKind::seulex;
    double macro_step_s = 0.0;  // 0 = chosen from the stability bound (auto)
    double step_safety = 0.8;   // fraction of the stability bound used by auto
    int extrapolations = 2;
    double rtol = 1e-6;  // the adaptive integrators: relative tolerance against a0 (positions), v2 (velocities)
    // Tableau lines k_max of gbs (order up to 2 k_max) and seulex (order up to k_max); 0: the
    // integrator's own default (effective_stages()).
    int stages = 0;
    int effective_stages() const { return stages > 0 ? stages : integrator == IntegratorKind::seulex ? 10 : 4; }
    // Only the extrapolation methods have tableau lines: rkc picks its stage count from the
    // spectral radius at every step, dop853 and rodas have fixed tableaus.
    bool has_stages() const { return integrator == IntegratorKind::gbs || integrator == IntegratorKind::seulex; }
};

struct TimeControl {
    double end_s = 1.0;
    double sample_interval_s = 1e-3;
    bool stop_at_break = true;
};

enum class MovieFormat { mp4, png, both };

// outputs.movie.slow_down: the frame rate in simulated time bends from the movie's rate (a
// time-lapse) to this one around the instants named, over about width_s either side.
struct SlowDown {
    std::vector<double> at_s;                 // instants to slow down around
    bool at_perturbations = false;            // also each perturbation's start and end
    bool at_break = false;                    // also the first break (found by a first pass without pictures)
    double sim_seconds_per_video_second = 0;  // the rate at the instants; 0: no slow-down
    double width_s = 0.5;
    bool active() const { return sim_seconds_per_video_second > 0 && (!at_s.empty() || at_perturbations || at_break); }
};

// A timeseries column a movie's plot panel can show (outputs.movie.layout.panels).
enum class PanelQuantity { eps_T, eps_max, phi1_deg, takeoff_deg, web_length_m, nodes };

// outputs.movie.layout: the draw view beside a column of plot panels, stacked with equal heights.
struct MovieLayout {
    std::vector<PanelQuantity> panels;  // empty: the draw view alone
    int panel_width_px = 480;           // the plot column's width; the view gets the rest
};

// outputs.movie: frames at fixed simulated-time spacing sim_seconds_per_video_second / fps.
// Text shown over the frames whose simulated time t has from_s <= t < to_s.
struct Caption {
    double from_s = 0.0, to_s = 0.0;
    std::string text;
};

struct MovieOutput {
    bool enabled = false;
    MovieFormat format = MovieFormat::mp4;  // movie.mp4, frames/frame_00000.png ..., or both
    int fps = 30;
    double sim_seconds_per_video_second = 0.01;  // < 1 is slow motion
    double start_s = 0.0;                        // simulated time of the first frame
    int width = 1280, height = 720;
    std::string preset = "veryfast";  // x264 preset
    int crf = 20;
    std::vector<Caption> captions;  // also drawn on snapshots at those times
    MovieLayout layout;
    SlowDown slow_down;
};

struct Outputs {
    std::vector<double> profile_times_s;
    std::vector<double> snapshot_times_s;  // PNG pictures for reports
    int snapshot_width = 1920, snapshot_height = 1080;
    MovieOutput movie;
    double checkpoint_every_s = 300.0;  // wall time between a run's checkpoints; 0: only on signals
    bool any_image() const { return movie.enabled || !snapshot_times_s.empty(); }
};


// How pictures look (renderer settings that belong to the scene).
struct RenderOptions {
    ViewKind view = ViewKind::side;
    std::string colormap = "viridis";
    double strain_min = 0.0;
    double strain_max = -1.0;  // < 0: the break strain
    double thickness_exaggeration = 40.0;
    bool node_dots = false;
    bool inset_plot = true;
    bool release_marker = true;
    bool labels = false;  // name the parts in the picture (teaching)
    bool has_zoom_box = false;
    double zoom_box_m[4] = {0, 0, 0, 0};  // x0, y0, x1, y1
    int msaa_samples = 4;
    double zoom_inset_m = 0.0;  // side view: picture-in-picture width around the release point; 0: none
    bool force_arrows = false;     // side view: node 0's normal force against its adhesion limit, and a gauge
    bool velocity_arrows = false;  // side view: the free nodes' speed above roll 1's surface speed
};

// Formation noise of the entering web (P20): each chosen quantity q(s) = q0 (1 + cv z(s)), z an
// Ornstein-Uhlenbeck process in the material coordinate s with unit variance and correlation
// exp(-|ds| / correlation_length_m), 1 + cv z clipped to [0.5, 1.5].
struct FormationNoise {
    double cv = 0.0;                     // 0: no noise (the noiseless run, bit for bit)
    double correlation_length_m = 0.05;  // machine direction
    bool grammage = true, youngs_modulus = true, roll1_adhesion = true;
    bool active() const { return cv > 0.0 && (grammage || youngs_modulus || roll1_adhesion); }
};

// An ensemble (P20, P21): `members` runs that differ only by seeded perturbations.
struct Ensemble {
    int members = 1;
    long long seed = 0;
    double initial_jitter = 0.0;  // P21: relative size of a sub-physical perturbation of the initial positions
    FormationNoise formation;
    int member = -1;  // one member run alone (0 .. members - 1), as an ensemble run runs each; -1: the whole ensemble
    bool stop_at_verdict = false;  // a member stops once its verdict (P22) is settled
    bool is_ensemble() const { return members > 1 && member < 0; }
};

// How a run's verdict (P22) is reached: steady, runaway or break.
struct VerdictRules {
    // The break and runaway tests ignore the start-up from the straight web of P3 (not a state
    // any machine passes through): eps_max above the break strain, or a web past the runaway
    // bounds, before this time decides nothing.
    double startup_s = 0.0;
    double runaway_phi1_deg = -60.0;     // phi1 below this: runaway
    double runaway_web_length_m = 1.0;   // a free web longer than this (about 4x the steady one): runaway
    double settle_window_s = 2.0;        // stop_at_verdict: steady once the last window is settled after the inputs
    // stop_at_verdict: a steady window's mean free web must also be shorter than this (a slow
    // plateau with a long web is not the draw's steady state)
    double steady_web_length_max_m = std::numeric_limits<double>::infinity();
};

struct Buckling {
    double compression = 0.25;
    int nodes = 41;
    double length_m = 0.1;
    double residual_N = 1e-10;
};

struct Scene {
    std::string name;         // output folder name
    std::string source_file;  // for messages
    std::string calibration;  // the material calibration the scene uses, named in plot captions
    std::string resolved_yaml;  // the scene's document after the --set overrides: what a run's folder records
    Experiment experiment = Experiment::open_draw;
    Geometry geometry;
    Machine machine;
    Adhesion adhesion;
    BoundaryRules boundary;
    WebMaterial web;
    Forces forces;
    Numerics numerics;
    TimeControl time;
    Outputs outputs;
    RenderOptions render;
    Buckling buckling;
    std::vector<Perturbation> perturbations;
    Ensemble ensemble;
    VerdictRules verdict;
};

}  // namespace opendraw
