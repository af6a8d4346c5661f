// Chapter 12's tessellation figure (tessellation_plot_lab.hpp): a dot per level on each of the two
// lines, a name per level, the exact sphere's time and the threshold marked; an error of 0 has
// no place on a log scale and is left out rather than drawn at minus infinity.
#include <doctest/doctest.h>

#include <string>

#include "chapters/12_triangles/tessellation_plot_lab.hpp"

using namespace raystep;

namespace {

int occurrences(const std::string& text, const std::string& what)
{
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

TessellationCurve curve()
{
    TessellationCurve c{40.0, 1.0, {}};
    double rmse = 40.0;
    for (int level = 0; level <= 5; ++level, rmse /= 2.0)
        c.points.push_back({level, 20 << (2 * level), 45.0 + 10.0 * level, rmse, rmse / 3.0});
    return c;
}

}  // namespace

TEST_CASE("tessellation plot: two lines of a dot per level, each level named, both marks")
{
    const std::string svg = tessellation_svg(curve());
    CHECK(svg.rfind("<svg ", 0) == 0);
    CHECK(svg.find("</svg>") != std::string::npos);
    CHECK(occurrences(svg, "<polyline") == 2);
    CHECK(occurrences(svg, "<circle") == 2 * 6 + 2);  // the dots and the legend's two
    for (const char* name : {"L0 (20)", "L3 (1,280)", "L5 (20,480)"})
        CHECK_MESSAGE(svg.find(name) != std::string::npos, name);
    CHECK(svg.find("exact sphere, ~40 ms") != std::string::npos);
    CHECK(svg.find("1 level: the verdict") != std::string::npos);
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg.find("inf") == std::string::npos);
}

TEST_CASE("tessellation plot: an error of 0 is left out, not drawn at minus infinity")
{
    TessellationCurve c = curve();
    c.points.back().sphere_rmse = 0.0;
    c.points.back().whole_rmse = 0.0;
    const std::string svg = tessellation_svg(c);
    CHECK(occurrences(svg, "<circle") == 2 * 5 + 2);
    CHECK(svg.find("L5 (") == std::string::npos);
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg.find("inf") == std::string::npos);
}
