#include "integrate/event_location.hpp"

namespace opendraw {

double locate_event_on_hermite(OdeSystem& sys, double t, double H, const Eigen::VectorXd& y0,
                               const Eigen::VectorXd& f0, const Eigen::VectorXd& y1, const Eigen::VectorXd& f1,
                               Eigen::VectorXd& y_at, Eigen::VectorXd& work, long& rhs) {
    auto hermite = [&](double s) {
        const double s2 = s * s, s3 = s2 * s;
        y_at = (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * H * f0 + (-2 * s3 + 3 * s2) * y1 + (s3 - s2) * H * f1;
    };
    auto margin = [&](double s) {
        hermite(s);
        sys.derivative(t + s * H, y_at, work);
        ++rhs;
        return sys.event_margin();
    };
    // Illinois (regula falsi halving the stale end's value) on the event margin over s in [0, 1].
    double a = 0.0, b = 1.0;
    double ga = margin(0.0), gb = margin(1.0);
    if (!(ga < 0.0) || !(gb > 0.0)) return 1.0;
    int side = 0;
    for (int it = 0; it < 60 && (b - a) * H > 1e-12; ++it) {
        const double s = (a * gb - b * ga) / (gb - ga);
        const double gs = margin(s);
        if (gs > 0.0) {
            b = s, gb = gs;
            if (side == -1) ga *= 0.5;
            side = -1;
        } else {
            a = s, ga = gs;
            if (side == 1) gb *= 0.5;
            side = 1;
        }
    }
    hermite(b);
    return b;
}

}  // namespace opendraw
