#include "render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace opendraw {

ViewBox frame_points(const std::vector<double>& xs, const std::vector<double>& ys, double aspect, double margin) {
    ViewBox b{*std::min_element(xs.begin(), xs.end()), *std::min_element(ys.begin(), ys.end()),
              *std::max_element(xs.begin(), xs.end()), *std::max_element(ys.begin(), ys.end())};
    const double pad = margin * std::max({b.width(), b.height(), 1e-6});
    b.x0 -= pad, b.x1 += pad, b.y0 -= pad, b.y1 += pad;
    const double cx = 0.5 * (b.x0 + b.x1), cy = 0.5 * (b.y0 + b.y1);
    double w = b.width(), h = b.height();
    if (w / h < aspect) w = h * aspect;
    else h = w / aspect;
    return {cx - 0.5 * w, cy - 0.5 * h, cx + 0.5 * w, cy + 0.5 * h};
}

ViewBox frame_open_draw(double L, double r1, double r2, const std::vector<double>& node_x,
                        const std::vector<double>& node_y, double aspect, double margin) {
    const double alpha = std::acos((r1 + r2) / L);
    std::vector<double> xs = node_x, ys = node_y;
    // Tangent points of P3 on both rolls, and a stretch of each roll's arc beyond them, so the
    // release region and the roll surfaces around it are in view.
    for (double extra : {-0.12, 0.0, 0.12}) {
        xs.push_back(r1 * std::cos(alpha + extra));
        ys.push_back(r1 * std::sin(alpha + extra));
        xs.push_back(L - r2 * std::cos(alpha + extra));
        ys.push_back(-r2 * std::sin(alpha + extra));
    }
    return frame_points(xs, ys, aspect, margin);
}

}  // namespace opendraw
