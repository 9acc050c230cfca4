// Strain to colour: perceptually uniform colormaps (matplotlib's viridis, magma, inferno,
// plasma) over a fixed range; values outside the range clamp to its ends. A "_r" suffix reverses.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace opendraw {

struct Rgb {
    float r, g, b;
};

class Colormap {
public:
    // Throws std::invalid_argument for an unknown name.
    explicit Colormap(const std::string& name);
    Rgb at(double u) const;  // u in [0, 1]
    static const std::vector<std::string>& names();

private:
    std::array<std::array<float, 3>, 7> coeff_{};
    bool reversed_ = false;
};

// Maps a strain onto [0, 1] over [lo, hi] (clamped).
inline double normalized(double value, double lo, double hi) {
    const double u = (value - lo) / (hi - lo);
    return u < 0 ? 0 : (u > 1 ? 1 : u);
}

}  // namespace opendraw
