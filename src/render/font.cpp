#include "render/font.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace opendraw {

std::u32string decode_utf8(const std::string& s) {
    std::u32string out;
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : 4;
        char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1f) : len == 3 ? (c & 0x0f) : (c & 0x07);
        for (int k = 1; k < len && i + k < s.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3f);
        out.push_back(cp);
        i += len;
    }
    return out;
}

std::string FontAtlas::default_font_path() {
    for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"})
        if (std::filesystem::exists(p)) return p;
    throw std::runtime_error("font DejaVuSans.ttf not found (Debian package fonts-dejavu-core)");
}

FontAtlas::FontAtlas(const std::string& path, int pixel_size) {
    FT_Library lib;
    if (FT_Init_FreeType(&lib)) throw std::runtime_error("FreeType: cannot initialise");
    FT_Face face;
    if (FT_New_Face(lib, path.c_str(), 0, &face)) {
        FT_Done_FreeType(lib);
        throw std::runtime_error(path + ": cannot load font");
    }
    FT_Set_Pixel_Sizes(face, 0, pixel_size);
    line_height_ = static_cast<int>(face->size->metrics.height >> 6);
    ascender_ = static_cast<int>(face->size->metrics.ascender >> 6);

    std::vector<char32_t> codes;
    for (char32_t c = 32; c < 127; ++c) codes.push_back(c);
    for (char32_t c : {U'φ', U'ε', U'°', U'²', U'×', U'·', U'−', U'ν', U'Δ', U'µ', U'≤', U'≥', U'₁', U'₂', U'ₜ'})
        codes.push_back(c);

    // Shelf packing into a fixed-width atlas; rows grow as needed.
    struct Bitmap {
        char32_t code;
        Glyph g;
        std::vector<std::uint8_t> pixels;
    };
    std::vector<Bitmap> bitmaps;
    for (char32_t code : codes) {
        if (FT_Load_Char(face, code, FT_LOAD_RENDER)) continue;
        const FT_GlyphSlot s = face->glyph;
        Bitmap b{code, {static_cast<int>(s->bitmap.width), static_cast<int>(s->bitmap.rows), s->bitmap_left,
                        s->bitmap_top, static_cast<float>(s->advance.x) / 64.0f, 0, 0, 0, 0}, {}};
        for (unsigned row = 0; row < s->bitmap.rows; ++row)
            b.pixels.insert(b.pixels.end(), s->bitmap.buffer + row * s->bitmap.pitch,
                            s->bitmap.buffer + row * s->bitmap.pitch + s->bitmap.width);
        bitmaps.push_back(std::move(b));
    }
    FT_Done_Face(face);
    FT_Done_FreeType(lib);

    int x = 1, y = 1, row_h = 0;
    std::vector<std::pair<int, int>> at;
    for (const Bitmap& b : bitmaps) {
        if (x + b.g.w + 1 > atlas_w_) x = 1, y += row_h + 1, row_h = 0;
        at.emplace_back(x, y);
        x += b.g.w + 1;
        row_h = std::max(row_h, b.g.h);
    }
    atlas_h_ = y + row_h + 1;
    atlas_.assign(static_cast<std::size_t>(atlas_w_) * atlas_h_, 0);
    for (std::size_t i = 0; i < bitmaps.size(); ++i) {
        Bitmap& b = bitmaps[i];
        const auto [bx, by] = at[i];
        for (int r = 0; r < b.g.h; ++r)
            std::copy_n(b.pixels.data() + r * b.g.w, b.g.w, atlas_.data() + (by + r) * atlas_w_ + bx);
        b.g.u0 = static_cast<float>(bx) / atlas_w_;
        b.g.v0 = static_cast<float>(by) / atlas_h_;
        b.g.u1 = static_cast<float>(bx + b.g.w) / atlas_w_;
        b.g.v1 = static_cast<float>(by + b.g.h) / atlas_h_;
        glyphs_[b.code] = b.g;
    }
}

float FontAtlas::layout(const std::string& utf8, float x, float y, const float c[4],
                        std::vector<GlyphQuadVertex>& out) const {
    const float start = x;
    for (char32_t code : decode_utf8(utf8)) {
        auto it = glyphs_.find(code);
        if (it == glyphs_.end()) it = glyphs_.find(U'?');
        const Glyph& g = it->second;
        // Whole-pixel glyph origins keep small text crisp.
        const float gx = std::round(x) + g.left, gy = std::round(y) - g.top;
        const float gx1 = gx + g.w, gy1 = gy + g.h;
        const GlyphQuadVertex v00{gx, gy, g.u0, g.v0, c[0], c[1], c[2], c[3]};
        const GlyphQuadVertex v10{gx1, gy, g.u1, g.v0, c[0], c[1], c[2], c[3]};
        const GlyphQuadVertex v01{gx, gy1, g.u0, g.v1, c[0], c[1], c[2], c[3]};
        const GlyphQuadVertex v11{gx1, gy1, g.u1, g.v1, c[0], c[1], c[2], c[3]};
        if (g.w > 0 && g.h > 0) out.insert(out.end(), {v00, v10, v11, v00, v11, v01});
        x += g.advance;
    }
    return x - start;
}

float FontAtlas::measure(const std::string& utf8) const {
    float w = 0;
    for (char32_t code : decode_utf8(utf8)) {
        auto it = glyphs_.find(code);
        if (it == glyphs_.end()) it = glyphs_.find(U'?');
        w += it->second.advance;
    }
    return w;
}

}  // namespace opendraw
