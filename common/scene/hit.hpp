// The hit record: where along the ray the closest surface is, and which object it belongs to.
#pragma once

namespace raystep {

struct Hit {
    float t;     // ray parameter of the hit: the point is ray.at(t)
    int object;  // index of the object in the scene's list
};

}  // namespace raystep
