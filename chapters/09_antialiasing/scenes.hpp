// Chapter 09's scenes: chapter 07's gallery (through the one adapter to chapter 07).
#pragma once

#include <string>

#include "chapters/09_antialiasing/radiance.hpp"

namespace raystep {

inline Scene scene_named(const std::string& name)
{
    (void)name;
    return gallery_scene();
}

}  // namespace raystep
