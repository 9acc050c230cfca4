#include "model/formation_noise.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace opendraw {

namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

std::uint64_t member_seed(long long ensemble_seed, int member) {
    std::uint64_t x = static_cast<std::uint64_t>(ensemble_seed);
    const std::uint64_t a = splitmix64(x);
    std::uint64_t y = a ^ (0xD1B54A32D192ED03ull * (static_cast<std::uint64_t>(member) + 1));
    return splitmix64(y);
}

Random::Random(std::uint64_t seed) {
    for (std::uint64_t& w : s) w = splitmix64(seed);
}

std::uint64_t Random::next() {
    const std::uint64_t result = rotl(s[1] * 5, 7) * 9;
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0], s[3] ^= s[1], s[1] ^= s[2], s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

double Random::uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }

double Random::normal() {
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

MaterialFactors next_material(const FormationNoise& noise, double a0_m, FormationState& state) {
    MaterialFactors f;
    if (!noise.active()) return f;
    const double rho = std::exp(-a0_m / noise.correlation_length_m);
    const double kick = std::sqrt(1.0 - rho * rho);
    auto advance = [&](bool on, double& z, double& factor) {
        if (!on) return;
        const double xi = state.rng.normal();
        z = state.started ? rho * z + kick * xi : xi;
        const double raw = 1.0 + noise.cv * z;
        factor = std::clamp(raw, 0.5, 1.5);
        if (factor != raw) ++state.clipped;
    };
    advance(noise.grammage, state.z_grammage, f.grammage);
    advance(noise.youngs_modulus, state.z_modulus, f.modulus);
    advance(noise.roll1_adhesion, state.z_adhesion, f.adhesion);
    state.started = true;
    return f;
}

}  // namespace opendraw
