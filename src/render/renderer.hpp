// Draws one frame of the open draw: the rolls with moving surface marks, the web as a ribbon
// coloured by bond strain, the release and attach points, the phi1 arc, a colour bar, a HUD and
// an inset plot of eps_T(t). It receives snapshots only and never calls into the physics.
#pragma once

#include "render/view_kind.hpp"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "encode/image.hpp"
#include "observe/snapshot.hpp"
#include "render/camera.hpp"
#include "render/colormap.hpp"

namespace opendraw {

struct RenderGeometry {
    double L = 1.38, r1 = 0.675, r2 = 0.675;  // roll centres at (0,0) and (L,0)
    double thickness_m = 1e-4, width_m = 8.6;
};


// Text over the frames whose simulated time t has from_s <= t < to_s.
struct TimedCaption {
    double from_s = 0.0, to_s = 0.0;
    std::string text;
};

struct RenderSettings {
    int width = 1280, height = 720, msaa = 4;
    ViewKind view = ViewKind::side;
    std::string colormap = "viridis";
    double strain_min = 0.0, strain_max = 0.04;  // fixed colour range
    double break_strain = 0.04;                  // bonds above it are highlighted
    double thickness_exaggeration = 40.0;        // ribbon thickness = T times this
    bool node_dots = false;
    bool inset_plot = true;
    bool show_release_marker = true;
    bool part_labels = false;  // names of the parts (rolls, release, attach, free web): teaching pictures
    std::optional<ViewBox> zoom_box;  // world box to show instead of the automatic framing
    double zoom_inset_m = 0;          // side view: a picture in picture this wide (m) around the release point; 0: none
    bool force_arrows = false;        // side view: P14 at node 0 as two arrows and a gauge
    bool velocity_arrows = false;     // side view: the free nodes' speed above v1 as arrows
    std::string title;
    std::vector<TimedCaption> captions;
};

struct FrameInput {
    const Snapshot* web = nullptr;
    const std::vector<std::pair<double, double>>* eps_T_history = nullptr;  // (t, eps_T) so far, may be null
    double playback_rate = 0;  // a movie's simulated seconds per second of video here, shown in the HUD; 0: none
};

class Renderer {
public:
    Renderer(const RenderGeometry& geometry, const RenderSettings& settings);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    Image render(const FrameInput& frame);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Geometry of the phi1 annotation: an arc about roll 1's centre from the line of centres (0)
// to phi1, at radius `radius`, as `segments + 1` points.
std::vector<std::pair<double, double>> phi1_arc_points(double phi1_rad, double radius, int segments);

}  // namespace opendraw
