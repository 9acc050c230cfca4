#include "render/overlays.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace opendraw::render {

namespace {

const float kTextRgba[4] = {kText.r, kText.g, kText.b, 1.0f};

void colour_bar(OverlayCanvas& o) {
    Batch2D& b = o.lines;
    std::vector<GlyphQuadVertex>& text = o.small;
    const RenderSettings& set = o.set;
    const double W = set.width, H = set.height;
    // Below the zoom inset when there is one.
    const double shift = set.zoom_inset_m > 0 && set.view == ViewKind::side ? std::round(H * 0.25) : 0.0;
    const double bw = std::round(H * 0.025), x0 = W - std::round(W * 0.05) - bw, y0 = std::round(H * 0.22) + shift,
                 y1 = std::round(H * 0.72) + shift;
    b.rect(x0 - 3, y0 - 3, x0 + bw + 3, y1 + 3, kPanel);
    const int steps = 128;
    for (int i = 0; i < steps; ++i) {
        const double u0 = static_cast<double>(i) / steps, u1 = static_cast<double>(i + 1) / steps;
        b.rect(x0, y1 - u1 * (y1 - y0), x0 + bw, y1 - u0 * (y1 - y0), to_color(o.cmap.at(0.5 * (u0 + u1))));
    }
    const float c[4] = {kText.r, kText.g, kText.b, 1.0f};
    for (int k = 0; k <= 4; ++k) {
        const double u = k / 4.0, y = y1 - u * (y1 - y0);
        const double strain = set.strain_min + u * (set.strain_max - set.strain_min);
        b.line(x0 - 6, y, x0, y, 1.5, kText);
        const std::string label = fixed(100 * strain, 1) + "%";
        o.font_small.layout(label, static_cast<float>(x0 - 10 - o.font_small.measure(label)),
                          static_cast<float>(y + 0.35 * o.font_small.ascender()), c, text);
    }
    if (set.break_strain >= set.strain_min && set.break_strain <= set.strain_max) {
        const double y = y1 - normalized(set.break_strain, set.strain_min, set.strain_max) * (y1 - y0);
        b.line(x0 - 2, y, x0 + bw + 8, y, 3, kBreak);
    }
    const std::string title = "bond strain";
    // Centred over the bar, but inside the frame (a narrow view, such as a movie plot's pane).
    const double title_w = o.font_small.measure(title);
    o.font_small.layout(title, static_cast<float>(std::min(x0 + bw / 2 - title_w / 2, W - 4 - title_w)),
                      static_cast<float>(y0 - 12), c, text);
}

void hud(OverlayCanvas& o) {
    Batch2D& b = o.lines;
    std::vector<GlyphQuadVertex>&text = o.text, &title_text = o.title;
    const Snapshot& s = *o.in.web;
    const RenderSettings& set = o.set;
    const float c[4] = {kText.r, kText.g, kText.b, 1.0f};
    const double pad = std::round(set.height * 0.03);
    std::vector<std::string> lines = {
        "t = " + fixed(s.t_s, 6) + " s",
        "εT = " + fixed(100 * s.eps_T, 3) + " %",
        "εmax = " + fixed(100 * s.eps_max, 3) + " %",
        "φ1 = " + fixed(s.phi1_deg, 2) + "°",
        "nodes = " + std::to_string(s.nodes),
    };
    if (o.in.playback_rate > 0) lines.push_back("playback " + playback_label(o.in.playback_rate));
    double width = o.font_title.measure(set.title);
    for (const auto& l : lines) width = std::max(width, static_cast<double>(o.font.measure(l)));
    const double lh = o.font.line_height();
    b.rect(pad, pad, pad + width + 2 * pad * 0.6,
           pad + o.font_title.line_height() + lh * lines.size() + pad * 0.8, kPanel);
    double y = pad + pad * 0.4 + o.font_title.ascender();
    o.font_title.layout(set.title, static_cast<float>(pad + pad * 0.6), static_cast<float>(y), c, title_text);
    y += o.font_title.line_height() * 0.3 + lh;
    for (const auto& l : lines) {
        o.font.layout(l, static_cast<float>(pad + pad * 0.6), static_cast<float>(y), c, text);
        y += lh;
    }
}

void inset_plot(OverlayCanvas& o) {
    Batch2D& b = o.lines;
    std::vector<GlyphQuadVertex>& text = o.small;
    const std::vector<std::pair<double, double>>& h = *o.in.eps_T_history;
    const RenderSettings& set = o.set;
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
               to_color(o.cmap.at(0.75)));
    const float c[4] = {kText.r, kText.g, kText.b, 1.0f};
    o.font_small.layout("εT(t)", static_cast<float>(ix0 + 6), static_cast<float>(y0 + 0.13 * ph), c, text);
    const std::string top = fixed(100 * e_hi, 1) + "%";
    o.font_small.layout(top, static_cast<float>(ix0 - 4 - o.font_small.measure(top)), static_cast<float>(iy0 + 5), c, text);
    o.font_small.layout("0%", static_cast<float>(ix0 - 4 - o.font_small.measure("0%")), static_cast<float>(iy1 + 5), c, text);
    const std::string ts = fixed(t1, 3) + " s";
    o.font_small.layout(ts, static_cast<float>(ix1 - o.font_small.measure(ts)), static_cast<float>(y1 - 0.03 * ph), c, text);
}

// Side view: the phi1 value beside its arc.
void phi1_label(OverlayCanvas& o) {
    const Snapshot& s = *o.in.web;
    const double px = o.metres_per_px, phi1 = s.phi1_deg * kPi / 180.0;
    const double r = phi1_arc_radius(o.geo, px) + 10 * px;
    const auto [lx, ly] = o.to_px(r * std::cos(0.5 * phi1), r * std::sin(0.5 * phi1), 0.0);
    o.font.layout("φ1 = " + fixed(s.phi1_deg, 2) + "°", lx + 4, ly + 0.35f * o.font.ascender(), kTextRgba, o.text);
}

// Side view: names beside the attach and release rings.
void attach_label(OverlayCanvas& o) {
    const Snapshot& s = *o.in.web;
    const auto [qx, qy] = o.to_px(s.x_m[s.nodes - 1], s.y_m[s.nodes - 1], 0.0);
    const float ca[4] = {kAttach.r, kAttach.g, kAttach.b, 1.0f};
    o.font_small.layout("attach", qx - o.font_small.measure("attach") - 14, qy + 4, ca, o.small);
}

void release_label(OverlayCanvas& o) {
    const double phi1 = o.in.web->phi1_deg * kPi / 180.0;
    const auto [rx, ry] = o.to_px(o.geo.r1 * std::cos(phi1), o.geo.r1 * std::sin(phi1), 0.0);
    o.font_small.layout("release", rx - o.font_small.measure("release") - 14, ry + 4, kTextRgba, o.small);
}

// 3D view: the parts' names on leader lines, for teaching pictures.
void part_labels(OverlayCanvas& o) {
    const Snapshot& s = *o.in.web;
    const auto label = [&](const std::string& t, double x, double y, double z, float dx, float dy) {
        const auto [px, py] = o.to_px(x, y, z);
        o.lines.line(px, py, px + dx, py + dy, 1.5, kAnnotation);
        const float lx = dx < 0 ? px + dx - o.font.measure(t) - 4 : px + dx + 4;
        o.font.layout(t, lx, py + dy + 0.35f * o.font.ascender(), kTextRgba, o.text);
    };
    const float r1 = static_cast<float>(o.geo.r1), L = static_cast<float>(o.geo.L), half_w = o.half_width_m;
    const double phi1 = s.phi1_deg * kPi / 180.0;
    const float h = static_cast<float>(0.12 * o.set.height);
    // The rolls' names at the centres of their cut faces, which are always in view.
    label("roll 1, surface speed v1", 0, 0, 0, -0.2f * h, -0.5f * h);
    label("roll 2, v2 = v1 (1 + draw)", L, 0, 0, -0.3f * h, -1.6f * h);
    label("release point (adhesion lets go)", r1 * std::cos(phi1), r1 * std::sin(phi1), half_w, -0.5f * h, 0.9f * h);
    label("attach point", s.x_m[s.nodes - 1], s.y_m[s.nodes - 1], half_w, 0.4f * h, 0.9f * h);
    const int mid = s.nodes / 2;
    label("free web: the open draw, stretched ~3 %", s.x_m[mid], s.y_m[mid], half_w, 1.6f * h, 0.2f * h);
}

// 3D view: how much of the web's width the section shows, and that the rolls are see-through.
void section_note(OverlayCanvas& o) {
    const RenderSettings& set = o.set;
    const std::string note = "3D section: " + fixed(2 * o.half_width_m, 2) + " m of the " + fixed(o.geo.width_m, 1) +
                             " m web width, rolls drawn see-through";
    o.font_small.layout(note, static_cast<float>(set.width - o.font_small.measure(note) - 0.03 * set.height),
                        static_cast<float>(set.height - 0.03 * set.height), kTextRgba, o.small);
}

// The captions shown at the frame's time, in the scene's order.
std::vector<const TimedCaption*> active_captions(const OverlayCanvas& o) {
    std::vector<const TimedCaption*> out;
    const double t = o.in.web->t_s;
    for (const TimedCaption& c : o.set.captions)
        if (t >= c.from_s && t < c.to_s) out.push_back(&c);
    return out;
}

// Words into lines no wider than `width` pixels (a word wider than that gets a line of its own).
std::vector<std::string> wrap(const FontAtlas& font, const std::string& text, float width) {
    std::vector<std::string> lines;
    std::string line, word;
    auto flush_word = [&] {
        if (word.empty()) return;
        const std::string candidate = line.empty() ? word : line + " " + word;
        if (!line.empty() && font.measure(candidate) > width) lines.push_back(line), line = word;
        else line = candidate;
        word.clear();
    };
    for (const char ch : text) {
        if (ch == ' ') flush_word();
        else word += ch;
    }
    flush_word();
    if (!line.empty()) lines.push_back(line);
    return lines;
}

// The captions of the moment, at the top between the HUD and the frame's right edge (or the zoom
// inset): the web runs down the middle of the side view to the attach point at the bottom, and the
// release point sits below the top tenth of the frame. The HUD's width is taken from its title and
// its widest line's template, so that the captions do not move with the values.
void captions(OverlayCanvas& o) {
    const RenderSettings& set = o.set;
    const double W = set.width, H = set.height, pad = std::round(H * 0.03), inner = 0.6 * pad;
    const double hud_w = std::max({static_cast<double>(o.font_title.measure(set.title)),
                                   static_cast<double>(o.font.measure("εmax = 00.000 %")),
                                   o.in.playback_rate > 0 ? o.font.measure("playback 1/000 real time") : 0.0});
    const double left = pad + hud_w + 2 * pad * 0.6 + pad;
    const double right = set.zoom_inset_m > 0 && set.view == ViewKind::side ? zoom_inset_rect(set).x0 - pad : W - pad;
    std::vector<std::string> lines;
    for (const TimedCaption* c : active_captions(o))
        for (std::string& l : wrap(o.font, c->text, static_cast<float>(right - left - 2 * inner))) lines.push_back(std::move(l));
    double width = 0;
    for (const std::string& l : lines) width = std::max(width, static_cast<double>(o.font.measure(l)));
    const double lh = o.font.line_height();
    const double box_w = width + 2 * inner, box_h = lh * lines.size() + 2 * inner;
    const double x0 = std::round(0.5 * (left + right - box_w)), y0 = pad;
    o.lines.rect(x0, y0, x0 + box_w, y0 + box_h, kPanel);
    double y = y0 + inner + o.font.ascender();
    for (const std::string& l : lines) {
        const double x = std::round(x0 + 0.5 * (box_w - o.font.measure(l)));
        o.font.layout(l, static_cast<float>(x), static_cast<float>(y), kTextRgba, o.text);
        y += lh;
    }
}

// Side view: the zoom inset's frame and what it shows, with its magnification.
void zoom_inset_frame(OverlayCanvas& o) {
    const PixelRect r = zoom_inset_rect(o.set);
    const double w = 2.0;
    o.lines.rect(r.x0 - w, r.y0 - w, r.x1 + w, r.y0, kAnnotation);
    o.lines.rect(r.x0 - w, r.y1, r.x1 + w, r.y1 + w, kAnnotation);
    o.lines.rect(r.x0 - w, r.y0, r.x0, r.y1, kAnnotation);
    o.lines.rect(r.x1, r.y0, r.x1 + w, r.y1, kAnnotation);
    const double zoom = o.metres_per_px / (o.set.zoom_inset_m / (r.x1 - r.x0));
    const std::string label = "release point " + fixed(zoom, zoom < 10 ? 1 : 0) + "x, " +
                              fixed(1000 * o.set.zoom_inset_m, 0) + " mm";
    o.lines.rect(r.x0, r.y1 - o.font_small.line_height() - 6, r.x0 + o.font_small.measure(label) + 10, r.y1, kPanel);
    o.font_small.layout(label, static_cast<float>(r.x0 + 5), static_cast<float>(r.y1 - 6), kTextRgba, o.small);
}

// An arrow in pixels from (x0, y0) to (x1, y1), its head a tenth of the frame's height at most.
void arrow(Batch2D& b, double x0, double y0, double x1, double y1, double width, const Color& c) {
    const double dx = x1 - x0, dy = y1 - y0, len = std::hypot(dx, dy);
    if (len < 1e-6) return;
    const double ux = dx / len, uy = dy / len, head = std::min(4.0 * width, 0.5 * len);
    const double bx = x1 - head * ux, by = y1 - head * uy;
    b.line(x0, y0, bx, by, width, c);
    b.tri(x1, y1, bx - 0.6 * head * uy, by + 0.6 * head * ux, bx + 0.6 * head * uy, by - 0.6 * head * ux, c);
}

// Side view, P14 at node 0 as a tug of war, both arrows to one scale: the normal force pulling the
// node off roll 1 (outwards, with the centrifugal term) against the adhesion limit W_a'W holding it
// (inwards, a fixed 14 % of the frame's height). The node lets go when the pull outgrows the hold.
void force_arrows(OverlayCanvas& o) {
    const Snapshot& s = *o.in.web;
    const double limit = s.roll1_adhesion_limit_N;
    if (!(limit > 0) || !std::isfinite(limit)) return;
    const double H = o.set.height, px_per_N = 0.14 * H / limit, w = std::max(2.0, 0.004 * H);
    const double phi0 = s.node0_polar_deg * kPi / 180.0;
    const auto [x, y] = o.to_px(s.x_m[0], s.y_m[0], 0.0);
    const double nx = std::cos(phi0), ny = -std::sin(phi0);  // outward normal, pixel y down
    const double pull = std::clamp(s.roll1_normal_force_N, -1.5 * limit, 1.5 * limit) * px_per_N;
    arrow(o.lines, x, y, x - nx * 0.14 * H, y - ny * 0.14 * H, w, kHold);
    arrow(o.lines, x, y, x + nx * pull, y + ny * pull, w, kPull);
    const float hold_c[4] = {kHold.r, kHold.g, kHold.b, 1.0f}, pull_c[4] = {kPull.r, kPull.g, kPull.b, 1.0f};
    const std::string hold_text = "adhesion limit Wa'W = " + fixed(limit, 1) + " N";
    const std::string pull_text = "pull F_n = " + fixed(s.roll1_normal_force_N, 1) + " N";
    const float gap = static_cast<float>(0.012 * H);
    // Labels beyond the arrows' tips, on the side of the tip away from the node.
    const auto place = [&](const std::string& t, double tx, double ty, double dirx, const float* c) {
        const float lx = dirx < 0 ? static_cast<float>(tx) - o.font_small.measure(t) - gap : static_cast<float>(tx) + gap;
        o.font_small.layout(t, lx, static_cast<float>(ty) + 0.35f * o.font_small.ascender(), c, o.small);
    };
    place(hold_text, x - nx * 0.14 * H, y - ny * 0.14 * H, -nx, hold_c);
    place(pull_text, x + nx * std::max(pull, 0.02 * H), y + ny * std::max(pull, 0.02 * H), nx, pull_c);
}

// The gauge beside the HUD's bottom-left corner: how far node 0's pull has filled its adhesion
// limit; at 100 % it releases.
void release_gauge(OverlayCanvas& o) {
    const Snapshot& s = *o.in.web;
    const double limit = s.roll1_adhesion_limit_N;
    if (!(limit > 0) || !std::isfinite(limit)) return;
    const double W = o.set.width, H = o.set.height, pad = std::round(H * 0.03);
    const double gw = std::round(W * 0.26), gh = std::round(H * 0.035);
    const double x0 = pad, y1 = H - pad - o.font_small.line_height() * 2.2, y0 = y1 - gh;
    const double fill = std::clamp(s.roll1_normal_force_N / limit, 0.0, 1.0);
    o.lines.rect(x0 - 4, y0 - o.font_small.line_height() - 8, x0 + gw + 4, H - pad + 4, kPanel);
    o.lines.rect(x0, y0, x0 + gw, y1, kRollInner);
    o.lines.rect(x0, y0, x0 + fill * gw, y1, kPull);
    o.lines.line(x0 + gw, y0 - 4, x0 + gw, y1 + 4, 2.0, kHold);
    const std::string head = "node 0: pull / adhesion limit = " + fixed(100 * s.roll1_normal_force_N / limit, 0) + " %";
    o.font_small.layout(head, static_cast<float>(x0), static_cast<float>(y0 - 6), kTextRgba, o.small);
    o.font_small.layout("it lets go at 100 % (P14)", static_cast<float>(x0), static_cast<float>(y1 + o.font_small.line_height()),
                        kTextRgba, o.small);
}

// Side view: arrows at eight free nodes of their speed above roll 1's surface speed v1, to one
// scale (v2 - v1 is 80 % of the arrows' spacing along the web, so that they do not overlap), beside
// the web: the draw accelerates the web from v1 to v2 along the span, and that stretches it.
void velocity_arrows(OverlayCanvas& o) {
    const Snapshot& s = *o.in.web;
    const double dv_draw = s.v2_m_per_s - s.v1_m_per_s;
    if (!(dv_draw > 0) || s.nodes < 3) return;
    constexpr int kArrows = 8;
    const double H = o.set.height, w = std::max(1.5, 0.003 * H), side = 0.025 * H;
    const double spacing_px = s.web_length_m / o.metres_per_px / kArrows, px_per_mps = 0.8 * spacing_px / dv_draw;
    for (int a = 0; a < kArrows; ++a) {
        // The node nearest the middle of the a-th eighth of the web's length.
        const double target = (a + 0.5) / kArrows * s.web_length_m;
        int i = 1;
        for (int j = 1; j + 1 < s.nodes; ++j)
            if (std::abs(s.arc_m[j] - target) < std::abs(s.arc_m[i] - target)) i = j;
        const double vx = s.vx_m_per_s[i], vy = s.vy_m_per_s[i], speed = std::hypot(vx, vy);
        if (!(speed > 0)) continue;
        const double ux = vx / speed, uy = -vy / speed;  // pixel y down
        const auto [x, y] = o.to_px(s.x_m[i], s.y_m[i], 0.0);
        // Beside the web, on its left as it travels.
        const double bx = x + side * uy, by = y - side * ux, len = (speed - s.v1_m_per_s) * px_per_mps;
        arrow(o.lines, bx, by, bx + ux * len, by + uy * len, w, kHold);
    }
    const std::string legend =
        "arrows: speed above roll 1's v1; v2 - v1 = " + fixed(dv_draw, 2) + " m/s is " + fixed(0.8 * spacing_px, 0) + " px";
    const double pad = std::round(H * 0.03);
    const float lw = o.font_small.measure(legend);
    const float x = static_cast<float>(std::round(0.5 * (o.set.width - lw))), y = static_cast<float>(H - pad);
    o.lines.rect(x - 6, y - o.font_small.ascender() - 6, x + lw + 6, y + 6, kPanel);
    const float c[4] = {kHold.r, kHold.g, kHold.b, 1.0f};
    o.font_small.layout(legend, x, y, c, o.small);
}

bool always(const OverlayCanvas&) { return true; }

}  // namespace

std::string playback_label(double rate) {
    char buf[48];
    if (std::abs(rate - 1.0) < 1e-9) return "real time";
    if (rate < 1.0) std::snprintf(buf, sizeof buf, "1/%.3g real time", 1.0 / rate);
    else std::snprintf(buf, sizeof buf, "%.3gx real time", rate);
    return buf;
}

// The one list: each view draws its entries in this order.
const std::vector<Overlay>& overlays() {
    static const std::vector<Overlay> list = {
        {"phi1_label", true, false, always, phi1_label},
        {"attach_label", true, false, always, attach_label},
        // The force arrows' labels take the release label's place beside the ring.
        {"release_label", true, false, [](const OverlayCanvas& o) { return o.set.show_release_marker && !o.set.force_arrows; },
         release_label},
        {"colour_bar", true, true, always, colour_bar},
        {"hud", true, true, always, hud},
        {"part_labels", false, true, [](const OverlayCanvas& o) { return o.set.part_labels; }, part_labels},
        {"section_note", false, true, always, section_note},
        {"inset_plot", true, true,
         [](const OverlayCanvas& o) { return o.set.inset_plot && o.in.eps_T_history != nullptr; }, inset_plot},
        {"force_arrows", true, false, [](const OverlayCanvas& o) { return o.set.force_arrows; }, force_arrows},
        {"release_gauge", true, false, [](const OverlayCanvas& o) { return o.set.force_arrows; }, release_gauge},
        {"velocity_arrows", true, false, [](const OverlayCanvas& o) { return o.set.velocity_arrows; }, velocity_arrows},
        {"zoom_inset_frame", true, false, [](const OverlayCanvas& o) { return o.set.zoom_inset_m > 0; }, zoom_inset_frame},
        {"captions", true, true, [](const OverlayCanvas& o) { return !active_captions(o).empty(); }, captions},
    };
    return list;
}

void draw_overlays(ViewKind view, OverlayCanvas& canvas) {
    for (const Overlay& o : overlays())
        if ((view == ViewKind::side ? o.side : o.three_d) && o.shown(canvas)) o.draw(canvas);
}

}  // namespace opendraw::render
