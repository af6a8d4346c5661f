// Chapter 11's two key tables agree: every key an event script may name (controls.hpp) is a key
// of SDL's that the window knows (screen.hpp), both ways, so a key that works in a script
// works on the keyboard too. Needs SDL2's headers, no display.
#include <doctest/doctest.h>

#include <string>

#include "chapters/11_live/controls.hpp"
#include "chapters/11_live/app/screen.hpp"

using namespace raystep::live;

TEST_CASE("the window knows every key of the scripts, and names each of its keys as the scripts do")
{
    for (const KeyControl& k : kKeyControls) {
        const std::string name(k.key);
        CAPTURE(name);
        CHECK(key_code(name) != SDLK_UNKNOWN);
        CHECK(key_name(key_code(name)) == name);
    }
    for (const KeyName& k : kKeys) {
        CAPTURE(k.name);
        CHECK(control_for_key(k.name));
    }
    CHECK(key_name(SDLK_6) == "6");  // the sixth scene, chapter 09's glass
    CHECK(control_for_key(key_name(SDLK_6))->scene == 5);
}
