// The figure of docs/10-fast.md's "Glass": at each depth, the share of a
// packet's 16 lanes that hold a ray, had every primary packet kept its own rays (grey), and
// with the rays of a band regrouped (blue), from one frame's LaneTally.
#pragma once

#include <cstddef>
#include <string>

#include "chapters/10_fast/band_scratch.hpp"
#include "common/image/svg.hpp"

namespace raystep::fast {

inline std::string lanes_figure_svg(const LaneTally& lanes)
{
    std::size_t depths = 1;  // the deepest depth traced, at least 1
    while (depths + 1 < lanes.packets.size() && lanes.packets[depths + 1] > 0) ++depths;
    const double left = 58, top = 40, width = 560, height = 200;
    Svg svg(static_cast<int>(left + width + 20), static_cast<int>(top + height + 66), 13);
    svg.title("Lanes live at each depth: kept in their own packets against regrouped");
    svg.text("lanes live in a packet, at each depth of the glass scene", {{"x", left}, {"y", 22}});
    auto y_at = [&](double share) { return top + height * (1.0 - share); };
    for (int percent = 0; percent <= 100; percent += 25) {
        const double y = y_at(percent / 100.0);
        svg.element("line",
                    {{"x1", left}, {"x2", left + width}, {"y1", y}, {"y2", y}, {"stroke", "#ddd"}});
        svg.text(std::to_string(percent) + " %",
                 {{"x", left - 8}, {"y", y + 4}, {"text-anchor", "end"}});
    }
    const double slot = width / static_cast<double>(depths);
    for (std::size_t d = 1; d <= depths; ++d) {
        const double x = left + slot * static_cast<double>(d - 1);
        const double kept = lanes.occupancy(static_cast<int>(d), false),
                     regrouped = lanes.occupancy(static_cast<int>(d));
        svg.element("rect", {{"x", x + slot * 0.12},
                             {"y", y_at(kept)},
                             {"width", slot * 0.36},
                             {"height", height * kept},
                             {"fill", "#aaa"}});
        svg.element("rect", {{"x", x + slot * 0.5},
                             {"y", y_at(regrouped)},
                             {"width", slot * 0.36},
                             {"height", height * regrouped},
                             {"fill", "#3b6fb6"}});
        svg.text(std::to_string(d),
                 {{"x", x + slot * 0.5}, {"y", top + height + 16}, {"text-anchor", "middle"}});
    }
    svg.text("depth (bounces after the primary ray)",
             {{"x", left + width / 2}, {"y", top + height + 34}, {"text-anchor", "middle"}});
    const double legend = top + height + 52;
    svg.element("rect",
                {{"x", left}, {"y", legend - 10}, {"width", 12}, {"height", 12}, {"fill", "#aaa"}});
    svg.text("each primary packet keeps its own rays", {{"x", left + 18}, {"y", legend}});
    svg.element("rect", {{"x", left + 300},
                         {"y", legend - 10},
                         {"width", 12},
                         {"height", 12},
                         {"fill", "#3b6fb6"}});
    svg.text("a band's rays regrouped", {{"x", left + 318}, {"y", legend}});
    return svg.finish();
}

}  // namespace raystep::fast
