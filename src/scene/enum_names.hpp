// The words a scene file uses for the enums that other modules name too (the summary, the
// movie's plot panels): one table each, which the loader reads and the writers print from.
#pragma once

#include <string_view>
#include <utility>

#include "scene/scene.hpp"

namespace opendraw {

inline constexpr std::pair<std::string_view, IntegratorKind> kIntegratorNames[] = {
    {"richardson_euler", IntegratorKind::richardson_euler}, {"seulex", IntegratorKind::seulex}, {"gbs", IntegratorKind::gbs},
    {"rkc", IntegratorKind::rkc}, {"dop853", IntegratorKind::dop853}, {"rodas", IntegratorKind::rodas}};

inline constexpr std::pair<std::string_view, TakeUp> kTakeUpNames[] = {{"any_node", TakeUp::any_node},
                                                                       {"last_node", TakeUp::last_node}};

// The timeseries columns a movie's plot panels may show, by their column names.
inline constexpr std::pair<std::string_view, PanelQuantity> kPanelQuantityNames[] = {
    {"eps_T", PanelQuantity::eps_T},           {"eps_max", PanelQuantity::eps_max},
    {"phi1_deg", PanelQuantity::phi1_deg},     {"takeoff_deg", PanelQuantity::takeoff_deg},
    {"web_length_m", PanelQuantity::web_length_m}, {"nodes", PanelQuantity::nodes}};

// The word for `value` in `table`; "unknown" for a value the table lacks.
template <class Enum, std::size_t N>
constexpr std::string_view name_of(const std::pair<std::string_view, Enum> (&table)[N], Enum value) {
    for (const auto& [word, v] : table)
        if (v == value) return word;
    return "unknown";
}

}  // namespace opendraw
