// The traced pixel (trace_lab.hpp) as a figure: the scene seen from above (x across, z away
// from the eye up the page) and from the side (z across, height up), each sphere a disc in
// its colour, the floor a line in the side view; the path's rays numbered by depth, solid; its
// shadow rays dashed, green where they reach their light, red to what blocks them. Drawn with
// the book's SVG writer from the very numbers --trace-pixel prints.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "chapters/07_reflections/trace_lab.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/image/svg.hpp"

namespace raystep {

namespace trace_figure_detail {

inline constexpr std::string_view kPath = "#1f4fd1", kReached = "#2e9b3e", kBlocked = "#d62728";

// One view: which coordinates go across and up, and the scene box it shows.
struct View {
    int across, up;       // 0, 1, 2: x, y, z
    float up_sign;        // -1 for y, which points down
    double x0, y0, w, h;  // where it is drawn
    Box scene;            // the scene's extent in (across, up * up_sign)

    double scale() const { return std::min(w / (scene.x1 - scene.x0), h / (scene.y1 - scene.y0)); }
    // Centred in the drawing area, one scale for both directions so that circles stay round.
    Point2 at(const vec3& p) const
    {
        const double s = scale();
        const double a = (p[across] - (scene.x0 + scene.x1) / 2) * s, b = (up_sign * p[up] - (scene.y0 + scene.y1) / 2) * s;
        return {x0 + w / 2 + a, y0 + h / 2 - b};
    }
    double length(float d) const { return d * scale(); }
};

// The extent of what the path meets, in one view's coordinates, with a margin: the eye, the
// lights, every point the path hits and the objects it hits or is blocked by.
inline Box extent(const Scene& scene, const Camera& camera, const TracedPixel& p, int across, int up, float up_sign)
{
    Box b{camera.eye[across], up_sign * camera.eye[up], camera.eye[across], up_sign * camera.eye[up]};
    const auto take = [&](const vec3& v, float r) {
        b = b.united({v[across] - r, up_sign * v[up] - r, v[across] + r, up_sign * v[up] + r});
    };
    const auto take_object = [&](int object) {
        if (const Sphere* s = std::get_if<Sphere>(&scene.objects[static_cast<std::size_t>(object)].shape))
            take(s->centre, s->radius);
    };
    for (const PointLight& l : scene.lights) take(l.position, 0.0f);
    for (const TracedStep& s : p.steps) {
        if (!s.hit) continue;
        take(s.surface.point, 0.0f);
        take_object(s.hit->object);
        for (const TracedLight& l : s.lights)
            if (l.blocker) take_object(l.blocker->object);
    }
    const double margin = 0.08 * std::max(b.x1 - b.x0, b.y1 - b.y0);
    return {b.x0 - margin, b.y0 - margin, b.x1 + 2.5 * margin, b.y1 + margin};  // room for "light 1" at the right
}

inline std::string colour_of(const vec3& linear)
{
    const vec3 c = encode_srgb(linear);
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", int(to_byte(c.r)), int(to_byte(c.g)), int(to_byte(c.b)));
    return buffer;
}

inline void ray_line(Svg& svg, const Point2& a, const Point2& b, std::string_view colour, bool dashed)
{
    svg.element("line", {{"x1", a.x}, {"y1", a.y}, {"x2", b.x}, {"y2", b.y}, {"stroke", colour},
                         {"stroke-width", dashed ? 1.2 : 2.0}, {"stroke-dasharray", dashed ? "5,4" : "none"}});
}

inline void draw_view(Svg& svg, const Scene& scene, const Camera& camera, const TracedPixel& p, const View& v,
                      std::string_view title)
{
    svg.text(title, {{"x", v.x0}, {"y", v.y0 - 8}, {"font-weight", "bold"}});
    svg.element("rect", {{"x", v.x0}, {"y", v.y0}, {"width", v.w}, {"height", v.h}, {"fill", "#f4f4f0"}, {"stroke", "#aaa"}});
    // What lies outside the view is cut off at its edge.
    const std::string clip = "view-" + std::to_string(v.across);
    svg.clip_rect(clip, v.x0, v.y0, v.w, v.h);
    svg.open_group({{"clip-path", std::string_view("url(#" + clip + ")")}});
    if (v.up == 1)  // the side view shows the floor as a line, at its height
        for (const Plane& plane : shapes_of<Plane>(scene))
            if (std::fabs(plane.normal.y) > 0.99f) {
                const Point2 a = v.at({0, plane.point.y, float(v.scene.x0)}), b = v.at({0, plane.point.y, float(v.scene.x1)});
                svg.element("line", {{"x1", v.x0}, {"y1", a.y}, {"x2", v.x0 + v.w}, {"y2", b.y}, {"stroke", "#777"}, {"stroke-width", 2}});
            }
    int sphere_number = 0;  // its place among the spheres, as object_name() says it
    for (const Object& o : scene.objects) {
        const Sphere* sphere = std::get_if<Sphere>(&o.shape);
        if (sphere == nullptr) continue;
        const Point2 c = v.at(sphere->centre);
        const std::string fill = colour_of(o.material.colour);
        svg.element("circle", {{"cx", c.x}, {"cy", c.y}, {"r", v.length(sphere->radius)},
                               {"fill", std::string_view(fill)}, {"fill-opacity", 0.55}, {"stroke", "#555"}});
        svg.text(std::to_string(sphere_number++), {{"x", c.x}, {"y", c.y + 4}, {"text-anchor", "middle"}, {"fill", "#222"}, {"font-size", 11}});
    }
    for (const TracedStep& s : p.steps) {
        const Point2 from = v.at(s.ray.origin);
        const vec3 end = s.hit ? s.surface.point : s.ray.origin + s.ray.direction * 5000.0f;
        for (const TracedLight& l : s.lights) {
            if (l.behind) continue;
            const vec3 stop = l.blocker ? l.shadow.ray.at(l.blocker->t) : l.shadow.ray.at(l.shadow.distance);
            ray_line(svg, v.at(s.surface.point), v.at(stop), l.blocker ? kBlocked : kReached, true);
        }
        ray_line(svg, from, v.at(end), kPath, false);
        if (s.hit) svg.element("circle", {{"cx", v.at(end).x}, {"cy", v.at(end).y}, {"r", 3.5}, {"fill", kPath}});
        const Point2 mid{(from.x + v.at(end).x) / 2, (from.y + v.at(end).y) / 2};
        svg.text(std::to_string(s.depth), {{"x", mid.x + 5}, {"y", mid.y - 5}, {"fill", kPath}, {"font-weight", "bold"}});
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Point2 l = v.at(scene.lights[i].position);
        svg.element("circle", {{"cx", l.x}, {"cy", l.y}, {"r", 6}, {"fill", "#f2c12e"}, {"stroke", "#8a6d00"}});
        svg.text("light " + std::to_string(i), {{"x", l.x + 9}, {"y", l.y + 4}, {"font-size", 11}});
    }
    const Point2 eye = v.at(camera.eye);
    svg.element("circle", {{"cx", eye.x}, {"cy", eye.y}, {"r", 5}, {"fill", "#222"}});
    svg.text("eye", {{"x", eye.x + 8}, {"y", eye.y + 4}, {"font-size", 11}});
    svg.close_group();
}

}  // namespace trace_figure_detail

inline std::string trace_svg(const Scene& scene, const Camera& camera, const TracedPixel& p)
{
    using namespace trace_figure_detail;
    const int width = 960, height = 520;
    Svg svg(width, height, 13);
    svg.title("Pixel (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ") of chapter 07, traced: its rays seen "
              "from above and from the side");
    svg.text("Pixel (" + std::to_string(p.x) + ", " + std::to_string(p.y) + "), followed ray by ray",
             {{"x", 20}, {"y", 26}, {"font-size", 17}});
    const View top{0, 2, 1.0f, 20, 60, 450, 400, extent(scene, camera, p, 0, 2, 1.0f)};
    const View side{2, 1, -1.0f, 490, 60, 450, 400, extent(scene, camera, p, 2, 1, -1.0f)};
    draw_view(svg, scene, camera, p, top, "from above: x across, z away from the eye");
    draw_view(svg, scene, camera, p, side, "from the side: z across, height up");
    double x = 20;
    const double y = 490;
    const auto key = [&](std::string_view colour, bool dashed, std::string_view what) {
        trace_figure_detail::ray_line(svg, {x, y - 4}, {x + 28, y - 4}, colour, dashed);
        svg.text(what, {{"x", x + 34}, {"y", y}});
        x += 44 + 7.0 * static_cast<double>(what.size());
    };
    key(kPath, false, "the path: primary ray 0, reflection rays 1, 2, ...");
    key(kReached, true, "shadow ray that reaches its light");
    key(kBlocked, true, "shadow ray blocked");
    return svg.finish();
}

}  // namespace raystep
