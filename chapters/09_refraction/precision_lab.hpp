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
#include <vector>

#include "chapters/09_refraction/snell.hpp"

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

// A log-log figure of worst_cos_t2_error over delta from 1e-6 to 0.5 radians, as SVG.
inline std::string cos_t2_error_svg(float eta)
{
    const double x0 = 60, y0 = 20, w = 520, h = 300;  // the plot area in the picture
    const double lx_lo = -6, lx_hi = std::log10(0.5), ly_lo = -1, ly_hi = 7;
    auto px = [&](double lx) { return x0 + (lx - lx_lo) / (lx_hi - lx_lo) * w; };
    auto py = [&](double ly) { return y0 + (ly_hi - std::clamp(ly, ly_lo, ly_hi)) / (ly_hi - ly_lo) * h; };
    const char* colours[] = {"#c0392b", "#e67e22", "#8e44ad", "#2980b9", "#27ae60"};
    std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' width='720' height='380' "
                      "font-family='sans-serif' font-size='12'>\n<rect width='720' height='380' fill='white'/>\n";
    char buf[400];
    for (int ly = -1; ly <= 7; ++ly) {
        std::snprintf(buf, sizeof buf, "<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#ddd'/>"
                      "<text x='%.1f' y='%.1f' text-anchor='end'>1e%d</text>\n",
                      x0, py(ly), x0 + w, py(ly), x0 - 6, py(ly) + 4, ly);
        svg += buf;
    }
    for (int lx = -6; lx <= 0; ++lx) {
        if (lx > lx_hi) break;
        std::snprintf(buf, sizeof buf, "<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#ddd'/>"
                      "<text x='%.1f' y='%.1f' text-anchor='middle'>1e%d</text>\n",
                      px(lx), y0, px(lx), y0 + h, px(lx), y0 + h + 16, lx);
        svg += buf;
    }
    std::snprintf(buf, sizeof buf, "<text x='%.1f' y='%.1f' text-anchor='middle'>distance below the critical "
                  "angle, radians (eta = %.2f)</text>\n<text x='14' y='%.1f' transform='rotate(-90 14 %.1f)' "
                  "text-anchor='middle'>worst relative error of cos&#178;&#952;t, in u = 2^-24</text>\n",
                  x0 + w / 2, y0 + h + 34, double(eta), y0 + h / 2, y0 + h / 2);
    svg += buf;
    std::vector<std::string> lines(5);
    for (int k = 0; k <= 48; ++k) {
        const double lx = lx_lo + (lx_hi - lx_lo) * k / 48.0;
        const std::array<double, 5> worst = worst_cos_t2_error(eta, std::pow(10.0, lx));
        for (std::size_t f = 0; f < 5; ++f) {
            std::snprintf(buf, sizeof buf, "%s%.1f,%.1f", k == 0 ? "" : " ", px(lx),
                          py(std::log10(std::max(worst[f], 1e-3))));
            lines[f] += buf;
        }
    }
    for (std::size_t f = 0; f < 5; ++f) {
        svg += std::string("<polyline fill='none' stroke='") + colours[f] + "' stroke-width='2' points='" +
               lines[f] + "'/>\n";
        std::snprintf(buf, sizeof buf, "<text x='%.1f' y='%.1f' fill='%s'>%s</text>\n", x0 + w + 10,
                      y0 + 20 + 18.0 * double(f), colours[f], cos_forms()[f].name);
        svg += buf;
    }
    svg += "</svg>\n";
    return svg;
}

}  // namespace raystep
