#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <initializer_list>
#include <numbers>

#include "render/font.hpp"
#include "render/gl.hpp"
#include "render/gl_context.hpp"

namespace opendraw {

namespace {

constexpr double kPi = std::numbers::pi;

struct Color {
    float r, g, b, a = 1.0f;
};
const Color kBackground{0.075f, 0.082f, 0.102f};
const Color kRollInner{0.26f, 0.28f, 0.31f};
const Color kRollRimIn{0.36f, 0.39f, 0.43f};
const Color kRollRimOut{0.68f, 0.71f, 0.76f};
const Color kRollMark{0.13f, 0.14f, 0.16f};
const Color kAnnotation{0.86f, 0.88f, 0.91f};
const Color kRelease{1.0f, 1.0f, 1.0f};
const Color kAttach{1.0f, 0.69f, 0.0f};
const Color kBreak{1.0f, 0.16f, 0.36f};
const Color kPanel{0.0f, 0.0f, 0.0f, 0.55f};
const Color kText{0.93f, 0.94f, 0.96f};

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

Color to_color(Rgb c) { return {c.r, c.g, c.b, 1.0f}; }

std::string fixed(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

}  // namespace

std::vector<std::pair<double, double>> phi1_arc_points(double phi1_rad, double radius, int segments) {
    std::vector<std::pair<double, double>> pts;
    for (int i = 0; i <= segments; ++i) {
        const double a = phi1_rad * i / segments;
        pts.emplace_back(radius * std::cos(a), radius * std::sin(a));
    }
    return pts;
}

struct Renderer::Impl {
    RenderGeometry geo;
    RenderSettings set;
    GlContext gl;
    Colormap cmap;
    FontAtlas font, font_small, font_title;
    unsigned flat_prog = 0, text_prog = 0, lit_prog = 0, outside_rolls_prog = 0;
    unsigned vao2d = 0, vbo2d = 0, vao_text = 0, vbo_text = 0, vao3d = 0, vbo3d = 0;
    unsigned atlas_tex[3] = {0, 0, 0};

    Impl(const RenderGeometry& g, const RenderSettings& s)
        : geo(g), set(s), gl(s.width, s.height, s.msaa), cmap(s.colormap),
          font(FontAtlas::default_font_path(), std::max(10, s.height / 38)),
          font_small(FontAtlas::default_font_path(), std::max(9, s.height / 52)),
          font_title(FontAtlas::default_font_path(), std::max(12, s.height / 30)) {
        flat_prog = build_program("flat.vert", "flat.frag");
        outside_rolls_prog = build_program("outside_rolls.vert", "outside_rolls.frag");
        text_prog = build_program("text.vert", "text.frag");
        lit_prog = build_program("lit.vert", "lit.frag");
        vertex_array(vao2d, vbo2d, {2, 4});        // position, colour
        static_assert(sizeof(GlyphQuadVertex) == 8 * sizeof(float), "text vertices are 8 floats");
        vertex_array(vao_text, vbo_text, {2, 2, 4});  // position, uv, colour (GlyphQuadVertex)
        vertex_array(vao3d, vbo3d, {3, 3, 4});       // position, normal, colour
        const FontAtlas* fonts[3] = {&font, &font_small, &font_title};
        glGenTextures(3, atlas_tex);
        for (int i = 0; i < 3; ++i) {
            glBindTexture(GL_TEXTURE_2D, atlas_tex[i]);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, fonts[i]->atlas_width(), fonts[i]->atlas_height(), 0, GL_RED,
                         GL_UNSIGNED_BYTE, fonts[i]->atlas().data());
            // Glyphs sit on whole pixels at 1:1, so nearest sampling keeps them crisp.
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }

    // A vertex array of consecutive float attributes with the given component counts.
    static void vertex_array(unsigned& vao, unsigned& vbo, std::initializer_list<int> sizes) {
        glGenVertexArrays(1, &vao);
        glGenBuffers(1, &vbo);
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        int stride = 0;
        for (int n : sizes) stride += n;
        int index = 0, offset = 0;
        for (int n : sizes) {
            glVertexAttribPointer(index, n, GL_FLOAT, GL_FALSE, stride * static_cast<int>(sizeof(float)),
                                  reinterpret_cast<void*>(offset * sizeof(float)));
            glEnableVertexAttribArray(index++);
            offset += n;
        }
    }

    ~Impl() {
        gl.make_current();
        glDeleteBuffers(1, &vbo2d);
        glDeleteBuffers(1, &vbo_text);
        glDeleteBuffers(1, &vbo3d);
        glDeleteVertexArrays(1, &vao2d);
        glDeleteVertexArrays(1, &vao_text);
        glDeleteVertexArrays(1, &vao3d);
        glDeleteTextures(3, atlas_tex);
        glDeleteProgram(flat_prog);
        glDeleteProgram(outside_rolls_prog);
        glDeleteProgram(text_prog);
        glDeleteProgram(lit_prog);
    }

    void draw2d(const Batch2D& b, const glm::mat4& m) {
        if (b.v.empty()) return;
        glUseProgram(flat_prog);
        glUniformMatrix4fv(glGetUniformLocation(flat_prog, "transform"), 1, GL_FALSE, glm::value_ptr(m));
        glBindVertexArray(vao2d);
        glBindBuffer(GL_ARRAY_BUFFER, vbo2d);
        glBufferData(GL_ARRAY_BUFFER, b.v.size() * sizeof(float), b.v.data(), GL_STREAM_DRAW);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(b.v.size() / 6));
    }

    void draw3d(const Batch3D& b, const glm::mat4& vp) {
        if (b.v.empty()) return;
        glUseProgram(lit_prog);
        glUniformMatrix4fv(glGetUniformLocation(lit_prog, "view_projection"), 1, GL_FALSE, glm::value_ptr(vp));
        glUniform3f(glGetUniformLocation(lit_prog, "light_dir"), 0.3f, 0.5f, 0.8f);
        glBindVertexArray(vao3d);
        glBindBuffer(GL_ARRAY_BUFFER, vbo3d);
        glBufferData(GL_ARRAY_BUFFER, b.v.size() * sizeof(float), b.v.data(), GL_STREAM_DRAW);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(b.v.size() / 10));
    }

    void draw_text(const std::vector<GlyphQuadVertex>& verts, int font_index, const glm::mat4& m) {
        if (verts.empty()) return;
        glUseProgram(text_prog);
        glUniformMatrix4fv(glGetUniformLocation(text_prog, "transform"), 1, GL_FALSE, glm::value_ptr(m));
        glUniform1i(glGetUniformLocation(text_prog, "atlas"), 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, atlas_tex[font_index]);
        glBindVertexArray(vao_text);
        glBindBuffer(GL_ARRAY_BUFFER, vbo_text);
        glBufferData(GL_ARRAY_BUFFER, verts.size() * sizeof(GlyphQuadVertex), verts.data(), GL_STREAM_DRAW);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(verts.size()));
    }

    Color strain_color(double strain) const {
        if (strain > set.break_strain) return kBreak;
        return to_color(cmap.at(normalized(strain, set.strain_min, set.strain_max)));
    }

    ViewBox view_box(const Snapshot& s) const {
        if (set.zoom_box) {
            // Keep the picture's aspect around the requested box.
            return frame_points({set.zoom_box->x0, set.zoom_box->x1}, {set.zoom_box->y0, set.zoom_box->y1},
                                static_cast<double>(set.width) / set.height, 0.0);
        }
        return frame_open_draw(geo.L, geo.r1, geo.r2, s.x_m, s.y_m, static_cast<double>(set.width) / set.height);
    }

    static constexpr double kRimBand = 0.06;  // of the radius

    // The background around the rolls, on a frame cleared to their inside colour: most of the
    // side view is roll, so this writes a fraction of the samples that painting the rolls' insides
    // over a background would. The cut is at the middle of the rim band, which hides its pixel
    // steps as long as half the band is a few pixels wide (else the caller paints the insides).
    void background_outside_rolls(const ViewBox& box, const glm::mat4& world) {
        const double cut1 = (1.0 - 0.5 * kRimBand) * geo.r1, cut2 = (1.0 - 0.5 * kRimBand) * geo.r2;
        // Quads over the view's columns that can hold background: in the view's rows a roll of
        // cut radius c about x0 covers at least |x - x0| < h, h its half chord at the row farthest
        // from the centre line (0 if a row misses it). The shader drops what the rolls cover.
        const double far = std::max(std::abs(box.y0), std::abs(box.y1));
        const auto half_chord = [&](double c) { return far < c ? std::sqrt(c * c - far * far) : 0.0; };
        const double h1 = half_chord(cut1), h2 = half_chord(cut2);
        Batch2D q;
        const double columns[3][2] = {{box.x0, -h1}, {h1, geo.L - h2}, {geo.L + h2, box.x1}};
        for (const auto& c : columns) {
            const double x0 = std::max(box.x0, c[0]), x1 = std::min(box.x1, c[1]);
            if (x1 > x0) q.rect(x0, box.y0, x1, box.y1, kBackground);
        }
        if (q.v.empty()) return;
        glUseProgram(outside_rolls_prog);
        glUniformMatrix4fv(glGetUniformLocation(outside_rolls_prog, "transform"), 1, GL_FALSE, glm::value_ptr(world));
        glUniform4f(glGetUniformLocation(outside_rolls_prog, "rolls"), 0.0f, static_cast<float>(cut1),
                    static_cast<float>(geo.L), static_cast<float>(cut2));
        glBindVertexArray(vao2d);
        glBindBuffer(GL_ARRAY_BUFFER, vbo2d);
        glBufferData(GL_ARRAY_BUFFER, q.v.size() * sizeof(float), q.v.data(), GL_STREAM_DRAW);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(q.v.size() / 6));
    }
    // True if the cut's pixel steps stay under the rim band of both rolls: half the band at
    // least 4 pixels wide.
    bool cut_hidden_by_rims(double px) const { return 0.5 * kRimBand * std::min(geo.r1, geo.r2) >= 4.0 * px; }

    // One roll: dark interior (unless the frame has it already), a shaded rim band and surface
    // marks turning with the roll.
    void roll(Batch2D& b, double cx, double cy, double r, double angle, const ViewBox& box, bool paint_inside) {
        const double band = kRimBand * r;
        const double ri = r - band;
        // The interior needs no fine edge: the rim band is drawn over it. A 64-gon around the
        // circle of radius ri reaches at most 0.12 % of ri past it, well inside the band.
        constexpr int kInteriorSegments = 64;
        if (paint_inside) b.disc(cx, cy, ri / std::cos(kPi / kInteriorSegments) + 1e-4 * r, kRollInner, kInteriorSegments);
        // The rim band's chords stay within a sixteenth of a pixel of the circle (a quarter of the
        // MSAA samples' spacing), so the polygon draws as the circle would; only the part near the
        // view is generated.
        const double px_m = box.width() / set.width;
        const int segments = std::clamp(static_cast<int>(std::ceil(kPi / std::acos(1.0 - px_m / 16.0 / r))), 64, 8192);
        for (int i = 0; i < segments; ++i) {
            const double a0 = 2 * kPi * i / segments, a1 = 2 * kPi * (i + 1) / segments;
            const double mx = cx + r * std::cos(0.5 * (a0 + a1)), my = cy + r * std::sin(0.5 * (a0 + a1));
            const double slack = 0.05 * r;
            if (mx < box.x0 - slack || mx > box.x1 + slack || my < box.y0 - slack || my > box.y1 + slack) continue;
            const double c0 = std::cos(a0), s0 = std::sin(a0), c1 = std::cos(a1), s1 = std::sin(a1);
            b.vertex(cx + ri * c0, cy + ri * s0, kRollRimIn);
            b.vertex(cx + r * c0, cy + r * s0, kRollRimOut);
            b.vertex(cx + r * c1, cy + r * s1, kRollRimOut);
            b.vertex(cx + ri * c0, cy + ri * s0, kRollRimIn);
            b.vertex(cx + r * c1, cy + r * s1, kRollRimOut);
            b.vertex(cx + ri * c1, cy + ri * s1, kRollRimIn);
        }
        const double px = box.width() / set.width;
        for (int k = 0; k < 120; ++k) {  // a mark every 3 degrees, a long one every 30
            const double a = angle + 2 * kPi * k / 120;
            const double len = (k % 10 == 0 ? 0.045 : 0.022) * r;
            const double x0 = cx + (r - 0.004 * r - len) * std::cos(a), y0 = cy + (r - 0.004 * r - len) * std::sin(a);
            const double x1 = cx + (r - 0.004 * r) * std::cos(a), y1 = cy + (r - 0.004 * r) * std::sin(a);
            if (!box.contains(x1, y1) && !box.contains(x0, y0)) continue;
            b.line(x0, y0, x1, y1, (k % 10 == 0 ? 3.0 : 2.0) * px, kRollMark);
        }
    }

    // The web as a ribbon through the nodes, one quad per bond in the bond's strain colour.
    void web(Batch2D& b, const Snapshot& s, double half_thickness) {
        const int n = s.nodes;
        std::vector<double> nx(n), ny(n);
        for (int i = 0; i < n; ++i) {
            double sx = 0, sy = 0;
            for (int j : {i - 1, i}) {
                if (j < 0 || j + 1 >= n) continue;
                const double dx = s.x_m[j + 1] - s.x_m[j], dy = s.y_m[j + 1] - s.y_m[j], l = std::hypot(dx, dy);
                sx += -dy / l, sy += dx / l;
            }
            const double l = std::hypot(sx, sy);
            nx[i] = sx / l, ny[i] = sy / l;
        }
        for (int j = 0; j + 1 < n; ++j) {
            const double h = half_thickness;
            b.quad(s.x_m[j] + h * nx[j], s.y_m[j] + h * ny[j], s.x_m[j + 1] + h * nx[j + 1], s.y_m[j + 1] + h * ny[j + 1],
                   s.x_m[j + 1] - h * nx[j + 1], s.y_m[j + 1] - h * ny[j + 1], s.x_m[j] - h * nx[j], s.y_m[j] - h * ny[j],
                   strain_color(s.strain[j]));
        }
    }

    void colour_bar(Batch2D& b, std::vector<GlyphQuadVertex>& text) {
        const double W = set.width, H = set.height;
        const double bw = std::round(H * 0.025), x0 = W - std::round(W * 0.05) - bw, y0 = std::round(H * 0.22),
                     y1 = std::round(H * 0.72);
        b.rect(x0 - 3, y0 - 3, x0 + bw + 3, y1 + 3, kPanel);
        const int steps = 128;
        for (int i = 0; i < steps; ++i) {
            const double u0 = static_cast<double>(i) / steps, u1 = static_cast<double>(i + 1) / steps;
            b.rect(x0, y1 - u1 * (y1 - y0), x0 + bw, y1 - u0 * (y1 - y0), to_color(cmap.at(0.5 * (u0 + u1))));
        }
        const float c[4] = {kText.r, kText.g, kText.b, 1.0f};
        for (int k = 0; k <= 4; ++k) {
            const double u = k / 4.0, y = y1 - u * (y1 - y0);
            const double strain = set.strain_min + u * (set.strain_max - set.strain_min);
            b.line(x0 - 6, y, x0, y, 1.5, kText);
            const std::string label = fixed(100 * strain, 1) + "%";
            font_small.layout(label, static_cast<float>(x0 - 10 - font_small.measure(label)),
                              static_cast<float>(y + 0.35 * font_small.ascender()), c, text);
        }
        if (set.break_strain >= set.strain_min && set.break_strain <= set.strain_max) {
            const double y = y1 - normalized(set.break_strain, set.strain_min, set.strain_max) * (y1 - y0);
            b.line(x0 - 2, y, x0 + bw + 8, y, 3, kBreak);
        }
        const std::string title = "bond strain";
        font_small.layout(title, static_cast<float>(x0 + bw / 2 - font_small.measure(title) / 2),
                          static_cast<float>(y0 - 12), c, text);
    }

    void hud(Batch2D& b, std::vector<GlyphQuadVertex>& text, std::vector<GlyphQuadVertex>& title_text,
             const Snapshot& s) {
        const float c[4] = {kText.r, kText.g, kText.b, 1.0f};
        const double pad = std::round(set.height * 0.03);
        const std::vector<std::string> lines = {
            "t = " + fixed(s.t_s, 6) + " s",
            "εT = " + fixed(100 * s.eps_T, 3) + " %",
            "εmax = " + fixed(100 * s.eps_max, 3) + " %",
            "φ1 = " + fixed(s.phi1_deg, 2) + "°",
            "nodes = " + std::to_string(s.nodes),
        };
        double width = font_title.measure(set.title);
        for (const auto& l : lines) width = std::max(width, static_cast<double>(font.measure(l)));
        const double lh = font.line_height();
        b.rect(pad, pad, pad + width + 2 * pad * 0.6,
               pad + font_title.line_height() + lh * lines.size() + pad * 0.8, kPanel);
        double y = pad + pad * 0.4 + font_title.ascender();
        font_title.layout(set.title, static_cast<float>(pad + pad * 0.6), static_cast<float>(y), c, title_text);
        y += font_title.line_height() * 0.3 + lh;
        for (const auto& l : lines) {
            font.layout(l, static_cast<float>(pad + pad * 0.6), static_cast<float>(y), c, text);
            y += lh;
        }
    }

    void inset_plot(Batch2D& b, std::vector<GlyphQuadVertex>& text, const std::vector<std::pair<double, double>>& h) {
        if (h.size() < 2) return;
        const double W = set.width, H = set.height, pad = std::round(H * 0.03);
        const double pw = std::round(W * 0.26), ph = std::round(H * 0.22);
        const double x0 = pad, y1 = H - pad, x1 = x0 + pw, y0 = y1 - ph;
        b.rect(x0, y0, x1, y1, kPanel);
        const double ix0 = x0 + 0.14 * pw, ix1 = x1 - 0.04 * pw, iy0 = y0 + 0.16 * ph, iy1 = y1 - 0.16 * ph;
        const double t0 = h.front().first, t1 = std::max(h.back().first, t0 + 1e-9);
        double e_hi = set.break_strain * 1.1;
        for (const auto& p : h) e_hi = std::max(e_hi, p.second);
        const double e_lo = 0.0;
        auto X = [&](double t) { return ix0 + (t - t0) / (t1 - t0) * (ix1 - ix0); };
        auto Y = [&](double e) { return iy1 - (std::clamp(e, e_lo, e_hi) - e_lo) / (e_hi - e_lo) * (iy1 - iy0); };
        b.line(ix0, iy1, ix1, iy1, 1.0, kAnnotation);
        b.line(ix0, iy0, ix0, iy1, 1.0, kAnnotation);
        for (double x = ix0; x < ix1; x += 12) b.line(x, Y(set.break_strain), std::min(x + 7, ix1), Y(set.break_strain), 1.5, kBreak);
        // Decimate to about two points per pixel column.
        const std::size_t stride = std::max<std::size_t>(1, h.size() / static_cast<std::size_t>(2 * (ix1 - ix0)));
        for (std::size_t i = stride; i < h.size(); i += stride)
            b.line(X(h[i - stride].first), Y(h[i - stride].second), X(h[i].first), Y(h[i].second), 2.0,
                   to_color(cmap.at(0.75)));
        const float c[4] = {kText.r, kText.g, kText.b, 1.0f};
        font_small.layout("εT(t)", static_cast<float>(ix0 + 6), static_cast<float>(y0 + 0.13 * ph), c, text);
        const std::string top = fixed(100 * e_hi, 1) + "%";
        font_small.layout(top, static_cast<float>(ix0 - 4 - font_small.measure(top)), static_cast<float>(iy0 + 5), c, text);
        font_small.layout("0%", static_cast<float>(ix0 - 4 - font_small.measure("0%")), static_cast<float>(iy1 + 5), c, text);
        const std::string ts = fixed(t1, 3) + " s";
        font_small.layout(ts, static_cast<float>(ix1 - font_small.measure(ts)), static_cast<float>(y1 - 0.03 * ph), c, text);
    }

    void side_view(const FrameInput& in) {
        const Snapshot& s = *in.web;
        const ViewBox box = view_box(s);
        const double px = box.width() / set.width;
        const glm::mat4 world = glm::ortho(box.x0, box.x1, box.y0, box.y1);
        Batch2D w;
        // Painter's order, no depth test; cleared to the rolls' inside colour when the background
        // is painted around them.
        const bool cut = cut_hidden_by_rims(px);
        gl.begin_frame(cut ? kRollInner.r : kBackground.r, cut ? kRollInner.g : kBackground.g,
                       cut ? kRollInner.b : kBackground.b, false);
        // The background and the world batch are opaque: drawn without blending, which would
        // cost a read of the target per sample and give the same bytes.
        glDisable(GL_BLEND);
        if (cut) background_outside_rolls(box, world);
        roll(w, 0.0, 0.0, geo.r1, s.roll1_angle_rad, box, !cut);
        roll(w, geo.L, 0.0, geo.r2, s.roll2_angle_rad, box, !cut);
        const double half = std::max(0.5 * geo.thickness_m * set.thickness_exaggeration, 1.5 * px);
        web(w, s, half);
        if (set.node_dots)
            for (int i = 0; i < s.nodes; ++i) w.disc(s.x_m[i], s.y_m[i], std::max(1.3 * half, 2.5 * px), kAnnotation, 16);

        // phi1: the arc from the line of centres to the release angle, outside roll 1.
        const double phi1 = s.phi1_deg * kPi / 180.0;
        const double arc_r = geo.r1 + 34 * px;
        const auto arc = phi1_arc_points(phi1, arc_r, 48);
        for (std::size_t i = 1; i < arc.size(); ++i)
            w.line(arc[i - 1].first, arc[i - 1].second, arc[i].first, arc[i].second, 2 * px, kAnnotation);
        w.line(geo.r1 + 6 * px, 0.0, geo.r1 + 44 * px, 0.0, 1.5 * px, kAnnotation);
        w.line((geo.r1 + 6 * px) * std::cos(phi1), (geo.r1 + 6 * px) * std::sin(phi1), (geo.r1 + 44 * px) * std::cos(phi1),
               (geo.r1 + 44 * px) * std::sin(phi1), 1.5 * px, kAnnotation);
        if (set.show_release_marker) {
            const double rx = geo.r1 * std::cos(phi1), ry = geo.r1 * std::sin(phi1);
            w.ring(rx, ry, 9 * px, 3 * px, kRelease);
            w.disc(rx, ry, 3 * px, kRelease, 12);
        }
        const double ax = s.x_m[s.nodes - 1], ay = s.y_m[s.nodes - 1];
        w.ring(ax, ay, 8 * px, 2.5 * px, kAttach);
        draw2d(w, world);
        glEnable(GL_BLEND);

        // Pixel-space overlay: labels, HUD, colour bar, inset.
        const glm::mat4 pixels = glm::ortho(0.0f, static_cast<float>(set.width), static_cast<float>(set.height), 0.0f);
        auto to_px = [&](double x, double y) {
            return std::pair<float, float>(static_cast<float>((x - box.x0) / px),
                                           static_cast<float>((box.y1 - y) / px));
        };
        Batch2D overlay;
        std::vector<GlyphQuadVertex> text, small, title;
        const float c[4] = {kText.r, kText.g, kText.b, 1.0f};
        const auto [lx, ly] = to_px((arc_r + 10 * px) * std::cos(0.5 * phi1), (arc_r + 10 * px) * std::sin(0.5 * phi1));
        font.layout("φ1 = " + fixed(s.phi1_deg, 2) + "°", lx + 4, ly + 0.35f * font.ascender(), c, text);
        const auto [qx, qy] = to_px(ax, ay);
        const float ca[4] = {kAttach.r, kAttach.g, kAttach.b, 1.0f};
        font_small.layout("attach", qx - font_small.measure("attach") - 14, qy + 4, ca, small);
        if (set.show_release_marker) {
            const auto [rx, ry] = to_px(geo.r1 * std::cos(phi1), geo.r1 * std::sin(phi1));
            font_small.layout("release", rx - font_small.measure("release") - 14, ry + 4, c, small);
        }
        colour_bar(overlay, small);
        hud(overlay, text, title, s);
        if (set.inset_plot && in.eps_T_history) inset_plot(overlay, small, *in.eps_T_history);
        draw2d(overlay, pixels);
        draw_text(text, 0, pixels);
        draw_text(small, 1, pixels);
        draw_text(title, 2, pixels);
    }

    // Teaching view: a section of the web's width as a sheet between two cylinders.
    void perspective_view(const FrameInput& in) {
        const Snapshot& s = *in.web;
        const ViewBox box = view_box(s);
        const float cx = static_cast<float>(0.5 * (box.x0 + box.x1)), cy = static_cast<float>(0.5 * (box.y0 + box.y1));
        const float span = static_cast<float>(box.height());
        const float half_w = std::min(static_cast<float>(0.5 * geo.width_m), 0.5f * span);
        const glm::mat4 proj = glm::perspective(glm::radians(30.0f), static_cast<float>(set.width) / set.height, 0.05f, 50.0f);
        const glm::vec3 eye = glm::vec3(cx, cy, 0.0f) + 2.2f * (span + half_w) * glm::normalize(glm::vec3(0.85f, 0.3f, 1.0f));
        const glm::mat4 view = glm::lookAt(eye, glm::vec3(cx, cy, 0.0f), glm::vec3(0, 1, 0));
        Batch3D b;
        // Cutaway at mid-width: the rolls fill the back half (z < 0) and end in a cross-section at
        // z = 0, so the front half of the sheet, which the rolls would hide, stays in view.
        auto cylinder = [&](float ccx, float r, double angle) {
            const int seg = 720;
            const Color cap{0.50f, 0.53f, 0.58f};
            for (int i = 0; i < seg; ++i) {
                const float a0 = 2 * kPi * i / seg, a1 = 2 * kPi * (i + 1) / seg;
                const glm::vec3 n0(std::cos(a0), std::sin(a0), 0), n1(std::cos(a1), std::sin(a1), 0);
                const glm::vec3 p0(ccx + r * n0.x, r * n0.y, 0), p1(ccx + r * n1.x, r * n1.y, 0);
                const glm::vec3 z(0, 0, half_w);
                // Stripes turning with the roll make its rotation visible.
                const double rel = std::fmod(std::fmod(0.5 * (a0 + a1) - angle, 2 * kPi) + 2 * kPi, 2 * kPi);
                const bool stripe = std::fmod(rel, 2 * kPi / 24) < 2 * kPi / 24 * 0.18;
                const Color col = stripe ? Color{0.30f, 0.32f, 0.36f} : Color{0.62f, 0.66f, 0.72f};
                b.quad(p0 - z, p1 - z, p1, p0, n0, n1, n1, n0, col);
                const glm::vec3 c(ccx, 0, 0), nz(0, 0, 1);
                b.vertex(c, nz, cap), b.vertex(p0, nz, cap), b.vertex(p1, nz, cap);
            }
        };
        cylinder(0.0f, static_cast<float>(geo.r1), s.roll1_angle_rad);
        cylinder(static_cast<float>(geo.L), static_cast<float>(geo.r2), s.roll2_angle_rad);
        for (int j = 0; j + 1 < s.nodes; ++j) {
            const glm::vec3 a(s.x_m[j], s.y_m[j], 0), c2(s.x_m[j + 1], s.y_m[j + 1], 0);
            const glm::vec3 d = c2 - a;
            // Lifted off the roll surfaces by a hair so the sheet is not hidden where it touches them.
            const glm::vec3 n = glm::normalize(glm::vec3(-d.y, d.x, 0));
            const glm::vec3 lift = n * (0.002f * span), z(0, 0, half_w);
            b.quad(a + lift - z, c2 + lift - z, c2 + lift + z, a + lift + z, n, n, n, n, strain_color(s.strain[j]));
        }
        glEnable(GL_DEPTH_TEST);
        draw3d(b, proj * view);
        glDisable(GL_DEPTH_TEST);
        const glm::mat4 pixels = glm::ortho(0.0f, static_cast<float>(set.width), static_cast<float>(set.height), 0.0f);
        Batch2D overlay;
        std::vector<GlyphQuadVertex> text, small, title;
        colour_bar(overlay, small);
        hud(overlay, text, title, s);
        const float c[4] = {kText.r, kText.g, kText.b, 1.0f};
        if (set.part_labels) {
            const glm::mat4 pv = proj * view;
            const auto to_px = [&](glm::vec3 p) {
                const glm::vec4 q = pv * glm::vec4(p, 1.0f);
                return glm::vec2((q.x / q.w * 0.5f + 0.5f) * set.width, (0.5f - q.y / q.w * 0.5f) * set.height);
            };
            const auto label = [&](const std::string& t, glm::vec3 at, float dx, float dy) {
                const glm::vec2 p = to_px(at);
                overlay.line(p.x, p.y, p.x + dx, p.y + dy, 1.5, kAnnotation);
                const float x = dx < 0 ? p.x + dx - font.measure(t) - 4 : p.x + dx + 4;
                font.layout(t, x, p.y + dy + 0.35f * font.ascender(), c, text);
            };
            const float r1 = static_cast<float>(geo.r1), L = static_cast<float>(geo.L);
            const double phi1 = s.phi1_deg * kPi / 180.0;
            const float h = static_cast<float>(0.12 * set.height);
            // The rolls' names at the centres of their cut faces, which are always in view.
            label("roll 1, surface speed v1", glm::vec3(0, 0, 0), -0.2f * h, -0.5f * h);
            label("roll 2, v2 = v1 (1 + draw)", glm::vec3(L, 0, 0), -0.3f * h, -1.6f * h);
            label("release point (adhesion lets go)",
                  glm::vec3(r1 * std::cos(phi1), r1 * std::sin(phi1), half_w), -0.5f * h, 0.9f * h);
            label("attach point", glm::vec3(s.x_m[s.nodes - 1], s.y_m[s.nodes - 1], half_w), 0.4f * h, 0.9f * h);
            const int mid = s.nodes / 2;
            label("free web: the open draw, stretched ~3 %", glm::vec3(s.x_m[mid], s.y_m[mid], half_w), 1.6f * h, 0.2f * h);
        }
        const std::string note = "3D cutaway: " + fixed(2 * half_w, 2) + " m of the " + fixed(geo.width_m, 1) + " m web width";
        font_small.layout(note, static_cast<float>(set.width - font_small.measure(note) - 0.03 * set.height),
                          static_cast<float>(set.height - 0.03 * set.height), c, small);
        if (set.inset_plot && in.eps_T_history) inset_plot(overlay, small, *in.eps_T_history);
        draw2d(overlay, pixels);
        draw_text(text, 0, pixels);
        draw_text(small, 1, pixels);
        draw_text(title, 2, pixels);
    }
};

Renderer::Renderer(const RenderGeometry& geometry, const RenderSettings& settings)
    : impl_(std::make_unique<Impl>(geometry, settings)) {}

Renderer::~Renderer() = default;

Image Renderer::render(const FrameInput& frame) {
    // The side view clears the frame itself (its clear colour depends on the view).
    if (impl_->set.view == ViewKind::side) {
        impl_->side_view(frame);
    } else {
        impl_->gl.begin_frame(kBackground.r, kBackground.g, kBackground.b, true);
        impl_->perspective_view(frame);
    }
    return impl_->gl.end_frame();
}

}  // namespace opendraw
