#include "render/gl_context.hpp"

// gl.hpp first: osmesa.h pulls in GL/gl.h, which must see GL_GLEXT_PROTOTYPES.
#include "render/gl.hpp"

#include <GL/osmesa.h>

#include <bit>
#include <cstring>
#include <stdexcept>
#include <string>

#include "render/shader_sources.hpp"

namespace opendraw {

GlContext::GlContext(int width, int height, int samples) : width_(width), height_(height), samples_(samples) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 4,
                           OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_) throw std::runtime_error("OSMesa: cannot create an OpenGL 4.5 core context");
    // OSMesa wants a default framebuffer; we draw into our own FBOs, so a small one will do.
    osmesa_buffer_.assign(16 * 16 * 4, 0);
    if (!OSMesaMakeCurrent(context_, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, 16, 16))
        throw std::runtime_error("OSMesa: cannot make the context current");
    if (!glGetString(GL_VERSION)) throw std::runtime_error("OpenGL: no version string (is libGL linked?)");

    glGenRenderbuffers(1, &msaa_color_);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_color_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_, height_);
    glGenRenderbuffers(1, &msaa_depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, width_, height_);
    glGenFramebuffers(1, &msaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("OpenGL: the " + std::to_string(samples_) + "x MSAA framebuffer is incomplete");

    glGenRenderbuffers(1, &resolve_color_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
    glGenFramebuffers(1, &resolve_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("OpenGL: the resolve framebuffer is incomplete");
    readback_.resize(static_cast<std::size_t>(width_) * height_ * 4);
}

GlContext::~GlContext() {
    if (!context_) return;
    make_current();
    glDeleteFramebuffers(1, &msaa_fbo_);
    glDeleteFramebuffers(1, &resolve_fbo_);
    glDeleteRenderbuffers(1, &msaa_color_);
    glDeleteRenderbuffers(1, &msaa_depth_);
    glDeleteRenderbuffers(1, &resolve_color_);
    OSMesaDestroyContext(context_);
}

// Several contexts (movie and snapshot sizes) may live on one thread.
void GlContext::make_current() { OSMesaMakeCurrent(context_, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, 16, 16); }

void GlContext::begin_frame(float r, float g, float b, bool depth) {
    make_current();
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glViewport(0, 0, width_, height_);
    glClearColor(r, g, b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | (depth ? GL_DEPTH_BUFFER_BIT : 0));
}

Image GlContext::end_frame() {
    static_assert(std::endian::native == std::endian::little);  // the read-back copy's word layout
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
    // RGBA: llvmpipe's own layout, a copy (GL_RGB takes a converting path about 15x slower).
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, readback_.data());
    Image img(width_, height_);
    for (int y = 0; y < height_; ++y) {
        const std::uint8_t* src = readback_.data() + static_cast<std::size_t>(height_ - 1 - y) * width_ * 4;
        std::uint8_t* dst = img.pixel(0, y);
        // Four pixels as three words, the alpha bytes shifted out (a byte loop took about 2.5 ms of
        // a 1280x720 frame, as long as the resolve). Little-endian words: RGBA is R | G << 8 | ....
        int x = 0;
        for (; x + 4 <= width_; x += 4) {
            std::uint32_t p[4], w[3];
            std::memcpy(p, src + 4 * x, 16);
            w[0] = (p[0] & 0xFFFFFFu) | (p[1] << 24);
            w[1] = ((p[1] >> 8) & 0xFFFFu) | (p[2] << 16);
            w[2] = ((p[2] >> 16) & 0xFFu) | (p[3] << 8);
            std::memcpy(dst + 3 * x, w, 12);
        }
        for (; x < width_; ++x) std::memcpy(dst + 3 * x, src + 4 * x, 3);
    }
    return img;
}

namespace {

unsigned compile(GLenum kind, const char* name) {
    const char* src = shader_source(name);
    if (!src) throw std::runtime_error(std::string("shader not embedded: ") + name);
    const GLuint s = glCreateShader(kind);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("shader ") + name + ": " + log);
    }
    return s;
}

}  // namespace

unsigned build_program(const char* vertex_name, const char* fragment_name) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_name), fs = compile(GL_FRAGMENT_SHADER, fragment_name);
    const GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("program ") + vertex_name + "+" + fragment_name + ": " + log);
    }
    return p;
}

}  // namespace opendraw
