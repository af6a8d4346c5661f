// Chapter 03's pictures, all deterministic: the stiff scene per method (the main image), the
// chapter-02 scene per method, and per-pixel error heat maps against the reference. (The
// error-against-time plot is plot_lab.hpp.)
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "chapters/02_closest_hit/closest_hit.hpp"
#include "chapters/03_algebraic_vs_geometric/judging_lab.hpp"
#include "chapters/03_algebraic_vs_geometric/methods.hpp"
#include "chapters/03_algebraic_vs_geometric/reference.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/image/label.hpp"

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
        const std::optional<float> t = intersect_with<float>(method, origin, direction, s.centre,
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
        const dvec3 f = dvec3(origin) - dvec3(s.centre), d = dvec3(direction);
        const double a = glm::dot(d, d), b = glm::dot(f, d);
        const dvec3 perp = f - (b / a) * d;
        const double r2 = double(s.radius) * double(s.radius);
        if (r2 - glm::dot(perp, perp) < -1e-6 * r2) continue;  // clearly a miss
        Case c;
        c.origin = dvec3(origin);
        c.direction = d;
        c.centre = dvec3(s.centre);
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
    const dvec3 n = (p - dvec3(s.centre)) / double(s.radius);
    const double light = glm::dot(n, glm::normalize(dvec3(-0.5, 0.7, -1.0)));
    const double k = std::clamp(0.12 + 0.88 * std::max(0.0, light), 0.0, 1.0);
    return colour * float(k);
}

// A method's name as a row label: "perp_discriminant" is shortened, '_' becomes a space.
inline std::string row_label(std::string_view method)
{
    std::string name(method == "perp_discriminant" ? "perp disc" : method);
    std::replace(name.begin(), name.end(), '_', ' ');
    return name;
}

inline Image stiff_image(int width, int height)
{
    Image image(width, height);
    fill_rect(image, 0, 0, width, height, kDark);
    const std::vector<StiffView> views = stiff_views();
    const int columns = static_cast<int>(views.size()), rows = kMethodCount;
    const int scale = std::max(1, width / 320);
    // The names' column fits the longest name, up to a third of the image.
    int names_w = width / 5;
    for (std::string_view method : kMethodNames)
        names_w = std::max(names_w, label_width(row_label(method), scale) + 6 * scale);
    names_w = std::min(names_w, width / 3);
    const int text_h = kLabelLineHeight * scale, header = text_h, footer = text_h;
    const int cell_w = (width - names_w) / columns;
    const int cell_h = (height - header - footer) / rows;
    const int side = std::max(1, std::min(cell_w, cell_h) - scale * 2);
    const vec3 sphere_colour(0.55f, 0.75f, 1.0f);

    for (int col = 0; col < columns; ++col) {
        const StiffView& view = views[static_cast<std::size_t>(col)];
        const std::vector<Sphere> spheres =
            view.perspective ? far_spheres() : std::vector<Sphere>{{vec3(0.0f), 1.0f}};
        const int x0 = names_w + col * cell_w + (cell_w - side) / 2;
        draw_label(image, x0 + (side - label_width(view.label, scale)) / 2, scale * 2, view.label,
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
                    // At small sizes a cell is smaller than its margins: clip on all sides.
                    const int px = x0 + i, py = y0 + j;
                    if (px >= 0 && py >= 0 && px < width && py < height) image.set(px, py, colour);
                }
        }
    }
    for (int row = 0; row < rows; ++row)
        draw_label(image, scale * 3, header + row * cell_h + (cell_h - kLabelCapHeight * scale) / 2,
                   row_label(kMethodNames[static_cast<std::size_t>(row)]), scale, kLabel);
    // Legend: the two colours of a wrong answer.
    const int y = height - footer + scale * 2, box = kLabelCapHeight * scale;
    int x = names_w;
    for (const auto& [colour, text] : {std::pair{kMissedHit, "missed hit"}, std::pair{kFalseHit, "false hit"}}) {
        fill_rect(image, x, y, x + box, y + box, colour);
        x += box + 3 * scale;
        draw_label(image, x, y, text, scale, kLabel);
        x += label_width(text, scale) + 8 * scale;
    }
    draw_label(image, scale * 3, scale * 2, "float, r = 1", scale, kLabel);
    return image;
}

// ---- The chapter-02 scene: each method's render, and its per-pixel error against the
// reference.
struct SceneAnswers {
    int width = 0, height = 0;
    std::vector<ReferenceHit> reference;
};

inline SceneAnswers scene_reference(const Camera& camera, const DirectionTable& table,
                                    const Scene& scene)
{
    SceneAnswers answers;
    answers.width = camera.width;
    answers.height = camera.height;
    answers.reference.reserve(static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height));
    const std::vector<Sphere> spheres = shapes_of<Sphere>(scene);
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x)
            answers.reference.push_back(closest_reference(camera.eye, table.at(x, y), spheres));
    return answers;
}

inline Image scene_image(int method, const Camera& camera, const DirectionTable& table,
                         const Scene& scene)
{
    Image image(camera.width, camera.height);
    const std::vector<Sphere> spheres = shapes_of<Sphere>(scene);
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            const PixelHit hit = closest_with(method, camera.eye, table.at(x, y), spheres);
            image.set(x, y, hit.object >= 0 ? scene.objects[static_cast<std::size_t>(hit.object)].material.colour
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
                        const Scene& scene, const SceneAnswers& answers, double& worst,
                        std::uint64_t& wrong)
{
    Image image(camera.width, camera.height);
    worst = 0.0;
    wrong = 0;
    const vec3 background(0.13f, 0.15f, 0.20f);
    const std::vector<Sphere> spheres = shapes_of<Sphere>(scene);
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            const PixelHit hit = closest_with(method, camera.eye, table.at(x, y), spheres);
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
    const char* ticks[] = {"0", "4", "16", "64", "256", "1K", "4K ulps"};
    const int at[] = {0, 2, 4, 6, 8, 10, 12};
    for (int k = 0; k < 7; ++k) {
        const int tx = x0 + bar_w * at[k] / 12 - (k == 0 ? 0 : label_width(ticks[k], scale) / 2);
        draw_label(image, k == 6 ? x0 + bar_w - label_width("4K", scale) / 2 : tx, y0 + bar_h + 2 * scale,
                  ticks[k], scale, kLabel);
    }
    return image;
}

}  // namespace raystep
