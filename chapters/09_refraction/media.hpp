// Chapter 09: which medium a ray is in. A ray carries the list of transparent objects it is
// inside, innermost last; its medium is the last one's (or air, index 1, when the list is
// empty). At a hit, the facing test says whether the ray enters or leaves the object: entering
// adds it to the list, leaving takes it out, wherever it is (objects may overlap, and the ray
// may leave one that is not the innermost). The index before the surface is n1, after it n2.
// This is The Ray Tracer Challenge's list of containers, kept along the path instead of being
// rebuilt from every intersection of the ray: our closest-hit search finds only the nearest.
#pragma once

#include <array>
#include <cstddef>

#include "common/maths/vec.hpp"

namespace raystep {

inline constexpr float kAirIndex = 1.0f;  // the camera and the lights are in air

//! region media
struct Media {
    static constexpr std::size_t kMost = 8;  // nested deeper than this, the innermost are forgotten
    struct Medium {
        int object;
        float index;
        vec3 absorption;  // per unit length, Beer-Lambert
    };
    std::array<Medium, kMost> inside{};
    std::size_t count = 0;

    float index() const { return count == 0 ? kAirIndex : inside[count - 1].index; }
    vec3 absorption() const { return count == 0 ? vec3(0.0f) : inside[count - 1].absorption; }

    // The index on the far side of the surface of `object`: crossed(...).index(), without
    // building the list (the innermost medium left once `object`'s entries are gone).
    float index_after(int object, float index, bool entering) const
    {
        if (entering) return count == kMost ? this->index() : index;
        for (std::size_t i = count; i-- > 0;)
            if (inside[i].object != object) return inside[i].index;
        return kAirIndex;
    }

    // The media after crossing the surface of `object` (refractive index `index`), entering
    // it or leaving it.
    Media crossed(int object, float index, bool entering, vec3 absorption = vec3(0.0f)) const
    {
        Media after = *this;
        if (entering) {
            if (after.count == kMost) return after;  // too deep: keep the outer media
            after.inside[after.count++] = {object, index, absorption};
            return after;
        }
        std::size_t kept = 0;
        for (std::size_t i = 0; i < count; ++i)
            if (inside[i].object != object) after.inside[kept++] = inside[i];
        after.count = kept;
        return after;
    }
};
//! endregion

// The indices on both sides of a surface: n1 where the ray is, n2 where it goes.
struct IndexPair {
    float n1;
    float n2;
};

inline IndexPair indices_at(const Media& media, int object, float index, bool entering)
{
    return {media.index(), media.index_after(object, index, entering)};
}

}  // namespace raystep
