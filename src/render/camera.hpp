// Framing of the side view: a world-space box (metres) that holds the open draw with margins and
// has the aspect ratio of the picture.
#pragma once

#include <vector>

namespace opendraw {

struct ViewBox {
    double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
    double width() const { return x1 - x0; }
    double height() const { return y1 - y0; }
    bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

// Smallest box with the picture's aspect (width / height) that holds the points with `margin`
// (a fraction of the larger side of their bounding box) on every side.
ViewBox frame_points(const std::vector<double>& xs, const std::vector<double>& ys, double aspect, double margin);

// The open-draw region: the straight web of P3 between the rolls plus the current nodes, so the
// view is stable while the web stays near its path and widens only when the web leaves it.
ViewBox frame_open_draw(double L, double r1, double r2, const std::vector<double>& node_x,
                        const std::vector<double>& node_y, double aspect, double margin = 0.12);

}  // namespace opendraw
