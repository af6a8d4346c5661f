// Chapter 09's measurement of cos^2(theta_t) = 1 - eta^2 (1 - cos^2(theta_i)) near the
// critical angle: four ways to write it in float and the double one snell.hpp uses, each
// against a long double reference computed from the same float inputs (so what is measured is
// the error the formula adds, not the error already in cos_i). The worst relative error, in
// units of float's rounding unit u = 2^-24, over angles a given distance below critical.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "chapters/09_refraction/snell.hpp"
#include "common/image/svg.hpp"

namespace raystep {

//! region cos_t_forms
inline float cos_t2_textbook(float e, float c) { return 1.0f - e * e * (1.0f - c * c); }
inline float cos_t2_regrouped(float e, float c) { return (1.0f - e * e) + e * e * (c * c); }
inline float cos_t2_factored(float e, float c) { return (1.0f - e) * (1.0f + e) + (e * c) * (e * c); }
inline float cos_t2_fma(float e, float c) { return std::fma(e * c, e * c, (1.0f - e) * (1.0f + e)); }
//! endregion

struct CosForm {
    const char* name;
    float (*formula)(float, float);
};

inline const std::array<CosForm, 5>& cos_forms()
{
    static const std::array<CosForm, 5> forms{{{"textbook", cos_t2_textbook},
                                               {"regrouped", cos_t2_regrouped},
                                               {"factored", cos_t2_factored},
                                               {"fma", cos_t2_fma},
                                               {"double", cos_t_squared}}};
    return forms;
}

inline long double cos_t2_reference(float e, float c)
{
    const long double E = e, C = c;
    return 1.0L - E * E * (1.0L - C * C);
}

// The worst relative error of each form, in units of u, at angles theta_c - delta * (1 + s)
// for s in [0, 1): `samples` angles, for a ray leaving a medium of index `eta` into air.
inline std::array<double, 5> worst_cos_t2_error(float eta, double delta, int samples = 400)
{
    const double critical = std::asin(1.0 / double(eta));
    std::array<double, 5> worst{};
    for (int i = 0; i < samples; ++i) {
        const double theta = critical - delta * (1.0 + double(i) / samples);
        if (theta < 0.0) break;
        const float c = static_cast<float>(std::cos(theta));
        const long double exact = cos_t2_reference(eta, c);
        if (!(exact > 0.0L)) continue;
        for (std::size_t f = 0; f < worst.size(); ++f) {
            const long double got = cos_forms()[f].formula(eta, c);
            const double error = static_cast<double>(std::fabs((got - exact) / exact)) / 0x1p-24;
            worst[f] = std::max(worst[f], error);
        }
    }
    return worst;
}

// A log-log figure of worst_cos_t2_error over delta from 1e-6 to 0.5 radians, as SVG (the
// book's plot writer, common/image/svg.hpp).
inline std::string cos_t2_error_svg(float eta)
{
    const double x0 = 60, y0 = 20, w = 520, h = 300;  // the plot area in the picture
    const Axis x{-6.0, std::log10(0.5), x0, x0 + w, true};
    const Axis y{-1.0, 7.0, y0 + h, y0, true};
    const auto py = [&](double error) { return y.at(std::clamp(error, 0.1, 1e7)); };
    const std::string_view colours[] = {"#c0392b", "#e67e22", "#8e44ad", "#2980b9", "#27ae60"};
    Svg svg(720, 380, 12);
    for (double v : log_ticks(y, true)) {
        svg.element("line", {{"x1", x0}, {"y1", py(v)}, {"x2", x0 + w}, {"y2", py(v)}, {"stroke", "#ddd"}});
        svg.text(decade_text(v), {{"x", x0 - 6}, {"y", py(v) + 4}, {"text-anchor", "end"}});
    }
    for (double v : log_ticks(x, true)) {
        svg.element("line", {{"x1", x.at(v)}, {"y1", y0}, {"x2", x.at(v)}, {"y2", y0 + h}, {"stroke", "#ddd"}});
        svg.text(decade_text(v), {{"x", x.at(v)}, {"y", y0 + h + 16}, {"text-anchor", "middle"}});
    }
    char eta_text[64];
    std::snprintf(eta_text, sizeof eta_text, "%.2f", double(eta));
    svg.text("distance below the critical angle, radians (eta = " + std::string(eta_text) + ")",
             {{"x", x0 + w / 2}, {"y", y0 + h + 34}, {"text-anchor", "middle"}});
    const std::string turn = "rotate(-90 14 " + Svg::number(y0 + h / 2) + ")";
    svg.text("worst relative error of cos\u00b2\u03b8t, in u = 2^-24",
             {{"x", 14}, {"y", y0 + h / 2}, {"transform", std::string_view(turn)}, {"text-anchor", "middle"}});
    std::vector<std::vector<Point2>> lines(5);
    for (int k = 0; k <= 48; ++k) {
        const double lx = x.lo + (x.hi - x.lo) * k / 48.0;
        const std::array<double, 5> worst = worst_cos_t2_error(eta, std::pow(10.0, lx));
        for (std::size_t f = 0; f < 5; ++f) lines[f].push_back({x.at(std::pow(10.0, lx)), py(std::max(worst[f], 1e-3))});
    }
    for (std::size_t f = 0; f < 5; ++f) {
        const std::string corners = Svg::points(lines[f]);
        svg.element("polyline", {{"fill", "none"}, {"stroke", colours[f]}, {"stroke-width", 2},
                                 {"points", std::string_view(corners)}});
        svg.text(cos_forms()[f].name, {{"x", x0 + w + 10}, {"y", y0 + 20 + 18.0 * double(f)}, {"fill", colours[f]}});
    }
    return svg.finish();
}

}  // namespace raystep
