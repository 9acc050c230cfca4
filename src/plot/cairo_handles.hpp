// Owning handles for Cairo objects (internal to src/plot).
#pragma once

#include <cairo.h>

#include <memory>

namespace opendraw::plot {

struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
    void operator()(cairo_t* cr) const { cairo_destroy(cr); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

// A context on any surface, with unhinted font metrics: text then measures the same in pt on the
// layout's scratch surface, the SVG surface and the scaled PNG surface, so layout and drawing agree.
Context make_context(cairo_surface_t* surface);

// A context on a 1×1 scratch surface for measuring text before anything is drawn.
Context measuring_context();

}  // namespace opendraw::plot
