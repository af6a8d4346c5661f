// Chapter 03's pictures: the stiff scene per method (the main image), the chapter-02 scene per
// method, per-pixel error heat maps against the reference, and the error-against-time plot.
// Everything but the plot is deterministic; the plot shows measured times.
#pragma once

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "chapters/02_closest_hit/closest_hit.hpp"
#include "chapters/03_algebraic_vs_geometric/font.hpp"
#include "chapters/03_algebraic_vs_geometric/lab.hpp"
#include "common/camera/camera.hpp"
#include "common/camera/direction_table.hpp"

namespace raystep {

inline const vec3 kMissedHit{0.85f, 0.12f, 0.10f};  // the reference hits, the method misses
inline const vec3 kFalseHit{0.95f, 0.20f, 0.90f};   // the method hits, the reference misses
inline const vec3 kDark{0.06f, 0.07f, 0.09f};
inline const vec3 kLabel{0.92f, 0.92f, 0.88f};

// ---- The closest hit among spheres, for one method in float, and for the reference.
struct PixelHit {
    int object = -1;  // -1: nothing hit
    double t = 0.0;
};

inline PixelHit closest_with(int method, const vec3& origin, const vec3& direction,
                             const std::vector<Sphere>& spheres)
{
    PixelHit best;
    for (int i = 0; i < static_cast<int>(spheres.size()); ++i) {
        const Sphere& s = spheres[static_cast<std::size_t>(i)];
        const std::optional<float> t = intersect_with<float>(method, origin, direction, s.center,
                                                             s.radius, 0.0f);
        if (t && (best.object < 0 || *t < best.t)) best = {i, *t};
    }
    return best;
}

// The reference's closest hit. binary128 is slow (about 1 us a test), so the double robust
// form screens the spheres first: one it misses by more than 1e-6 r^2 in the discriminant
// (a million times its own error there) cannot be hit by the reference either.
struct ReferenceHit {
    int object = -1;
    quad t = 0;
};

inline ReferenceHit closest_reference(const vec3& origin, const vec3& direction,
                                      const std::vector<Sphere>& spheres)
{
    ReferenceHit best;
    for (int i = 0; i < static_cast<int>(spheres.size()); ++i) {
        const Sphere& s = spheres[static_cast<std::size_t>(i)];
        const dvec3 f = dvec3(origin) - dvec3(s.center), d = dvec3(direction);
        const double a = glm::dot(d, d), b = glm::dot(f, d);
        const dvec3 perp = f - (b / a) * d;
        const double r2 = double(s.radius) * double(s.radius);
        if (r2 - glm::dot(perp, perp) < -1e-6 * r2) continue;  // clearly a miss
        Case c;
        c.origin = dvec3(origin);
        c.direction = d;
        c.center = dvec3(s.center);
        c.radius = s.radius;
        const Reference ref = reference_intersect(c);
        if (ref.hit && (best.object < 0 || ref.t < best.t)) best = {i, ref.t};
    }
    return best;
}

// ---- The stiff scene: a unit sphere seen along parallel rays from 100, 200, 2000 and 4100
// (RTG fig. 7-3), and four unit spheres 3000 to 8000 away seen through a narrow perspective.
// One row per method, in float. A hit is shaded by the normal at o + t d, so an error in t
// shows as noise in the shading; a wrong hit or miss shows in red or magenta.
struct StiffView {
    std::string label;
    bool perspective = false;
    double distance = 0.0;  // orthographic views: how far the rays start from the centre
};

inline std::vector<StiffView> stiff_views()
{
    return {{"100", false, 100}, {"200", false, 200}, {"2000", false, 2000},
            {"4100", false, 4100}, {"3K-8K", true, 0}};
}

inline std::vector<Sphere> far_spheres()
{
    return {{{-2.0f, -2.0f, 3000.0f}, 1.0f}, {{2.0f, -1.5f, 4500.0f}, 1.0f},
            {{-1.5f, 2.0f, 6000.0f}, 1.0f}, {{2.5f, 2.8f, 8000.0f}, 1.0f}};
}

// The ray of pixel (i, j) of a cell `side` pixels square.
inline Ray stiff_ray(const StiffView& view, int i, int j, int side)
{
    const double u = (i + 0.5) / side * 2.0 - 1.0, v = 1.0 - (j + 0.5) / side * 2.0;
    if (view.perspective)
        return {vec3(0.0f), glm::normalize(vec3(float(6.0 * u), float(6.0 * v), 5000.0f))};
    return {vec3(float(1.25 * u), float(1.25 * v), float(-view.distance)), vec3(0, 0, 1)};
}

inline vec3 shade_hit(const Ray& ray, const Sphere& s, double t, vec3 colour)
{
    const dvec3 p = dvec3(ray.origin) + t * dvec3(ray.direction);
    const dvec3 n = (p - dvec3(s.center)) / double(s.radius);
    const double light = glm::dot(n, glm::normalize(dvec3(-0.5, 0.7, -1.0)));
    const double k = std::clamp(0.12 + 0.88 * std::max(0.0, light), 0.0, 1.0);
    return colour * float(k);
}

inline Image stiff_image(int width, int height)
{
    Image image(width, height);
    fill_rect(image, 0, 0, width, height, kDark);
    const std::vector<StiffView> views = stiff_views();
    const int columns = static_cast<int>(views.size()), rows = kMethodCount;
    const int scale = std::max(1, width / 320);
    const int label_width = width / 5, header = 7 * scale + 4 * scale, footer = 7 * scale + 4 * scale;
    const int cell_w = (width - label_width) / columns;
    const int cell_h = (height - header - footer) / rows;
    const int side = std::max(1, std::min(cell_w, cell_h) - scale * 2);
    const vec3 sphere_colour(0.55f, 0.75f, 1.0f);

    for (int col = 0; col < columns; ++col) {
        const StiffView& view = views[static_cast<std::size_t>(col)];
        const std::vector<Sphere> spheres =
            view.perspective ? far_spheres() : std::vector<Sphere>{{vec3(0.0f), 1.0f}};
        const int x0 = label_width + col * cell_w + (cell_w - side) / 2;
        draw_text(image, x0 + (side - text_width(view.label, scale)) / 2, scale * 2, view.label,
                  scale, kLabel);
        // The reference depends on the pixel only: once per view, shared by every row.
        std::vector<ReferenceHit> reference(static_cast<std::size_t>(side) * static_cast<std::size_t>(side));
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i) {
                const Ray ray = stiff_ray(view, i, j, side);
                reference[static_cast<std::size_t>(j * side + i)] =
                    closest_reference(ray.origin, ray.direction, spheres);
            }
        for (int row = 0; row < rows; ++row) {
            const int y0 = header + row * cell_h + (cell_h - side) / 2;
            for (int j = 0; j < side; ++j)
                for (int i = 0; i < side; ++i) {
                    const Ray ray = stiff_ray(view, i, j, side);
                    const PixelHit hit = closest_with(row, ray.origin, ray.direction, spheres);
                    const bool ref_hit = reference[static_cast<std::size_t>(j * side + i)].object >= 0;
                    vec3 colour(0.16f, 0.17f, 0.21f);
                    if (hit.object >= 0 && !ref_hit) colour = kFalseHit;
                    else if (hit.object < 0 && ref_hit) colour = kMissedHit;
                    else if (hit.object >= 0)
                        colour = shade_hit(ray, spheres[static_cast<std::size_t>(hit.object)], hit.t,
                                           sphere_colour);
                    if (x0 + i < width && y0 + j < height) image.set(x0 + i, y0 + j, colour);
                }
        }
    }
    for (int row = 0; row < rows; ++row) {
        std::string name(kMethodNames[static_cast<std::size_t>(row)]);
        if (name == "perp_discriminant") name = "perp disc";
        for (char& c : name)
            if (c == '_') c = ' ';
        draw_text(image, scale * 3, header + row * cell_h + (cell_h - 7 * scale) / 2, name, scale, kLabel);
    }
    // Legend: the two colours of a wrong answer.
    const int y = height - footer + scale * 2;
    int x = label_width;
    fill_rect(image, x, y, x + 7 * scale, y + 7 * scale, kMissedHit);
    x += 9 * scale;
    draw_text(image, x, y, "MISSED HIT", scale, kLabel);
    x += text_width("MISSED HIT", scale) + 6 * scale;
    fill_rect(image, x, y, x + 7 * scale, y + 7 * scale, kFalseHit);
    x += 9 * scale;
    draw_text(image, x, y, "FALSE HIT", scale, kLabel);
    draw_text(image, scale * 3, scale * 2, "FLOAT R=1", scale, kLabel);
    return image;
}

// ---- The chapter-02 scene: each method's render, and its per-pixel error against the
// reference.
struct SceneAnswers {
    int width = 0, height = 0;
    std::vector<ReferenceHit> reference;
};

inline SceneAnswers scene_reference(const Camera& camera, const DirectionTable& table,
                                    const FlatScene& scene)
{
    SceneAnswers answers;
    answers.width = camera.width;
    answers.height = camera.height;
    answers.reference.reserve(static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height));
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x)
            answers.reference.push_back(closest_reference(camera.eye, table.at(x, y), scene.spheres));
    return answers;
}

inline Image scene_image(int method, const Camera& camera, const DirectionTable& table,
                         const FlatScene& scene)
{
    Image image(camera.width, camera.height);
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            const PixelHit hit = closest_with(method, camera.eye, table.at(x, y), scene.spheres);
            image.set(x, y, hit.object >= 0 ? scene.colours[static_cast<std::size_t>(hit.object)]
                                            : scene.background);
        }
    return image;
}

// The heat colour for an error of `ulps` units in the last place of float: black at 0,
// then violet, red, orange and yellow at 2^12 = 4096 ulps and beyond (log2 scale).
inline vec3 heat(double ulps)
{
    static const vec3 ramp[] = {{0.0f, 0.0f, 0.0f}, {0.30f, 0.05f, 0.55f}, {0.80f, 0.15f, 0.35f},
                                {0.98f, 0.55f, 0.05f}, {1.0f, 1.0f, 0.45f}};
    const double x = std::clamp(std::log2(1.0 + ulps) / 12.0, 0.0, 1.0) * 4.0;
    const int i = std::min(3, static_cast<int>(x));
    const float f = static_cast<float>(x - i);
    return ramp[i] * (1.0f - f) + ramp[i + 1] * f;
}

// Also returns, through `worst`, the largest error in ulps it drew (for the report).
inline Image heat_image(int method, const Camera& camera, const DirectionTable& table,
                        const FlatScene& scene, const SceneAnswers& answers, double& worst,
                        std::uint64_t& wrong)
{
    Image image(camera.width, camera.height);
    worst = 0.0;
    wrong = 0;
    const vec3 background(0.13f, 0.15f, 0.20f);
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            const PixelHit hit = closest_with(method, camera.eye, table.at(x, y), scene.spheres);
            const ReferenceHit& ref = answers.reference[static_cast<std::size_t>(y * camera.width + x)];
            vec3 colour = background;
            if (hit.object != ref.object) {
                colour = hit.object < 0 ? kMissedHit : kFalseHit;
                ++wrong;
            } else if (hit.object >= 0) {
                const double ulps = static_cast<double>(quad_abs(quad(hit.t) - ref.t)) / ulp_of<float>(ref.t);
                worst = std::max(worst, ulps);
                colour = heat(ulps);
            }
            image.set(x, y, colour);
        }
    // The scale, bottom left: 0 to 4096 ulps.
    const int scale = std::max(1, camera.width / 320);
    const int bar_w = std::min(camera.width - 60 * scale, 150 * scale), bar_h = 6 * scale;
    const int x0 = 4 * scale, y0 = camera.height - bar_h - 12 * scale;
    fill_rect(image, x0 - scale, y0 - scale, x0 + bar_w + 48 * scale, camera.height, kDark);
    for (int i = 0; i < bar_w; ++i)
        fill_rect(image, x0 + i, y0, x0 + i + 1, y0 + bar_h, heat(std::exp2(12.0 * i / bar_w) - 1.0));
    const char* ticks[] = {"0", "4", "16", "64", "256", "1K", "4K ULPS"};
    const int at[] = {0, 2, 4, 6, 8, 10, 12};
    for (int k = 0; k < 7; ++k) {
        const int tx = x0 + bar_w * at[k] / 12 - (k == 0 ? 0 : text_width(ticks[k], scale) / 2);
        draw_text(image, k == 6 ? x0 + bar_w - text_width("4K", scale) / 2 : tx, y0 + bar_h + 2 * scale,
                  ticks[k], scale, kLabel);
    }
    return image;
}

// ---- The plot of error against time, as SVG: one panel per family, one point per method and
// precision at (ns per call, median relative error of t); a ring marks a method that gets
// more than 1 % of the family's rays wrong.
inline std::string svg_number(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f", v);
    return buffer;
}

inline std::string error_time_svg(const std::vector<Row>& rows, const std::vector<Family>& families)
{
    const int columns = 5, panel_w = 220, panel_h = 170, left = 60, top = 50, gap_x = 55, gap_y = 55;
    const int panel_rows = (static_cast<int>(families.size()) + columns - 1) / columns;
    const int width = left + columns * (panel_w + gap_x), height = top + panel_rows * (panel_h + gap_y) + 60;
    const char* shapes_help = "algebraic: circle, half_b: square, geometric: triangle, "
                              "perp_discriminant: diamond, robust: star";
    std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) +
                    "\" height=\"" + std::to_string(height) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
    s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    s += "<text x=\"" + std::to_string(left) + "\" y=\"22\" font-size=\"15\">Median relative error of t against ns per call (measured this run), per case family</text>\n";
    s += "<text x=\"" + std::to_string(left) + "\" y=\"38\">" + std::string(shapes_help) +
         "; orange: float, blue: double; ring: more than 1 % of rays wrong</text>\n";
    auto marker = [](int method, double x, double y, const std::string& colour) {
        const std::string cx = svg_number(x), cy = svg_number(y);
        const std::string style = " fill=\"" + colour + "\" fill-opacity=\"0.85\" stroke=\"black\" stroke-width=\"0.6\"";
        switch (method) {
        case kAlgebraic: return "<circle cx=\"" + cx + "\" cy=\"" + cy + "\" r=\"4\"" + style + "/>";
        case kHalfB:
            return "<rect x=\"" + svg_number(x - 3.5) + "\" y=\"" + svg_number(y - 3.5) +
                   "\" width=\"7\" height=\"7\"" + style + "/>";
        case kGeometric:
            return "<polygon points=\"" + svg_number(x) + "," + svg_number(y - 5) + " " + svg_number(x - 4.5) +
                   "," + svg_number(y + 3.5) + " " + svg_number(x + 4.5) + "," + svg_number(y + 3.5) + "\"" + style + "/>";
        case kPerpDiscriminant:
            return "<polygon points=\"" + svg_number(x) + "," + svg_number(y - 5) + " " + svg_number(x + 5) + "," +
                   cy + " " + svg_number(x) + "," + svg_number(y + 5) + " " + svg_number(x - 5) + "," + cy + "\"" + style + "/>";
        default: {
            std::string points;
            for (int k = 0; k < 10; ++k) {
                const double angle = -1.5707963 + k * 0.6283185, radius = k % 2 ? 2.4 : 6.0;
                points += svg_number(x + radius * std::cos(angle)) + "," + svg_number(y + radius * std::sin(angle)) + " ";
            }
            return "<polygon points=\"" + points + "\"" + style + "/>";
        }
        }
    };
    for (std::size_t f = 0; f < families.size(); ++f) {
        const int px = left + static_cast<int>(f % columns) * (panel_w + gap_x);
        const int py = top + static_cast<int>(f / columns) * (panel_h + gap_y) + 20;
        s += "<rect x=\"" + std::to_string(px) + "\" y=\"" + std::to_string(py) + "\" width=\"" +
             std::to_string(panel_w) + "\" height=\"" + std::to_string(panel_h) +
             "\" fill=\"#f7f7f4\" stroke=\"#999\"/>\n";
        s += "<text x=\"" + std::to_string(px) + "\" y=\"" + std::to_string(py - 6) +
             "\" font-weight=\"bold\">" + families[f].name + "</text>\n";
        // x: from 0 to this family's slowest call, rounded up to a multiple of 4 ns.
        double max_ns = 4.0;
        bool any_measured = false;
        for (const Row& r : rows)
            if (r.family == families[f].name) {
                max_ns = std::max(max_ns, r.ns_per_call);
                any_measured |= r.measured > 0;
            }
        max_ns = std::ceil(max_ns / 4.0) * 4.0;
        if (!any_measured)
            s += "<text x=\"" + std::to_string(px + panel_w / 2) + "\" y=\"" + std::to_string(py + panel_h / 2) +
                 "\" text-anchor=\"middle\" fill=\"#666\">no hits to measure t on</text>\n";
        // y: log10 of the error from 1e-17 (drawn as "exact") to 1e0 and beyond.
        auto y_of = [&](double e) {
            const double l = std::clamp(std::log10(std::max(e, 1e-17)), -17.0, 0.0);
            return py + panel_h - (l + 17.0) / 17.0 * panel_h;
        };
        for (int e = -16; e <= 0; e += 4) {
            const double y = y_of(std::pow(10.0, e));
            s += "<line x1=\"" + std::to_string(px) + "\" x2=\"" + std::to_string(px + panel_w) + "\" y1=\"" +
                 svg_number(y) + "\" y2=\"" + svg_number(y) + "\" stroke=\"#ddd\"/>\n";
            s += "<text x=\"" + std::to_string(px - 4) + "\" y=\"" + svg_number(y + 4) +
                 "\" text-anchor=\"end\">1e" + std::to_string(e) + "</text>\n";
        }
        for (int k = 0; k <= 4; ++k) {
            const double ns = max_ns * k / 4, x = px + panel_w * k / 4.0;
            s += "<text x=\"" + svg_number(x) + "\" y=\"" + std::to_string(py + panel_h + 13) +
                 "\" text-anchor=\"middle\">" + svg_number(ns) + "</text>\n";
        }
        s += "<text x=\"" + std::to_string(px + panel_w) + "\" y=\"" + std::to_string(py + panel_h + 26) +
             "\" text-anchor=\"end\">ns per call</text>\n";
        for (const Row& r : rows) {
            if (r.family != families[f].name || !r.measured) continue;
            int method = 0;
            while (kMethodNames[static_cast<std::size_t>(method)] != r.method) ++method;
            const double x = px + panel_w * std::min(1.0, r.ns_per_call / max_ns);
            const double y = y_of(r.median_relative);
            s += marker(method, x, y, r.precision == "float" ? "#f28e2b" : "#4e79a7") + "\n";
            if (r.wrong_share() > 0.01)
                s += "<circle cx=\"" + svg_number(x) + "\" cy=\"" + svg_number(y) +
                     "\" r=\"9\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"1.5\"/>\n";
        }
    }
    return s + "</svg>\n";
}

}  // namespace raystep
