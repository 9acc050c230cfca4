// Text with the mini markup "_{sub}" and "^{sup}" (internal to src/plot): measured and drawn with
// Cairo's toy font API, DejaVu Sans through fontconfig.
#pragma once

#include <cairo.h>

#include <string>
#include <vector>

namespace opendraw::plot {

struct Font {
    double size_pt;
    bool bold = false;
};

enum class HAlign { left, centre, right };
// top / middle / bottom refer to the text's ink box (cap height and descender, including any
// super- and subscripts), baseline to the main line's baseline.
enum class VAlign { baseline, top, middle, bottom };

struct TextExtent {
    double width;    // advance width
    double ascent;   // above the baseline, including superscripts
    double descent;  // below the baseline, including subscripts
    double height() const { return ascent + descent; }
};

TextExtent measure_text(cairo_t* cr, const std::string& markup, Font font);

// Draws at (x, y) in the current user space, in the current source colour.
void draw_text(cairo_t* cr, const std::string& markup, Font font, double x, double y, HAlign h, VAlign v);

// Breaks text into lines no wider than width at spaces (never inside a markup group); "\n" forces a
// break. A single word wider than width gets a line of its own.
std::vector<std::string> wrap_text(cairo_t* cr, const std::string& markup, Font font, double width);

}  // namespace opendraw::plot
