// Text from a real font: FreeType rasterises DejaVu Sans (Debian's fonts-dejavu-core) into a
// one-channel atlas; text is laid out as textured quads in pixel coordinates.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace opendraw {

struct GlyphQuadVertex {
    float x, y, u, v, r, g, b, a;
};

class FontAtlas {
public:
    // pixel_size: nominal em height in pixels. Throws if the font file cannot be loaded.
    FontAtlas(const std::string& font_path, int pixel_size);

    // Appends two triangles per glyph; (x, y) is the left end of the baseline, y grows downwards.
    // Returns the advance (text width) in pixels.
    float layout(const std::string& utf8, float x, float y, const float rgba[4], std::vector<GlyphQuadVertex>& out) const;
    float measure(const std::string& utf8) const;
    int line_height() const { return line_height_; }
    int ascender() const { return ascender_; }

    int atlas_width() const { return atlas_w_; }
    int atlas_height() const { return atlas_h_; }
    const std::vector<std::uint8_t>& atlas() const { return atlas_; }

    static std::string default_font_path();

private:
    struct Glyph {
        int w, h, left, top;
        float advance;
        float u0, v0, u1, v1;
    };
    std::map<char32_t, Glyph> glyphs_;
    std::vector<std::uint8_t> atlas_;
    int atlas_w_ = 1024, atlas_h_ = 0, line_height_ = 0, ascender_ = 0;
};

std::u32string decode_utf8(const std::string& s);

}  // namespace opendraw
