#include "plot/plot.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <stdexcept>

#include "observe/atomic_file.hpp"
#include "plot/cairo_handles.hpp"
#include "plot/draw.hpp"
#include "plot/layout.hpp"
#include "plot/style.hpp"
#include "plot/text.hpp"

namespace opendraw::plot {

using namespace style;

namespace {

constexpr int kMaxPixels = 32767;  // Cairo's image surface limit per side

void render(cairo_t* cr, const Figure& fig, const FigureLayout& l) {
    cairo_set_source_rgb(cr, 1, 1, 1);  // the SVG gets a white page too, not a transparent one
    cairo_paint(cr);
    if (l.map) {
        draw_map(cr, *fig.map, *l.map);
    } else {
        for (std::size_t i = 0; i < fig.panels.size(); ++i) {
            const Panel& p = fig.panels[i];
            const PlotLayout& pl = l.panels[i];
            const std::vector<Rgb> colours = series_colours(p);
            const std::optional<Frame> legend = legend_box(cr, p, pl.frame);
            draw_bands(cr, p, pl);
            draw_grid(cr, pl);
            draw_reference_lines(cr, p, pl, legend);
            for (std::size_t s = 0; s < p.series.size(); ++s) draw_series(cr, p.series[s], colours[s], pl);
            draw_frame_and_ticks(cr, pl, true);
            if (legend) draw_legend(cr, p, colours, *legend);
            draw_axis_labels(cr, p.xlabel, p.ylabel, p.title, pl);
        }
    }
    set_colour(cr, kText);
    const double pitch = kCaptionLeading * kCaptionFont.size_pt;
    for (std::size_t i = 0; i < l.caption_lines.size(); ++i)
        draw_text(cr, l.caption_lines[i], kCaptionFont, kMargin, l.caption_top + i * pitch, HAlign::left, VAlign::top);
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const std::filesystem::path& file) {
    if (status != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(file.string() + ": cairo: " + cairo_status_to_string(status));
}

std::string render_svg(const Figure& fig, const FigureLayout& l, const std::filesystem::path& file) {
    std::string bytes;
    Surface surface(cairo_svg_surface_create_for_stream(append_to_string, &bytes, l.width, l.height));
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PT);
    {
        Context cr = make_context(surface.get());
        render(cr.get(), fig, l);
        check(cairo_status(cr.get()), file);
    }
    cairo_surface_finish(surface.get());  // flushes the document into bytes
    check(cairo_surface_status(surface.get()), file);
    return bytes;
}

std::string render_png(const Figure& fig, const FigureLayout& l, double scale, const std::filesystem::path& file) {
    const long w = std::lround(l.width * scale), h = std::lround(l.height * scale);
    if (!(scale > 0) || w < 1 || h < 1 || w > kMaxPixels || h > kMaxPixels)
        throw std::invalid_argument(file.string() + ": PNG size " + std::to_string(w) + "x" + std::to_string(h) +
                                    " out of range (png_scale " + std::to_string(scale) + ")");
    Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(w), static_cast<int>(h)));
    {
        Context cr = make_context(surface.get());
        cairo_scale(cr.get(), scale, scale);
        render(cr.get(), fig, l);
        check(cairo_status(cr.get()), file);
    }
    std::string bytes;
    check(cairo_surface_write_to_png_stream(surface.get(), append_to_string, &bytes), file);
    return bytes;
}

FigureLayout layout(const Figure& fig) { return layout_figure(measuring_context().get(), fig); }

const PlotLayout& plot_layout(const FigureLayout& l, int panel_index) {
    if (l.map) return l.map->plot;
    if (panel_index < 0 || panel_index >= static_cast<int>(l.panels.size()))
        throw std::out_of_range("plot: no panel " + std::to_string(panel_index));
    return l.panels[panel_index];
}

}  // namespace

Rgb palette(int i) {
    static constexpr Rgb kOkabeIto[] = {
        {0x00 / 255.0, 0x72 / 255.0, 0xB2 / 255.0},  // blue
        {0xD5 / 255.0, 0x5E / 255.0, 0x00 / 255.0},  // vermillion
        {0x00 / 255.0, 0x9E / 255.0, 0x73 / 255.0},  // bluish green
        {0xCC / 255.0, 0x79 / 255.0, 0xA7 / 255.0},  // reddish purple
        {0xE6 / 255.0, 0x9F / 255.0, 0x00 / 255.0},  // orange
        {0x56 / 255.0, 0xB4 / 255.0, 0xE9 / 255.0},  // sky blue
        {0xF0 / 255.0, 0xE4 / 255.0, 0x42 / 255.0},  // yellow
        {0.0, 0.0, 0.0},                             // black
    };
    constexpr int n = sizeof kOkabeIto / sizeof kOkabeIto[0];
    return kOkabeIto[((i % n) + n) % n];
}

void write_figure(const Figure& fig, const std::filesystem::path& stem, double png_scale) {
    const std::filesystem::path svg = stem.string() + ".svg", png = stem.string() + ".png";
    const FigureLayout l = layout(fig);
    // Both documents are complete in memory before either file is touched.
    const std::string svg_bytes = render_svg(fig, l, svg);
    const std::string png_bytes = render_png(fig, l, png_scale, png);
    write_file_atomically(svg, svg_bytes);
    write_file_atomically(png, png_bytes);
}

Image render_figure_image(const Figure& fig, double scale) {
    const FigureLayout l = layout(fig);
    const long w = std::lround(l.width * scale), h = std::lround(l.height * scale);
    if (!(scale > 0) || w < 1 || h < 1 || w > kMaxPixels || h > kMaxPixels)
        throw std::invalid_argument("plot: image size " + std::to_string(w) + "x" + std::to_string(h) + " out of range");
    Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(w), static_cast<int>(h)));
    {
        Context cr = make_context(surface.get());
        cairo_scale(cr.get(), scale, scale);
        render(cr.get(), fig, l);
        check(cairo_status(cr.get()), "(movie panels)");
    }
    cairo_surface_flush(surface.get());
    Image img(static_cast<int>(w), static_cast<int>(h));
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    for (int y = 0; y < img.height; ++y) {
        // RGB24: one native-endian 32-bit word per pixel, 0x00RRGGBB.
        const std::uint32_t* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
        std::uint8_t* out = img.pixel(0, y);
        for (int x = 0; x < img.width; ++x) {
            out[3 * x] = static_cast<std::uint8_t>(row[x] >> 16);
            out[3 * x + 1] = static_cast<std::uint8_t>(row[x] >> 8);
            out[3 * x + 2] = static_cast<std::uint8_t>(row[x]);
        }
    }
    return img;
}

double figure_height_pt(const Figure& fig) { return layout(fig).height; }

Frame plot_frame(const Figure& fig, int panel_index) { return plot_layout(layout(fig), panel_index).frame; }

std::pair<double, double> data_to_pt(const Figure& fig, int panel_index, double x, double y) {
    const FigureLayout l = layout(fig);
    const PlotLayout& p = plot_layout(l, panel_index);
    return {p.x.to_pt(x), p.y.to_pt(y)};
}

}  // namespace opendraw::plot
