// A headless OpenGL 4.5 core context (OSMesa on llvmpipe) with a 4x MSAA framebuffer object that
// is resolved by a blit and read back as an RGB image.
#pragma once

#include <cstdint>
#include <vector>

#include "encode/image.hpp"

typedef struct osmesa_context* OSMesaContext;

namespace opendraw {

class GlContext {
public:
    GlContext(int width, int height, int samples);
    ~GlContext();
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    void make_current();
    // Make current, bind the MSAA target, clear its colour (and its depth if the frame uses it).
    void begin_frame(float r, float g, float b, bool depth = true);
    Image end_frame();                            // resolve, read back, flip to top-down rows
    int width() const { return width_; }
    int height() const { return height_; }

private:
    int width_, height_, samples_;
    OSMesaContext context_ = nullptr;
    std::vector<std::uint8_t> osmesa_buffer_;
    unsigned msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0, resolve_fbo_ = 0, resolve_color_ = 0;
    std::vector<std::uint8_t> readback_;
};

// Compiles and links a program from two embedded shaders; throws with the GLSL log on failure.
unsigned build_program(const char* vertex_name, const char* fragment_name);

}  // namespace opendraw
