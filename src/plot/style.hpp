// The figures' look in one place (internal to src/plot): sizes in pt, greys, fonts.
#pragma once

#include "plot/plot.hpp"
#include "plot/text.hpp"

namespace opendraw::plot::style {

inline constexpr Font kLabelFont{10};
inline constexpr Font kTitleFont{10, true};
inline constexpr Font kTickFont{8.5};
inline constexpr Font kLegendFont{8.5};
inline constexpr Font kCaptionFont{9};
inline constexpr Font kNoteFont{7.5};  // reference-line labels and map annotations

inline constexpr double kMargin = 6;            // figure edge to the outermost text
inline constexpr double kTickLength = 3.5;      // major; minor ticks are 60 % of it
inline constexpr double kTickGap = 2.5;         // tick mark to tick label
inline constexpr double kLabelGap = 5;          // tick labels to axis label, title to frame
inline constexpr double kCaptionGap = 8;        // bottom axis label to caption
inline constexpr double kCaptionLeading = 1.3;  // line pitch in font sizes

inline constexpr double kSwatch = 9;         // map legend colour square
inline constexpr double kSwatchGap = 5;      // swatch to its label
inline constexpr double kMapLegendGap = 12;  // map frame to its legend
inline constexpr double kMapLegendPitch = 14;

inline constexpr double kFrameWidth = 0.8;
inline constexpr double kGridWidth = 0.5;
inline constexpr double kReferenceWidth = 0.9;
inline constexpr Rgb kText{0.1, 0.1, 0.1};
inline constexpr Rgb kFrame{0.15, 0.15, 0.15};
inline constexpr Rgb kGrid{0.88, 0.88, 0.88};
inline constexpr Rgb kReference{0.45, 0.45, 0.45};
inline constexpr Rgb kReferenceText{0.3, 0.3, 0.3};
inline constexpr Rgb kLegendBorder{0.75, 0.75, 0.75};
inline constexpr Rgb kNoData{0.9, 0.9, 0.9};

inline void set_colour(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

}  // namespace opendraw::plot::style
