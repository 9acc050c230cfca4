#include "model/open_draw_system.hpp"

#include "model/force_terms.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "boundary/events.hpp"
#include "boundary/rolls.hpp"
#include "forces/forces.hpp"
#include "integrate/banded.hpp"
#include "model/perturbations.hpp"

namespace opendraw {

OpenDrawSystem::OpenDrawSystem(const Model& model, WebState& state) : model_(model), state_(state) { rebuild(); }

void OpenDrawSystem::rebuild() {
    const Model& m = model_;
    n_ = state_.nodes();
    const int n = n_;
    auto fit = [](std::vector<double>& v, int size) {
        if (static_cast<int>(v.size()) < size) v.resize(size + size / 2 + 8);  // headroom: fewer regrowths
    };
    for (auto* v : {&mass_, &inv_mass_, &kappa_num_, &viscous_bend_, &x_, &y_, &vx_, &vy_, &fx_, &fy_, &moment_})
        fit(*v, n);
    for (auto* v : {&bond_stiffness_, &bond_damping_, &bond_dx_, &bond_dy_, &bond_len_}) fit(*v, n);

    const double WT = m.width_m * m.thickness_m;
    const double T3W = m.thickness_m * m.thickness_m * m.thickness_m * m.width_m;
    for (int i = 0; i < n; ++i) {
        mass_[i] = state_.node_density[i] * m.a0 * WT;  // Eq. (1)
        inv_mass_[i] = 1.0 / mass_[i];
    }
    for (int j = 0; j + 1 < n; ++j) {
        const double rho_bond = 0.5 * (state_.node_density[j] + state_.node_density[j + 1]);  // P6
        bond_stiffness_[j] = state_.bond_modulus[j] * WT / m.a0;                            // lambda, Sec 2.3
        bond_damping_[j] = state_.bond_viscosity[j] * rho_bond * WT / m.a0;                 // b, Sec 2.3
    }
    for (int c = 1; c + 1 < n; ++c) {
        const double E_c = 0.5 * (state_.bond_modulus[c - 1] + state_.bond_modulus[c]);
        const double nu_c = 0.5 * (state_.bond_viscosity[c - 1] + state_.bond_viscosity[c]);
        // kappa_c = E_c T^3 W / (12 a0 (1 + eps_c)) with 1 + eps_c = (l1 + l2) / (2 a0)  (Eq. 8)
        kappa_num_[c] = E_c * T3W / 6.0;
        viscous_bend_[c] = nu_c * state_.node_density[c] * T3W / (12.0 * m.a0);  // Eq. (9)
    }
    frame_ = WebFrame{n, x_.data(), y_.data(), vx_.data(), vy_.data(), bond_dx_.data(), bond_dy_.data(),
                      bond_len_.data(), fx_.data(), fy_.data(), moment_.data()};
}

void OpenDrawSystem::unpack(double t, const Eigen::VectorXd& y) {
    const Model& m = model_;
    const int n = n_, k = n - 2;
    const PackedLayout lay{k};
    std::copy_n(y.data() + lay.x(), k, x_.data() + 1);
    std::copy_n(y.data() + lay.y(), k, y_.data() + 1);
    std::copy_n(y.data() + lay.vx(), k, vx_.data() + 1);
    std::copy_n(y.data() + lay.vy(), k, vy_.data() + 1);
    const double phi0 = y[kPhi0], psi = y[kPsiEnd];
    const Vec2 r0 = on_roll1(m.r1, phi0), v0 = roll1_surface_velocity(m.v1_at(t), phi0);
    const Vec2 re = on_roll2(m.L, m.r2, psi), ve = roll2_surface_velocity(m.v2_at(t), psi);
    x_[0] = r0.x, y_[0] = r0.y, vx_[0] = v0.x, vy_[0] = v0.y;
    x_[n - 1] = re.x, y_[n - 1] = re.y, vx_[n - 1] = ve.x, vy_[n - 1] = ve.y;
}

void OpenDrawSystem::derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) {
    const Model& m = model_;
    const int n = n_, k = n - 2;
    last_derivative_t_ = t;
    unpack(t, y);
    add_chain_forces(frame_, 0, t);
    // The other terms act on free nodes only, so the end nodes' forces (P14) are complete after
    // the chain terms: event_margin_at() relies on it.
    const double v2 = m.v2_at(t);
    const ForceInputs in = force_inputs(t, 0);
    for (const ForceTerm& term : force_terms())
        if (!term.acts_on_end_nodes && term.enabled(m, in)) term.add(in, frame_);

    const PackedLayout lay{k};
    dydt.resize(lay.dim());
    const double v1 = m.v1_at(t);
    dydt[kPhi0] = -v1 / m.r1;      // roll 1 clockwise
    dydt[kPsiEnd] = v2 / m.r2;     // roll 2 counter-clockwise
    double* d = dydt.data();
    for (int i = 0; i < k; ++i) {
        d[lay.x() + i] = vx_[i + 1];
        d[lay.y() + i] = vy_[i + 1];
        d[lay.vx() + i] = fx_[i + 1] * inv_mass_[i + 1];
        d[lay.vy() + i] = fy_[i + 1] * inv_mass_[i + 1];
    }
    probe_events(t, y);
}

WebFrame OpenDrawSystem::sub_frame(int first, int count) const {
    WebFrame f = frame_;
    f.n = count;
    f.x += first, f.y += first, f.vx += first, f.vy += first;
    f.bond_dx += first, f.bond_dy += first, f.bond_len += first;
    f.fx += first, f.fy += first, f.moment += first;
    return f;
}

ForceInputs OpenDrawSystem::force_inputs(double t, int first) const {
    return {model_,
            model_.v2_at(t),
            gust_amplitude_N(t),
            bond_stiffness_.data() + first,
            bond_damping_.data() + first,
            kappa_num_.data() + first,
            viscous_bend_.data() + first,
            mass_.data() + first};
}

void OpenDrawSystem::add_chain_forces(const WebFrame& f, int first, double t) {
    std::fill_n(f.fx, f.n, 0.0);
    std::fill_n(f.fy, f.n, 0.0);
    compute_bond_geometry(f);
    const ForceInputs in = force_inputs(t, first);
    for (const ForceTerm& term : force_terms())
        if (term.acts_on_end_nodes && term.enabled(model_, in)) term.add(in, f);
}

double OpenDrawSystem::event_margin_at(double t, const Eigen::VectorXd& y, Eigen::VectorXd& work) {
    const int n = n_;
    if (n < 6) return OdeSystem::event_margin_at(t, y, work);  // the two end frames would overlap
    unpack(t, y);
    // Kelvin-Voigt and bending reach an end node through its bond and its neighbour's moment only
    // (M_end = 0): a three-node frame gives it the forces of the whole web.
    add_chain_forces(sub_frame(0, 3), 0, t);
    add_chain_forces(sub_frame(n - 3, 3), n - 3, t);
    probe_events(t, y);
    return event_margin();
}

double OpenDrawSystem::gust_amplitude_N(double t) const {
    const Model& m = model_;
    if (!m.gust_on) return 0.0;
    const AirGust& g = m.gust;
    const double strength = envelope(g.shape, g.start_s, g.duration_s, g.ramp_s, t);
    if (strength <= 0.0) return 0.0;
    return 0.5 * g.air_density_kg_per_m3 * g.speed_m_per_s * g.speed_m_per_s * g.drag_coefficient * m.a0 * m.width_m *
           std::cos(2.0 * std::numbers::pi * g.frequency_Hz * t) * strength;
}

bool OpenDrawSystem::second_order_jacobian(double t, const Eigen::VectorXd& y, BandMatrix& K, BandMatrix& C,
                                           std::vector<Eigen::VectorXd>& other_columns) {
    const Model& m = model_;
    const int n = n_, k = n - 2;
    unpack(t, y);
    compute_bond_geometry(frame_);
    ForceJacobian& J = jacobian_;
    J.reset(n);
    const ForceInputs in = force_inputs(t, 0);
    for (const ForceTerm& term : force_terms())
        if (term.add_jacobian && term.enabled(m, in)) term.add_jacobian(in, frame_, J);
    // Free nodes 1..k are unknowns 2(i-1), 2(i-1)+1 (second_order_structure()); a = F / m.
    const int dim = 2 * k, reach = ForceJacobian::kReach;
    for (BandMatrix* B : {&K, &C})
        if (B->size() != dim || B->lower() != 2 * reach + 1 || B->upper() != 2 * reach + 1)
            B->resize(dim, 2 * reach + 1, 2 * reach + 1);
    K.set_zero();
    C.set_zero();
    for (int i = 1; i <= k; ++i)
        for (int j = std::max(1, i - reach); j <= std::min(k, i + reach); ++j) {
            const double *bq = J.q(i, j), *bv = J.v(i, j);
            for (int a = 0; a < 2; ++a)
                for (int b = 0; b < 2; ++b) {
                    K.at(2 * (i - 1) + a, 2 * (j - 1) + b) = bq[2 * a + b] * inv_mass_[i];
                    C.at(2 * (i - 1) + a, 2 * (j - 1) + b) = bv[2 * a + b] * inv_mass_[i];
                }
        }
    // The roll angles move the end nodes on their rolls: d(r, v)/dphi0 of node 0, d/dpsi of node n-1.
    const double phi0 = y[kPhi0], psi = y[kPsiEnd], v1 = m.v1_at(t), v2 = m.v2_at(t);
    const double end_q[2][2] = {{-m.r1 * std::sin(phi0), m.r1 * std::cos(phi0)}, {-m.r2 * std::sin(psi), m.r2 * std::cos(psi)}};
    const double end_v[2][2] = {{v1 * std::cos(phi0), v1 * std::sin(phi0)}, {-v2 * std::cos(psi), -v2 * std::sin(psi)}};
    other_columns.resize(2);
    for (int o = 0; o < 2; ++o) {
        const int end = o == 0 ? 0 : n - 1;
        Eigen::VectorXd& col = other_columns[o];
        col.setZero(dim);
        for (int i = std::max(1, end - reach); i <= std::min(k, end + reach); ++i) {
            const double *bq = J.q(i, end), *bv = J.v(i, end);
            for (int a = 0; a < 2; ++a)
                col[2 * (i - 1) + a] = (bq[2 * a] * end_q[o][0] + bq[2 * a + 1] * end_q[o][1] + bv[2 * a] * end_v[o][0] +
                                        bv[2 * a + 1] * end_v[o][1]) * inv_mass_[i];
        }
    }
    return true;
}

void OpenDrawSystem::probe_events(double t, const Eigen::VectorXd& y) {
    const Model& m = model_;
    const int n = n_;
    Probe& p = probe_;
    // P14: normal component of bond + bending + gravity on node 0, plus its centrifugal m v1^2 / r1.
    // Only those terms have been added to node 0 (air and contact act on free nodes only).
    const double phi0 = y[kPhi0];
    const double v1 = m.v1_at(t);
    p.roll1_normal_force_N = std::cos(phi0) * fx_[0] + std::sin(phi0) * fy_[0] + mass_[0] * v1 * v1 / m.r1;
    p.roll1_threshold_N = state_.node_adhesion[0] * m.width_m;
    if (std::isfinite(m.roll2_adhesion_N_per_m)) {
        const double psi = y[kPsiEnd];
        const double v2 = m.v2_at(t);
        p.roll2_normal_force_N = std::cos(psi) * fx_[n - 1] + std::sin(psi) * fy_[n - 1] +
                                 mass_[n - 1] * v2 * v2 / m.r2;
        p.roll2_threshold_N = m.roll2_adhesion_N_per_m * m.width_m;
    } else {
        p.roll2_normal_force_N = 0.0;
        p.roll2_threshold_N = 1.0;
    }
    // P15: the most upstream free node inside roll 2, and how close the nearest one is; under
    // last_node only the last free node counts.
    p.attach_node = -1;
    const double r2sq = m.r2 * m.r2;
    double nearest_sq = 1e300;
    for (int i = m.take_up == TakeUp::last_node ? n - 2 : 1; i + 1 < n; ++i) {
        const double dx = x_[i] - m.L;
        const double d_sq = dx * dx + y_[i] * y_[i];
        nearest_sq = std::min(nearest_sq, d_sq);
        if (p.attach_node < 0 && d_sq < r2sq) p.attach_node = i;
    }
    p.attach_margin_m = m.r2 - std::sqrt(nearest_sq);
    p.eps_T = n >= 2 ? bond_len_[n - 2] / m.a0 - 1.0 : 0.0;
}

void OpenDrawSystem::update_health() {
    Probe& p = probe_;
    const int n = n_;
    double eps_max = -1e300;
    int arg = 0;
    for (int j = 0; j + 1 < n; ++j) {
        const double eps = bond_len_[j] / model_.a0 - 1.0;
        if (eps > eps_max) eps_max = eps, arg = j;
    }
    p.eps_max = eps_max;
    p.eps_max_bond = arg;
    p.finite = true;
    p.first_nonfinite_node = -1;
    for (int i = 0; i < n; ++i) {
        if (!std::isfinite(x_[i] + y_[i] + vx_[i] + vy_[i] + fx_[i] + fy_[i])) {
            p.finite = false;
            p.first_nonfinite_node = i;
            break;
        }
    }
    // A NaN state must not look like an event.
    if (!p.finite) p.attach_node = -1, p.roll1_normal_force_N = 0.0, p.roll2_normal_force_N = 0.0;
}

double OpenDrawSystem::event_margin() const {
    // Each condition as a signed margin in its own natural unit; > 0 exactly when it holds.
    const Probe& p = probe_;
    // An infinite adhesion never releases: its margin would be -inf/inf, a NaN.
    double g = p.attach_margin_m / model_.a0;
    if (std::isfinite(p.roll1_threshold_N))
        g = std::max(g, (p.roll1_normal_force_N - p.roll1_threshold_N) / p.roll1_threshold_N);
    if (std::isfinite(model_.roll2_adhesion_N_per_m))
        g = std::max(g, (p.roll2_normal_force_N - p.roll2_threshold_N) / p.roll2_threshold_N);
    return g;
}

double OpenDrawSystem::max_step_s() const {
    // P14's margin, node 0's normal force against its adhesion, is not monotone over a release
    // interval at fine webs, so a longer step can pass over two crossings and find a release late
    // (docs/results/integrators-record.md).
    return model_.a0 / (8.0 * model_.speed_m_per_s);
}

double OpenDrawSystem::event_inside_step(double H, const Eigen::VectorXd& y0, const Eigen::VectorXd& y1) const {
    const Model& m = model_;
    const int k = n_ - 2;
    const PackedLayout lay{k};
    if (y0.size() != lay.dim() || y1.size() != lay.dim()) return -1.0;
    double earliest = -1.0;
    for (int i = m.take_up == TakeUp::last_node ? k - 1 : 0; i < k; ++i) {
        // Node i's path relative to roll 2's centre: p(s) = h00 p0 + h01 p1 + h10 H v0 + h11 H v1.
        const double p0x = y0[lay.x() + i] - m.L, p0y = y0[lay.y() + i];
        const double p1x = y1[lay.x() + i] - m.L, p1y = y1[lay.y() + i];
        const double u0x = H * y0[lay.vx() + i], u0y = H * y0[lay.vy() + i];
        const double u1x = H * y1[lay.vx() + i], u1y = H * y1[lay.vy() + i];
        // |h10|, |h11| <= 4/27 and h00 + h01 = 1: the path keeps within that of the chord.
        // First without roots, with 1-norms (>= the lengths): most nodes are far from roll 2.
        const double reach_bound = std::abs(p1x - p0x) + std::abs(p1y - p0y) +
                                   (4.0 / 27.0) * (std::abs(u0x) + std::abs(u0y) + std::abs(u1x) + std::abs(u1y));
        const double clear = m.r2 + reach_bound;
        if (std::min(p0x * p0x + p0y * p0y, p1x * p1x + p1y * p1y) > clear * clear) continue;
        const double reach = std::hypot(p1x - p0x, p1y - p0y) +
                             (4.0 / 27.0) * (std::hypot(u0x, u0y) + std::hypot(u1x, u1y));
        if (std::min(std::hypot(p0x, p0y), std::hypot(p1x, p1y)) - reach > m.r2) continue;
        auto gap = [&](double s) {  // |p(s)|^2 - r2^2, < 0 inside the roll
            const double s2 = s * s, s3 = s2 * s;
            const double h00 = 2 * s3 - 3 * s2 + 1, h01 = -2 * s3 + 3 * s2, h10 = s3 - 2 * s2 + s, h11 = s3 - s2;
            const double x = h00 * p0x + h01 * p1x + h10 * u0x + h11 * u1x;
            const double y = h00 * p0y + h01 * p1y + h10 * u0y + h11 * u1y;
            return x * x + y * y - m.r2 * m.r2;
        };
        // The deepest sample, then golden-section search between its neighbours: a graze shorter
        // than the sample spacing is found as long as the path's minimum lies in that bracket.
        constexpr int kSamples = 16;
        int best = 1;
        double best_gap = gap(1.0 / kSamples);
        for (int j = 2; j < kSamples; ++j)
            if (const double g = gap(static_cast<double>(j) / kSamples); g < best_gap) best_gap = g, best = j;
        double a = (best - 1.0) / kSamples, b = (best + 1.0) / kSamples;
        constexpr double kGolden = 0.6180339887498949;
        double c = b - kGolden * (b - a), d = a + kGolden * (b - a), gc = gap(c), gd = gap(d);
        for (int it = 0; it < 40; ++it) {
            if (gc < gd) b = d, d = c, gd = gc, c = b - kGolden * (b - a), gc = gap(c);
            else a = c, c = d, gc = gd, d = a + kGolden * (b - a), gd = gap(d);
        }
        const double s = gc < gd ? c : d;
        if (std::min({gc, gd, best_gap}) < 0.0 && s > 0.0 && s < 1.0 && (earliest < 0.0 || s < earliest)) earliest = s;
    }
    return earliest;
}

bool OpenDrawSystem::depends_on_time() const {
    const PerturbationSet& p = model_.perturbations;
    return model_.gust_on || p.any(PerturbedQuantity::machine_speed) || p.any(PerturbedQuantity::draw);
}

BandStructure OpenDrawSystem::band_structure() const {
    // Node-interleaved: phi0, then (x, y, vx, vy) of each free node, then psi_end. A free node's
    // acceleration depends on the nodes two either side (bending), i.e. 11 places in this order.
    const int k = n_ - 2;
    const PackedLayout lay{k};
    BandStructure b;
    b.order.reserve(lay.dim());
    b.order.push_back(kPhi0);
    for (int i = 0; i < k; ++i)
        for (int off : {lay.x(), lay.y(), lay.vx(), lay.vy()}) b.order.push_back(off + i);
    b.order.push_back(kPsiEnd);
    b.lower = b.upper = 11;
    return b;
}

SecondOrderStructure OpenDrawSystem::second_order_structure() const {
    // q = (x_1, y_1, x_2, y_2, ...), v likewise; a node's acceleration depends on the nodes two
    // either side: 5 places in this order. The roll angles move at the roll speeds (state-free).
    const int k = n_ - 2;
    const PackedLayout lay{k};
    SecondOrderStructure s;
    for (int i = 0; i < k; ++i) {
        s.q.push_back(lay.x() + i), s.q.push_back(lay.y() + i);
        s.v.push_back(lay.vx() + i), s.v.push_back(lay.vy() + i);
    }
    s.other = {kPhi0, kPsiEnd};
    s.lower = s.upper = 5;
    return s;
}

Eigen::VectorXd OpenDrawSystem::state_scales(const Eigen::VectorXd& y) const {
    // A relative tolerance then means: positions to rtol * a0 (i.e. strain to rtol), velocities
    // to rtol * v2, roll angles to the angle of rtol * a0 of arc.
    const int k = n_ - 2;
    const PackedLayout lay{k};
    Eigen::VectorXd s(y.size());
    s[kPhi0] = model_.a0 / model_.r1;
    s[kPsiEnd] = model_.a0 / model_.r2;
    s.segment(lay.x(), 2 * k).setConstant(model_.a0);
    s.segment(lay.vx(), 2 * k).setConstant(model_.speed_m_per_s);
    return s;
}

bool OpenDrawSystem::apply_events(double t) {
    const Probe p = probe_;
    bool changed = false;
    if (p.attach_node >= 1) {
        attach_to_roll2(model_, state_, t, p.attach_node);
        changed = true;
    } else if (p.release2()) {
        release_from_roll2(model_, state_, t, bond_len_[n_ - 2]);
        changed = true;
    }
    if (p.release1()) {
        release_from_roll1(model_, state_, t);
        changed = true;
    }
    if (changed) rebuild();
    return changed;
}

}  // namespace opendraw
