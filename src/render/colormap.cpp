#include "render/colormap.hpp"

#include <algorithm>
#include <stdexcept>

namespace opendraw {

namespace {

// Degree-6 polynomial fits of matplotlib's maps (Matt Zucker, 2020, public domain): within about
// 1% of the 256-entry tables, smooth, and cheap to evaluate.
using Coeffs = std::array<std::array<float, 3>, 7>;
const Coeffs kViridis = {{{0.2777273272f, 0.0054073445f, 0.3340998053f},
                          {0.1050930431f, 1.4046135299f, 1.3845901626f},
                          {-0.3308618287f, 0.2148475595f, 0.0950951630f},
                          {-4.6342304990f, -5.7991009734f, -19.3324409563f},
                          {6.2282699363f, 14.1799333668f, 56.6905526007f},
                          {4.7763849977f, -13.7451453777f, -65.3530326334f},
                          {-5.4354558559f, 4.6458526122f, 26.3124352496f}}};
const Coeffs kPlasma = {{{0.0587323439f, 0.0233367089f, 0.5433401827f},
                         {2.1765146342f, 0.2383834171f, 0.7539604600f},
                         {-2.6894604765f, -7.4558511357f, 3.1107999397f},
                         {6.1303483459f, 42.3461881477f, -28.5188546533f},
                         {-11.1074361906f, -82.6663110943f, 60.1398476742f},
                         {10.0230655765f, 71.4136177010f, -54.0721865556f},
                         {-3.6587138428f, -22.9315346546f, 18.1919077854f}}};
const Coeffs kMagma = {{{-0.0021364851f, -0.0007496551f, -0.0053861279f},
                        {0.2516605407f, 0.6775232437f, 2.4940265993f},
                        {8.3537172792f, -3.5777195150f, 0.3144679030f},
                        {-27.6687330858f, 14.2647307810f, -13.6492131881f},
                        {52.1761398123f, -27.9436060717f, 12.9441694424f},
                        {-50.7685253647f, 29.0465828213f, 4.2341529938f},
                        {18.6557050659f, -11.4897735200f, -5.6019615087f}}};
const Coeffs kInferno = {{{0.0002189404f, 0.0016510046f, -0.0194808984f},
                          {0.1065134195f, 0.5639564368f, 3.9327123889f},
                          {11.6024930825f, -3.9728539657f, -15.9423941063f},
                          {-41.7039961314f, 17.4363988821f, 44.3541451987f},
                          {77.1629356994f, -33.4023589421f, -81.8073092574f},
                          {-71.3194282450f, 32.6260642640f, 73.2095198580f},
                          {25.1311262248f, -12.2426689524f, -23.0703250029f}}};

}  // namespace

const std::vector<std::string>& Colormap::names() {
    static const std::vector<std::string> n = {"viridis", "magma", "inferno", "plasma", "viridis_r",
                                               "magma_r", "inferno_r", "plasma_r"};
    return n;
}

Colormap::Colormap(const std::string& name) {
    std::string base = name;
    if (base.size() > 2 && base.compare(base.size() - 2, 2, "_r") == 0) {
        reversed_ = true;
        base.resize(base.size() - 2);
    }
    if (base == "viridis") coeff_ = kViridis;
    else if (base == "plasma") coeff_ = kPlasma;
    else if (base == "magma") coeff_ = kMagma;
    else if (base == "inferno") coeff_ = kInferno;
    else throw std::invalid_argument("unknown colormap '" + name + "'");
}

Rgb Colormap::at(double u) const {
    float t = static_cast<float>(std::clamp(u, 0.0, 1.0));
    if (reversed_) t = 1.0f - t;
    float c[3];
    for (int k = 0; k < 3; ++k) {
        float v = coeff_[6][k];
        for (int i = 5; i >= 0; --i) v = v * t + coeff_[i][k];
        c[k] = std::clamp(v, 0.0f, 1.0f);
    }
    return {c[0], c[1], c[2]};
}

}  // namespace opendraw
