// common/image/svg.hpp and the plots drawn with it: axes, ticks, and labels that cover nothing.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "chapters/03_algebraic_vs_geometric/plot_lab.hpp"
#include "common/image/svg.hpp"

using namespace raystep;

namespace {

Row scene_row(const std::string& method, const std::string& precision, double error, double ns)
{
    Row r;
    r.family = "scene";
    r.method = method;
    r.precision = precision;
    r.cases = 600;
    r.measured = 453;
    r.median_relative = error;
    r.ns_per_call = ns;
    return r;
}

// The chapter-02 scene's double points of a run in which two names were drawn over markers
// (the times of that run, the errors every run has).
std::vector<Row> crowded_rows()
{
    return {scene_row("algebraic", "double", 1.40064e-16, 15.99), scene_row("half_b", "double", 1.40064e-16, 15.25),
            scene_row("geometric", "double", 1.98534e-16, 14.76),
            scene_row("perp_discriminant", "double", 5.87487e-17, 15.66),
            scene_row("robust", "double", 4.90917e-17, 16.31), scene_row("robust_scaled", "double", 4.90917e-17, 19.52),
            scene_row("algebraic", "float", 1.16587e-07, 10.1), scene_row("half_b", "float", 1.16587e-07, 9.3),
            scene_row("geometric", "float", 1.13876e-07, 9.8), scene_row("perp_discriminant", "float", 4.75435e-08, 9.9),
            scene_row("robust", "float", 3.45829e-08, 10.8), scene_row("robust_scaled", "float", 3.45829e-08, 15.7)};
}

}  // namespace

TEST_CASE("plot: a log axis runs between the 1-2-5 ticks just outside the data")
{
    const Axis a = log_axis(0.3, 7.0, 0.0, 100.0);
    CHECK(a.lo == doctest::Approx(std::log10(0.2)));
    CHECK(a.hi == doctest::Approx(1.0));
    CHECK(a.at(0.2) == doctest::Approx(0.0));
    CHECK(a.at(10.0) == doctest::Approx(100.0));
    const std::vector<double> ticks = log_ticks(a);
    REQUIRE(ticks.size() == 6);  // 0.2 0.5 1 2 5 10
    CHECK(ticks.front() == doctest::Approx(0.2));
    CHECK(ticks.back() == doctest::Approx(10.0));
    CHECK(tick_text(0.5) == "0.5");
    CHECK(log_axis(2.0, 2.0, 0, 1).hi - log_axis(2.0, 2.0, 0, 1).lo >= 0.3);  // one value still gets an axis
}

TEST_CASE("plot: a label goes where nothing is, or nowhere")
{
    LabelSpace space({0, 0, 200, 100});
    space.block({90, 40, 110, 60});  // a marker in the middle
    const Box group{90, 40, 110, 60};
    const auto at = space.place_beside("a name", 10, group, 4);
    REQUIRE(at);
    CHECK(at->x >= 114);  // right of the marker, on its level
    const auto second = space.place_beside("a name", 10, group, 4);
    REQUIRE(second);
    CHECK(!text_box(second->x, second->y, "a name", 10).overlaps(text_box(at->x, at->y, "a name", 10)));
    LabelSpace full({0, 0, 20, 10});
    CHECK(!full.place_beside("far too long for the space", 10, {0, 0, 1, 1}, 1));
}

TEST_CASE("03's plot: no name in a large panel covers a marker, a ring or another name")
{
    const std::vector<Row> rows = crowded_rows();
    const plot::Panel panel{70.0, 130.0, 440.0, 280.0, 40.0, 1.3};  // the scene panel of error_time_svg
    const plot::PanelLayout drawn = plot::layout(panel, rows, "scene");
    REQUIRE(drawn.points.size() == rows.size());
    // Every point that shares its place with another is named.
    CHECK(drawn.labels.size() >= 2);
    for (std::size_t i = 0; i < drawn.labels.size(); ++i) {
        const plot::Label& l = drawn.labels[i];
        const Box box = text_box(l.x, l.y, l.text, l.font);
        CAPTURE(l.text);
        CHECK(box.x0 >= panel.x);
        CHECK(box.x1 <= panel.x + panel.w);
        for (const plot::Point& p : drawn.points) CHECK(!box.overlaps(around(p.x, p.y, p.reach)));
        for (std::size_t j = 0; j < i; ++j) {
            const plot::Label& o = drawn.labels[j];
            CHECK(!box.overlaps(text_box(o.x, o.y, o.text, o.font)));
        }
    }
}
