#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <initializer_list>
#include <numbers>

#include "render/draw_batch.hpp"
#include "render/font.hpp"
#include "render/gl.hpp"
#include "render/gl_context.hpp"
#include "render/overlays.hpp"

namespace opendraw {

using namespace render;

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
    void roll(Batch2D& b, double cx, double cy, double r, double angle, const ViewBox& box, double px, bool paint_inside) {
        const double band = kRimBand * r;
        const double ri = r - band;
        // The interior needs no fine edge: the rim band is drawn over it. A 64-gon around the
        // circle of radius ri reaches at most 0.12 % of ri past it, well inside the band.
        constexpr int kInteriorSegments = 64;
        if (paint_inside) b.disc(cx, cy, ri / std::cos(kPi / kInteriorSegments) + 1e-4 * r, kRollInner, kInteriorSegments);
        // The rim band's chords stay within a sixteenth of a pixel of the circle (a quarter of the
        // MSAA samples' spacing), so the polygon draws as the circle would; only the part near the
        // view is generated.
        const int segments = std::clamp(static_cast<int>(std::ceil(kPi / std::acos(1.0 - px / 16.0 / r))), 64, 8192);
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

    // Pixel-space overlays over the view just drawn (src/render/overlays.cpp), then their batches.
    void overlay(OverlayCanvas& canvas) {
        draw_overlays(set.view, canvas);
        const glm::mat4 pixels = glm::ortho(0.0f, static_cast<float>(set.width), static_cast<float>(set.height), 0.0f);
        draw2d(canvas.lines, pixels);
        draw_text(canvas.text, 0, pixels);
        draw_text(canvas.small, 1, pixels);
        draw_text(canvas.title, 2, pixels);
    }

    OverlayCanvas canvas(const FrameInput& in) {
        return OverlayCanvas{geo, set, cmap, font, font_small, font_title, in, {}, 0, 0, {}, {}, {}, {}};
    }

    // The side view's world (rolls, web, markers) over `box`, at px metres per pixel of the
    // current viewport; `cut`: the frame is cleared to the rolls' inside colour and the background
    // is painted around them. The web is drawn `thickness_scale` times its exaggerated thickness
    // (a zoom keeps the main view's width in pixels).
    void side_world(const Snapshot& s, const ViewBox& box, double px, bool cut, double thickness_scale = 1.0) {
        const glm::mat4 world = glm::ortho(box.x0, box.x1, box.y0, box.y1);
        Batch2D w;
        // The background and the world batch are opaque: drawn without blending, which would
        // cost a read of the target per sample and give the same bytes.
        glDisable(GL_BLEND);
        if (cut) background_outside_rolls(box, world);
        roll(w, 0.0, 0.0, geo.r1, s.roll1_angle_rad, box, px, !cut);
        roll(w, geo.L, 0.0, geo.r2, s.roll2_angle_rad, box, px, !cut);
        const double half = std::max(0.5 * geo.thickness_m * set.thickness_exaggeration * thickness_scale, 1.5 * px);
        web(w, s, half);
        if (set.node_dots)
            for (int i = 0; i < s.nodes; ++i) w.disc(s.x_m[i], s.y_m[i], std::max(1.3 * half, 2.5 * px), kAnnotation, 16);

        // phi1: the arc from the line of centres to the release angle, outside roll 1.
        const double phi1 = s.phi1_deg * kPi / 180.0;
        const double arc_r = phi1_arc_radius(geo, px);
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
    }

    void side_view(const FrameInput& in) {
        const Snapshot& s = *in.web;
        const ViewBox box = view_box(s);
        const double px = box.width() / set.width;
        // Painter's order, no depth test; cleared to the rolls' inside colour when the background
        // is painted around them.
        const bool cut = cut_hidden_by_rims(px);
        gl.begin_frame(cut ? kRollInner.r : kBackground.r, cut ? kRollInner.g : kBackground.g,
                       cut ? kRollInner.b : kBackground.b, false);
        side_world(s, box, px, cut);
        if (set.zoom_inset_m > 0) {
            // Picture in picture: the same world around the release point, in a viewport of its own.
            const PixelRect r = zoom_inset_rect(set);
            const int gl_y = set.height - r.y1;  // GL counts rows from the bottom
            glEnable(GL_SCISSOR_TEST);
            glScissor(r.x0, gl_y, r.x1 - r.x0, r.y1 - r.y0);
            glViewport(r.x0, gl_y, r.x1 - r.x0, r.y1 - r.y0);
            glClearColor(kBackground.r, kBackground.g, kBackground.b, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            const double phi1 = s.phi1_deg * kPi / 180.0;
            const double cx = geo.r1 * std::cos(phi1), cy = geo.r1 * std::sin(phi1);
            const double half_w = 0.5 * set.zoom_inset_m, half_h = half_w * (r.y1 - r.y0) / (r.x1 - r.x0);
            const double px_inset = set.zoom_inset_m / (r.x1 - r.x0);
            side_world(s, ViewBox{cx - half_w, cy - half_h, cx + half_w, cy + half_h}, px_inset, false, px_inset / px);
            glViewport(0, 0, set.width, set.height);
            glDisable(GL_SCISSOR_TEST);
        }

        OverlayCanvas c = canvas(in);
        c.metres_per_px = px;
        c.to_px = [&](double x, double y, double) {
            return std::pair<float, float>(static_cast<float>((x - box.x0) / px), static_cast<float>((box.y1 - y) / px));
        };
        overlay(c);
    }

    // Teaching view: a section of the web's width as a sheet between two translucent cylinders,
    // seen from above the nip and to one side, so that the free span between the rolls, its width
    // and its strain colours show through them.
    void perspective_view(const FrameInput& in) {
        const Snapshot& s = *in.web;
        const ViewBox box = view_box(s);
        const float cx = static_cast<float>(0.5 * (box.x0 + box.x1)), cy = static_cast<float>(0.5 * (box.y0 + box.y1));
        const float span = static_cast<float>(box.height());
        // Three times the free span's framing across: wide enough to read as a sheet.
        const float half_w = std::min(static_cast<float>(0.5 * geo.width_m), 1.5f * span);
        const glm::mat4 proj = glm::perspective(glm::radians(30.0f), static_cast<float>(set.width) / set.height, 0.05f, 50.0f);
        const glm::vec3 eye = glm::vec3(cx, cy, 0.0f) + 2.4f * (span + half_w) * glm::normalize(glm::vec3(0.35f, 0.3f, 1.0f));
        const glm::mat4 view = glm::lookAt(eye, glm::vec3(cx, cy, 0.0f), glm::vec3(0, 1, 0));
        // The sheet, opaque, lifted off the roll surfaces by a hair where it touches them.
        Batch3D sheet;
        for (int j = 0; j + 1 < s.nodes; ++j) {
            const glm::vec3 a(s.x_m[j], s.y_m[j], 0), c2(s.x_m[j + 1], s.y_m[j + 1], 0);
            const glm::vec3 d = c2 - a;
            const glm::vec3 n = glm::normalize(glm::vec3(-d.y, d.x, 0));
            const glm::vec3 lift = n * (0.002f * span), z(0, 0, half_w);
            sheet.quad(a + lift - z, c2 + lift - z, c2 + lift + z, a + lift + z, n, n, n, n, strain_color(s.strain[j]));
        }
        // The rolls over the same width, translucent: the faces turned away from the eye first,
        // then those towards it, so that the blend needs no finer sort.
        Batch3D back, front;
        auto cylinder = [&](float ccx, float r, double angle) {
            const int seg = 720;
            const glm::vec3 z(0, 0, half_w);
            for (int i = 0; i < seg; ++i) {
                const float a0 = 2 * kPi * i / seg, a1 = 2 * kPi * (i + 1) / seg;
                const glm::vec3 n0(std::cos(a0), std::sin(a0), 0), n1(std::cos(a1), std::sin(a1), 0);
                const glm::vec3 p0(ccx + r * n0.x, r * n0.y, 0), p1(ccx + r * n1.x, r * n1.y, 0);
                // Stripes turning with the roll make its rotation visible.
                const double rel = std::fmod(std::fmod(0.5 * (a0 + a1) - angle, 2 * kPi) + 2 * kPi, 2 * kPi);
                const bool stripe = std::fmod(rel, 2 * kPi / 24) < 2 * kPi / 24 * 0.18;
                const Color col = stripe ? Color{0.30f, 0.32f, 0.36f, 0.30f} : Color{0.62f, 0.66f, 0.72f, 0.16f};
                const glm::vec3 mid = 0.5f * (p0 + p1);
                Batch3D& side = glm::dot(0.5f * (n0 + n1), eye - mid) > 0 ? front : back;
                side.quad(p0 - z, p1 - z, p1 + z, p0 + z, n0, n1, n1, n0, col);
                // The end faces, fainter, with a rim line that outlines the roll.
                const Color cap{0.50f, 0.53f, 0.58f, 0.10f}, rim{0.80f, 0.83f, 0.88f, 0.9f};
                for (const float zs : {-1.0f, 1.0f}) {
                    const glm::vec3 c(ccx, 0, zs * half_w), nz(0, 0, zs), dz = zs * z;
                    Batch3D& end = zs * (eye.z - dz.z) > 0 ? front : back;
                    end.vertex(c, nz, cap), end.vertex(p0 + dz, nz, cap), end.vertex(p1 + dz, nz, cap);
                    const glm::vec3 in0 = p0 + dz - 0.006f * r * n0, in1 = p1 + dz - 0.006f * r * n1;
                    end.quad(in0, in1, p1 + dz, p0 + dz, nz, nz, nz, nz, rim);
                }
            }
        };
        cylinder(0.0f, static_cast<float>(geo.r1), s.roll1_angle_rad);
        cylinder(static_cast<float>(geo.L), static_cast<float>(geo.r2), s.roll2_angle_rad);
        glEnable(GL_DEPTH_TEST);
        draw3d(sheet, proj * view);
        glDepthMask(GL_FALSE);
        draw3d(back, proj * view);
        draw3d(front, proj * view);
        glDepthMask(GL_TRUE);
        glDisable(GL_DEPTH_TEST);
        OverlayCanvas c = canvas(in);
        c.half_width_m = half_w;
        const glm::mat4 pv = proj * view;
        c.to_px = [&](double x, double y, double z) {
            const glm::vec4 q = pv * glm::vec4(glm::vec3(x, y, z), 1.0f);
            return std::pair<float, float>((q.x / q.w * 0.5f + 0.5f) * set.width, (0.5f - q.y / q.w * 0.5f) * set.height);
        };
        overlay(c);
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
