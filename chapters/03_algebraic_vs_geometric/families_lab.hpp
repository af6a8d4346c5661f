// The case families: about 7,400 rays in 14 families, from the chapter-02 scene to far, tiny,
// huge, grazing, overflowing and NaN cases, generated seeded, each with its reference answer.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "chapters/02_closest_hit/closest_hit.hpp"
#include "chapters/03_algebraic_vs_geometric/cases.hpp"
#include "chapters/03_algebraic_vs_geometric/judging_lab.hpp"
#include "common/camera/camera.hpp"
#include "common/maths/random.hpp"
#include "common/maths/vec.hpp"
#include "common/shell/progress.hpp"

namespace raystep {

// Every generated input is a float: the float methods see exactly what the double ones and
// the reference see.
// The volatile matters: g++ 12 at -O3 (its SLP vectorizer) turned the round trip
// double -> float -> double of three neighbouring values into nothing, so the cases were not
// float at all and differed between -O2 and -O3. A volatile float cannot be optimized away.
inline double to_float(double v)
{
    const volatile float rounded = static_cast<float>(v);
    return static_cast<double>(rounded);
}
inline dvec3 to_float(const dvec3& v) { return {to_float(v.x), to_float(v.y), to_float(v.z)}; }

inline Case make_case(dvec3 origin, dvec3 direction, dvec3 centre, double radius, double tmin = 0)
{
    Case c;
    c.origin = to_float(origin);
    c.direction = to_float(direction);
    c.centre = to_float(centre);
    c.radius = to_float(radius);
    c.tmin = to_float(tmin);
    return c;
}

// A ray from `origin` aimed at a random point within `spread` radii of the sphere's centre:
// some hit, some miss, some graze.
inline Case aimed_case(Random& rng, dvec3 origin, dvec3 centre, double radius, double spread,
                       double tmin = 0)
{
    const dvec3 aim = centre + rng.in_ball(spread * radius);
    return make_case(origin, glm::normalize(aim - origin), centre, radius, tmin);
}

// ---- The families (generated seeded, sized to run in well under a second together).
struct Family {
    std::string name;
    std::string what;
    std::vector<LabCase> cases;
};

inline Family make_family(std::string name, std::string what, const std::vector<Case>& inputs)
{
    Family f{std::move(name), std::move(what), {}};
    f.cases.reserve(inputs.size());
    for (const Case& c : inputs) f.cases.push_back(with_reference(c));
    return f;
}

// r = 1 seen from distances spread log-uniformly over [near, far]: the far-sphere failure.
inline std::vector<Case> far_unit_cases(double near, double far, int n, std::uint64_t seed)
{
    Random rng(seed);
    std::vector<Case> cases;
    for (int i = 0; i < n; ++i) {
        const dvec3 centre = rng.in_ball(10.0);
        const double distance = rng.log_uniform(near, far);
        cases.push_back(aimed_case(rng, centre + distance * rng.unit_vector(), centre, 1.0, 1.5));
    }
    return cases;
}

// The origin inside spheres of radius 1, 1e3 and 1e6, and exactly at the centre.
inline std::vector<Case> inside_cases(int n, std::uint64_t seed)
{
    Random rng(seed);
    std::vector<Case> cases;
    const double radii[] = {1.0, 1e3, 1e6};
    for (int i = 0; i < n; ++i) {
        const double r = radii[i % 3];
        const dvec3 centre = rng.in_ball(2.0 * r);
        const dvec3 origin = i % 4 == 0 ? centre : centre + rng.in_ball(0.9 * r);
        cases.push_back(make_case(origin, rng.unit_vector(), centre, r));
    }
    return cases;
}

// Dust: r = 1e-42 .. 1e-19 seen from 0.5 .. 2 (2^62 .. 2^140 radii), rays aimed within 1.5
// radii of the centre. Only a ray along a coordinate axis can pass that close to a float
// centre (an ulp of a coordinate near 1 is 10^12 radii or more), so centre, origin and aim
// differ off the axis by a few radii. Every other direction is 0.1 .. 10 long.
inline std::vector<Case> dust_cases(int n, std::uint64_t seed)
{
    Random rng(seed);
    std::vector<Case> cases;
    for (int i = 0; i < n; ++i) {
        const double r = rng.log_uniform(1e-42, 1e-19);
        const int axis = i % 3;
        const double side = rng.below(2) ? 1.0 : -1.0;
        dvec3 centre = rng.in_ball(2.0 * r);
        centre[axis] = rng.uniform(-1.0, 1.0);
        dvec3 origin = centre + rng.in_ball(2.0 * r);
        origin[axis] = centre[axis] + side * rng.log_uniform(0.5, 2.0);
        dvec3 aim = centre + rng.in_ball(1.5 * r);
        aim[axis] = centre[axis];
        const double length = i % 2 ? rng.log_uniform(0.1, 10.0) : 1.0;
        cases.push_back(make_case(origin, glm::normalize(aim - origin) * length, centre, r));
    }
    return cases;
}

// The chapter-02 scene's camera rays, aimed at its spheres; optionally moved far away and
// with a direction of length `length`.
inline std::vector<Case> scene_cases(int n, std::uint64_t seed, double shift = 0.0,
                                     double length = 1.0)
{
    Random rng(seed);
    const Scene scene = chapter02_scene();
    const Camera camera;
    std::vector<Case> cases;
    const dvec3 offset(shift, shift, shift);
    for (int i = 0; i < n; ++i) {
        const Sphere s = std::get<Sphere>(scene.objects[static_cast<std::size_t>(rng.below(5))].shape);  // the visible five
        const dvec3 eye = dvec3(camera.eye);
        const dvec3 centre = dvec3(s.centre);
        const dvec3 aim = centre + rng.in_ball(1.3 * static_cast<double>(s.radius));
        const dvec3 d = glm::normalize(to_float(aim - eye)) * length;
        cases.push_back(make_case(eye + offset, d, centre + offset, s.radius));
    }
    return cases;
}

// The families' names in the order make_families builds them: the choices of --family, known
// before any case is made.
inline constexpr std::array<std::string_view, 14> kFamilyNames = {
    "scene", "far_unit", "rtg_ortho", "tiny", "dust", "ground", "grazing", "surface",
    "inside", "behind", "non_unit", "translated", "extreme", "special"};

// `progress`, if given, advances by one per family.
inline std::vector<Family> make_families(std::uint64_t seed = 3, Progress* progress = nullptr)
{
    std::vector<Family> families;
    auto add = [&](std::string name, std::string what, const std::vector<Case>& inputs) {
        if (families.size() >= kFamilyNames.size() || name != kFamilyNames[families.size()])
            throw std::logic_error("make_families: '" + name + "' is not next in kFamilyNames");
        families.push_back(make_family(std::move(name), std::move(what), inputs));
        if (progress) progress->advance();
    };

    add("scene", "chapter-02 scene rays", scene_cases(600, seed + 1));
    add("far_unit", "r = 1 at 1e2 .. 1e7", far_unit_cases(1e2, 1e7, 600, seed + 2));
    {  // RTG fig. 7-3: an orthographic view of a unit sphere at 100 .. 4100
        Random rng(seed + 3);
        std::vector<Case> v;
        const double distances[] = {100, 200, 2000, 4100};
        for (int i = 0; i < 600; ++i) {
            const double x = rng.uniform(-1.2, 1.2);
            const double y = rng.uniform(-1.2, 1.2);
            v.push_back(make_case({x, y, -distances[i % 4]}, {0, 0, 1}, {0, 0, 0}, 1.0));
        }
        add("rtg_ortho", "RTG 7-3: r = 1 at 100 .. 4100, parallel rays", v);
    }
    {  // tiny spheres: r = 1e-3 at 1e3, r = 1e-6 at 1 and 1e-2
        Random rng(seed + 4);
        std::vector<Case> v;
        const double setups[3][2] = {{1e-3, 1e3}, {1e-6, 1.0}, {1e-6, 1e-2}};
        for (int i = 0; i < 600; ++i) {
            const double r = setups[i % 3][0], distance = setups[i % 3][1];
            const dvec3 centre = rng.in_ball(1.0);
            v.push_back(aimed_case(rng, centre + distance * rng.unit_vector(), centre, r, 1.5));
        }
        add("tiny", "r = 1e-3 at 1e3, r = 1e-6 at 1 and 1e-2", v);
    }
    add("dust", "r = 1e-42 .. 1e-19 at 0.5 .. 2, along an axis", dust_cases(600, seed + 15));
    {  // a huge sphere as the ground: R = 1e3 .. 1e7, the eye 0.1 .. 10 above it
        Random rng(seed + 5);
        std::vector<Case> v;
        for (int i = 0; i < 600; ++i) {
            const double R = rng.log_uniform(1e3, 1e7), h = rng.log_uniform(0.1, 10.0);
            const double elevation = rng.uniform(-0.6, 0.02), azimuth = rng.uniform(0, 6.283185307179586);
            const dvec3 d(std::cos(elevation) * std::cos(azimuth), std::sin(elevation),
                          std::cos(elevation) * std::sin(azimuth));
            const double x = rng.uniform(-10, 10);
            const double z = rng.uniform(-10, 10);
            v.push_back(make_case({x, h, z}, d, {0, -R, 0}, R));
        }
        add("ground", "R = 1e3 .. 1e7 as ground, eye 0.1 .. 10 up", v);
    }
    {  // grazing (the ray passes 1e-2 .. 1e-7 radii inside or outside the rim) and tangent
        Random rng(seed + 6);
        std::vector<Case> v;
        for (int i = 0; i < 500; ++i) {
            const double r = rng.log_uniform(0.1, 100.0);
            if (i % 5 == 0) {  // exactly tangent in float: a 3-4-5 triangle scaled by 2^k
                const double scale = std::ldexp(1.0, rng.below(10) - 5);
                v.push_back(make_case({3 * scale, 4 * scale, -20 * scale}, {0, 0, 1}, {0, 0, 0}, 5 * scale));
                continue;
            }
            const double sign = rng.below(2) ? 1 : -1;
            const double offset = sign * rng.log_uniform(1e-7, 1e-2);
            const dvec3 centre = rng.in_ball(10.0);
            const dvec3 d = rng.unit_vector();
            dvec3 side = glm::normalize(glm::cross(d, rng.unit_vector()));
            const dvec3 origin = centre + side * (r * (1 + offset)) - d * (5.0 * r);
            v.push_back(make_case(origin, d, centre, r));
        }
        add("grazing", "grazing and exactly tangent rays", v);
    }
    {  // origins on, just outside and just inside the surface; tmin 0 and 1e-3
        Random rng(seed + 7);
        std::vector<Case> v;
        for (int i = 0; i < 600; ++i) {
            const double r = rng.log_uniform(0.5, 50.0);
            const dvec3 centre = rng.in_ball(10.0);
            const dvec3 normal = rng.unit_vector();
            const double where[3] = {0.0, 1e-5, -1e-5};  // on, outside, inside (relative)
            const dvec3 origin = centre + normal * (r * (1 + where[i % 3]));
            const double tmin = (i / 3) % 2 ? 1e-3 : 0.0;
            v.push_back(make_case(origin, rng.unit_vector(), centre, r, tmin));
        }
        add("surface", "origin on/near the surface, tmin 0 and 1e-3", v);
    }
    add("inside", "origin inside (r = 1, 1e3, 1e6) or at the centre", inside_cases(600, seed + 8));
    {  // the sphere behind the origin: outside it and moving away
        Random rng(seed + 9);
        std::vector<Case> v;
        for (int i = 0; i < 400; ++i) {
            const double r = rng.log_uniform(0.1, 100.0);
            const dvec3 centre = rng.in_ball(10.0);
            const dvec3 away = rng.unit_vector();
            const dvec3 origin = centre + away * (r * rng.log_uniform(1.001, 100.0));
            dvec3 d = rng.unit_vector();
            if (glm::dot(d, centre - origin) > 0) d = -d;
            v.push_back(make_case(origin, d, centre, r));
        }
        add("behind", "sphere behind the origin", v);
    }
    {
        std::vector<Case> v = scene_cases(300, seed + 10, 0.0, 1e-3);
        const std::vector<Case> w = scene_cases(300, seed + 11, 0.0, 1e3);
        v.insert(v.end(), w.begin(), w.end());
        add("non_unit", "scene rays with |d| = 1e-3 and 1e3", v);
    }
    {
        std::vector<Case> v = scene_cases(300, seed + 12, 1e5);
        const std::vector<Case> w = scene_cases(300, seed + 13, 1e7);
        v.insert(v.end(), w.begin(), w.end());
        add("translated", "scene moved by 1e5 and 1e7", v);
    }
    {  // squares that overflow (> 3.4e38) or underflow (< 1.2e-38) in float
        Random rng(seed + 14);
        std::vector<Case> v;
        const double scales[] = {1e-25, 1e-21, 1e20, 1e25};
        for (int i = 0; i < 400; ++i) {
            const double s = scales[i % 4];
            const dvec3 centre = rng.in_ball(10.0 * s);
            if (i % 8 < 4) {  // everything scaled
                v.push_back(aimed_case(rng, centre + rng.unit_vector() * (20.0 * s), centre, s, 1.5));
            } else {  // a unit scene seen along a direction of length s
                Case c = aimed_case(rng, rng.unit_vector() * 20.0, {0, 0, 0}, 1.0, 1.5);
                c.direction = to_float(c.direction * s);
                v.push_back(c);
            }
        }
        add("extreme", "squares overflow/underflow float", v);
    }
    {  // zero, NaN and infinite inputs, one at a time, in the textbook setting
        std::vector<Case> v;
        const double values[] = {0.0, -0.0, NAN, INFINITY, -INFINITY};
        const Case base = make_case({0, 0, -5}, {0, 0, 1}, {0, 0, 0}, 1.0);
        for (int i = 0; i < 10; ++i)
            for (double value : values) {
                Case c = base;
                *input_slot(c, i) = value;
                v.push_back(c);
            }
        Case zero = base;
        zero.direction = dvec3(0.0);
        v.push_back(zero);
        for (double value : {NAN, INFINITY, -INFINITY}) {
            Case c = base;
            c.tmin = value;
            v.push_back(c);
        }
        add("special", "zero, NaN and infinite inputs", v);
    }
    return families;
}

}  // namespace raystep
