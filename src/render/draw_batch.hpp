// The renderer's 2D and 3D triangle batches and its palette, shared by the views and the
// overlays drawn over them.
#pragma once

#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "render/colormap.hpp"

namespace opendraw::render {

constexpr double kPi = std::numbers::pi;

struct Color {
    float r, g, b, a = 1.0f;
};
inline const Color kBackground{0.075f, 0.082f, 0.102f};
inline const Color kRollInner{0.26f, 0.28f, 0.31f};
inline const Color kRollRimIn{0.36f, 0.39f, 0.43f};
inline const Color kRollRimOut{0.68f, 0.71f, 0.76f};
inline const Color kRollMark{0.13f, 0.14f, 0.16f};
inline const Color kAnnotation{0.86f, 0.88f, 0.91f};
inline const Color kRelease{1.0f, 1.0f, 1.0f};
inline const Color kAttach{1.0f, 0.69f, 0.0f};
inline const Color kBreak{1.0f, 0.16f, 0.36f};
inline const Color kPanel{0.0f, 0.0f, 0.0f, 0.55f};
inline const Color kText{0.93f, 0.94f, 0.96f};
inline const Color kPull{0.90f, 0.38f, 0.0f};   // a force pulling the web off roll 1 (Okabe-Ito vermillion-orange)
inline const Color kHold{0.34f, 0.71f, 0.91f};  // the adhesion holding it (Okabe-Ito sky blue)

// Triangles with a colour per vertex: (x, y, r, g, b, a).
struct Batch2D {
    std::vector<float> v;
    void vertex(double x, double y, const Color& c) {
        v.insert(v.end(), {static_cast<float>(x), static_cast<float>(y), c.r, c.g, c.b, c.a});
    }
    void tri(double x0, double y0, double x1, double y1, double x2, double y2, const Color& c) {
        vertex(x0, y0, c), vertex(x1, y1, c), vertex(x2, y2, c);
    }
    void quad(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy,
              const Color& c) {  // a-b-c-d around
        tri(ax, ay, bx, by, cx, cy, c);
        tri(ax, ay, cx, cy, dx, dy, c);
    }
    void rect(double x0, double y0, double x1, double y1, const Color& c) { quad(x0, y0, x1, y0, x1, y1, x0, y1, c); }
    void line(double x0, double y0, double x1, double y1, double width, const Color& c) {
        const double dx = x1 - x0, dy = y1 - y0, len = std::hypot(dx, dy);
        if (len <= 0) return;
        const double nx = -dy / len * 0.5 * width, ny = dx / len * 0.5 * width;
        quad(x0 + nx, y0 + ny, x1 + nx, y1 + ny, x1 - nx, y1 - ny, x0 - nx, y0 - ny, c);
    }
    void disc(double cx, double cy, double r, const Color& c, int segments = 24) {
        for (int i = 0; i < segments; ++i) {
            const double a0 = 2 * kPi * i / segments, a1 = 2 * kPi * (i + 1) / segments;
            tri(cx, cy, cx + r * std::cos(a0), cy + r * std::sin(a0), cx + r * std::cos(a1), cy + r * std::sin(a1), c);
        }
    }
    void ring(double cx, double cy, double r, double width, const Color& c, int segments = 32) {
        for (int i = 0; i < segments; ++i) {
            const double a0 = 2 * kPi * i / segments, a1 = 2 * kPi * (i + 1) / segments;
            const double ri = r - 0.5 * width, ro = r + 0.5 * width;
            quad(cx + ri * std::cos(a0), cy + ri * std::sin(a0), cx + ro * std::cos(a0), cy + ro * std::sin(a0),
                 cx + ro * std::cos(a1), cy + ro * std::sin(a1), cx + ri * std::cos(a1), cy + ri * std::sin(a1), c);
        }
    }
};

// Triangles with normals for the perspective view: (x, y, z, nx, ny, nz, r, g, b, a).
struct Batch3D {
    std::vector<float> v;
    void vertex(const glm::vec3& p, const glm::vec3& n, const Color& c) {
        v.insert(v.end(), {p.x, p.y, p.z, n.x, n.y, n.z, c.r, c.g, c.b, c.a});
    }
    void quad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d, const glm::vec3& na,
              const glm::vec3& nb, const glm::vec3& nc, const glm::vec3& nd, const Color& col) {
        vertex(a, na, col), vertex(b, nb, col), vertex(c, nc, col);
        vertex(a, na, col), vertex(c, nc, col), vertex(d, nd, col);
    }
};

inline Color to_color(Rgb c) { return {c.r, c.g, c.b, 1.0f}; }

inline std::string fixed(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}


}  // namespace opendraw::render
