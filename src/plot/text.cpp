#include "plot/text.hpp"

#include <algorithm>

#include "plot/cairo_handles.hpp"

namespace opendraw::plot {

namespace {

// DejaVu Sans metrics in em: capital (and digit) height, descender depth.
constexpr double kCapHeight = 0.73;
constexpr double kDescender = 0.24;
// Scripts: size factor and baseline shift in em of the enclosing text.
constexpr double kScriptScale = 0.7;
constexpr double kSuperscriptRise = 0.42;
constexpr double kSubscriptDrop = 0.2;

struct Run {
    std::string text;
    double scale;  // of the base size
    double rise;   // baseline shift in em of the base size, positive up
};

// Appends the runs of s from i up to the "}" closing the current group (or the end).
void parse(const std::string& s, std::size_t& i, double scale, double rise, bool in_group, std::vector<Run>& out) {
    std::string text;
    auto flush = [&] {
        if (!text.empty()) out.push_back({text, scale, rise});
        text.clear();
    };
    while (i < s.size()) {
        const char c = s[i];
        if ((c == '_' || c == '^') && i + 1 < s.size() && s[i + 1] == '{') {
            flush();
            i += 2;
            const double shift = (c == '^' ? kSuperscriptRise : -kSubscriptDrop) * scale;
            parse(s, i, scale * kScriptScale, rise + shift, true, out);
        } else if (c == '}' && in_group) {
            ++i;
            break;
        } else {
            text += c;
            ++i;
        }
    }
    flush();
}

std::vector<Run> runs_of(const std::string& markup) {
    std::vector<Run> runs;
    std::size_t i = 0;
    parse(markup, i, 1.0, 0.0, false, runs);
    return runs;
}

void select_font(cairo_t* cr, Font font, double scale) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           font.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, font.size_pt * scale);
}

double advance(cairo_t* cr, const Run& run, Font font) {
    select_font(cr, font, run.scale);
    cairo_text_extents_t e;
    cairo_text_extents(cr, run.text.c_str(), &e);
    return e.x_advance;
}

TextExtent measure_runs(cairo_t* cr, const std::vector<Run>& runs, Font font) {
    TextExtent t{0, 0, 0};
    for (const Run& r : runs) {
        t.width += advance(cr, r, font);
        t.ascent = std::max(t.ascent, (r.rise + r.scale * kCapHeight) * font.size_pt);
        t.descent = std::max(t.descent, (r.scale * kDescender - r.rise) * font.size_pt);
    }
    return t;
}

// Words separated by spaces outside markup groups.
std::vector<std::string> words_of(const std::string& paragraph) {
    std::vector<std::string> words;
    std::string word;
    int depth = 0;
    for (std::size_t i = 0; i < paragraph.size(); ++i) {
        const char c = paragraph[i];
        if (c == ' ' && depth == 0) {
            if (!word.empty()) words.push_back(word);
            word.clear();
            continue;
        }
        if (c == '{' && i > 0 && (paragraph[i - 1] == '_' || paragraph[i - 1] == '^')) ++depth;
        if (c == '}' && depth > 0) --depth;
        word += c;
    }
    if (!word.empty()) words.push_back(word);
    return words;
}

}  // namespace

Context make_context(cairo_surface_t* surface) {
    Context cr(cairo_create(surface));
    cairo_font_options_t* options = cairo_font_options_create();
    cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
    cairo_set_font_options(cr.get(), options);
    cairo_font_options_destroy(options);
    return cr;
}

Context measuring_context() {
    Surface scratch(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1));
    return make_context(scratch.get());  // the context keeps its own reference to the surface
}

TextExtent measure_text(cairo_t* cr, const std::string& markup, Font font) {
    return measure_runs(cr, runs_of(markup), font);
}

void draw_text(cairo_t* cr, const std::string& markup, Font font, double x, double y, HAlign h, VAlign v) {
    const std::vector<Run> runs = runs_of(markup);
    const TextExtent t = measure_runs(cr, runs, font);
    double pen = h == HAlign::left ? x : h == HAlign::centre ? x - t.width / 2 : x - t.width;
    double baseline = y;
    switch (v) {
        case VAlign::baseline: break;
        case VAlign::top: baseline = y + t.ascent; break;
        case VAlign::bottom: baseline = y - t.descent; break;
        case VAlign::middle: {
            // Centre the capitals (digits) and any scripts; descenders would pull numbers upwards.
            double drop = 0;
            for (const Run& r : runs) drop = std::max(drop, -r.rise * font.size_pt);
            baseline = y + (t.ascent - drop) / 2;
            break;
        }
    }
    for (const Run& r : runs) {
        select_font(cr, font, r.scale);
        cairo_move_to(cr, pen, baseline - r.rise * font.size_pt);
        cairo_show_text(cr, r.text.c_str());
        pen += advance(cr, r, font);
    }
    cairo_new_path(cr);  // show_text leaves the current point; later paths must not join it
}

std::vector<std::string> wrap_text(cairo_t* cr, const std::string& markup, Font font, double width) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start <= markup.size()) {
        std::size_t end = markup.find('\n', start);
        if (end == std::string::npos) end = markup.size();
        std::string line;
        for (const std::string& word : words_of(markup.substr(start, end - start))) {
            const std::string candidate = line.empty() ? word : line + " " + word;
            if (line.empty() || measure_text(cr, candidate, font).width <= width) {
                line = candidate;
            } else {
                lines.push_back(line);
                line = word;
            }
        }
        lines.push_back(line);
        start = end + 1;
    }
    return lines;
}

}  // namespace opendraw::plot
