// A scene as POV-Ray 3.7's scene description language: the pieces povray.hpp writes, put
// together. Part of the scene-file library that common/scene/scene_files.hpp declares.
#include "common/scene/scene_files.hpp"

#include <string>

#include "common/scene/povray.hpp"

namespace raystep {

//! region povray_scene
// The whole file: the settings, the background, the camera, the lights and the objects.
std::string povray_scene(const Scene& scene, const Camera& camera, const PovSettings& s)
{
    std::string text = joined({pov_preamble(camera, s), "background { ", pov_colour(scene.background, s.lighting),
                               " }\n", pov_camera(camera)});
    if (s.lighting != PovLighting::flat)
        for (const PointLight& l : scene.lights) text += pov_light(l, s.lighting);
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) text += pov_object(scene, i, s);
    return text;
}
//! endregion

}  // namespace raystep
