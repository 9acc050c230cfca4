// The plot column of a composite movie frame (outputs.movie.layout): the timeseries columns the
// scene names, each up to the frame's instant, with a cursor at it, the perturbations' windows
// shaded and the break strain marked, drawn with the report figures' Cairo code.
#pragma once

#include <cstddef>
#include <vector>

#include "encode/image.hpp"
#include "observe/snapshot.hpp"
#include "plot/plot.hpp"
#include "scene/scene.hpp"

namespace opendraw {

// One timeseries sample of the quantities a panel can show.
struct SampleRow {
    double t_s = 0, eps_T = 0, eps_max = 0, phi1_deg = 0, takeoff_deg = 0, web_length_m = 0, nodes = 0;
    static SampleRow of(const Snapshot& s);
    double value(PanelQuantity q) const;
    template <class Ar>
    void fields(Ar& ar) {
        ar(t_s), ar(eps_T), ar(eps_max), ar(phi1_deg), ar(takeoff_deg), ar(web_length_m), ar(nodes);
    }
};

// The column for the frame at t_s from the first `count` rows, width_px x height_px.
Image movie_panels(const Scene& scene, const std::vector<SampleRow>& rows, std::size_t count, double t_s, int width_px,
                   int height_px);

// A figure rasterised at `scale` pixels per pt to exactly width_px x height_px: the pt sizes
// round, so it is cropped or padded (white) to the size a movie frame has room for.
Image figure_image_sized(const plot::Figure& fig, double scale, int width_px, int height_px);

// The frame: the view (left) and the panels (right) side by side; both of the frame's height.
Image side_by_side(const Image& left, const Image& right);

}  // namespace opendraw
