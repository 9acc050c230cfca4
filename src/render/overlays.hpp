// What the renderer draws over a view in pixel space: labels, the HUD, the colour bar, the inset
// plot. One list (overlays.cpp) names each overlay, the views it belongs to and when it shows;
// both views walk it in its order.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "render/draw_batch.hpp"
#include "render/font.hpp"
#include "render/renderer.hpp"

namespace opendraw::render {

// Everything an overlay reads, and the batches it appends to (drawn after the walk: lines, then
// text in the normal, small and title fonts).
struct OverlayCanvas {
    const RenderGeometry& geo;
    const RenderSettings& set;
    const Colormap& cmap;
    const FontAtlas& font;
    const FontAtlas& font_small;
    const FontAtlas& font_title;
    const FrameInput& in;
    // World point (m) to pixel (x right, y down); the side view ignores z.
    std::function<std::pair<float, float>(double x, double y, double z)> to_px;
    double metres_per_px = 0;  // side view: the world's scale
    float half_width_m = 0;    // 3D view: half the width of web shown in the section
    Batch2D lines;
    std::vector<GlyphQuadVertex> text, small, title;
};

struct Overlay {
    std::string_view name;
    bool side, three_d;                         // the views it belongs to
    bool (*shown)(const OverlayCanvas&);         // the scene's switch, or what it needs to draw
    void (*draw)(OverlayCanvas&);
};

const std::vector<Overlay>& overlays();

// Draws every overlay of `view` that shows, in the list's order.
void draw_overlays(ViewKind view, OverlayCanvas& canvas);

// A rectangle of the frame in pixels (x right, y down), [x0, x1) x [y0, y1).
struct PixelRect {
    int x0, y0, x1, y1;
};

// Where the zoom inset (picture in picture) goes: the top-right corner, 0.36 of the frame's height
// at 4:3; the colour bar moves below it.
inline PixelRect zoom_inset_rect(const RenderSettings& set) {
    const int pad = static_cast<int>(std::lround(set.height * 0.03));
    const int h = static_cast<int>(std::lround(set.height * 0.36)), w = h * 4 / 3;
    return {set.width - pad - w, pad, set.width - pad, pad + h};
}

// The HUD's "1/200 real time", "2x real time" or "real time" for a movie's playback rate in
// simulated seconds per second of video.
std::string playback_label(double sim_seconds_per_video_second);

// The radius of the phi1 arc about roll 1 in the side view, shared by the arc and its label.
inline double phi1_arc_radius(const RenderGeometry& geo, double metres_per_px) { return geo.r1 + 34 * metres_per_px; }

}  // namespace opendraw::render
