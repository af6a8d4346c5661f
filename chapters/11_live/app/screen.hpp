// The SDL side of the window: the window, its renderer and a streaming texture of RGB bytes
// (what an Image holds), opened and closed in one place; and the keys by name.
#pragma once

#include <SDL.h>

#include <cstdlib>
#include <string>

#include "common/image/image.hpp"
#include "common/shell/errors.hpp"

namespace raystep::live {

// A variable set to something: an empty one names nothing, and SDL takes it as unset.
inline bool set_in_environment(const char* name)
{
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0';
}

// With SDL's X11 driver: a lost connection to the display ends the program with one line on
// stderr and exit code 1 (chapters/11_live/app/lost_display.cpp).
void end_on_lost_display();

class Screen {
public:
    Screen(int width, int height)
    {
        // Without a display SDL falls back to drivers that draw nowhere (and its probes print
        // on stderr): a window nobody sees would run until killed. A driver named in
        // SDL_VIDEODRIVER is taken as asked.
        const bool named = set_in_environment("SDL_VIDEODRIVER");
        if (!named && !set_in_environment("DISPLAY") && !set_in_environment("WAYLAND_DISPLAY"))
            throw IoError("cannot open a window: no display (neither DISPLAY nor WAYLAND_DISPLAY is set)");
        if (SDL_Init(SDL_INIT_VIDEO) != 0) fail("cannot open a window (is there a display?)");
        const std::string driver = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
        if (!named && (driver == "offscreen" || driver == "dummy")) {
            close();
            throw IoError("cannot open a window: no display (SDL found only its " + driver + " driver)");
        }
        window_ = SDL_CreateWindow(RAYSTEP_CHAPTER, SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height, 0);
        if (window_ == nullptr) fail("cannot open a window");
        if (driver == "x11") end_on_lost_display();
        renderer_ = SDL_CreateRenderer(window_, -1, 0);
        if (renderer_ == nullptr) fail("cannot draw in the window");
        texture_ = SDL_CreateTexture(renderer_, SDL_PIXELFORMAT_RGB24, SDL_TEXTUREACCESS_STREAMING, width, height);
        if (texture_ == nullptr) fail("cannot make the window's texture");
    }
    Screen(const Screen&) = delete;
    Screen& operator=(const Screen&) = delete;
    ~Screen() { close(); }

    // The image, whole, on screen (one copy into the texture, one draw, one flip).
    void show(const Image& image)
    {
        SDL_UpdateTexture(texture_, nullptr, image.bytes().data(), image.width() * 3);
        SDL_RenderClear(renderer_);
        SDL_RenderCopy(renderer_, texture_, nullptr, nullptr);
        SDL_RenderPresent(renderer_);
    }

    void set_title(const std::string& title) { SDL_SetWindowTitle(window_, title.c_str()); }

private:
    [[noreturn]] void fail(const std::string& what)
    {
        const std::string why = SDL_GetError();
        close();
        throw IoError(what + ": " + why);
    }

    void close()
    {
        if (texture_ != nullptr) SDL_DestroyTexture(texture_);
        if (renderer_ != nullptr) SDL_DestroyRenderer(renderer_);
        if (window_ != nullptr) SDL_DestroyWindow(window_);
        texture_ = nullptr;
        renderer_ = nullptr;
        window_ = nullptr;
        SDL_Quit();
    }

    SDL_Window* window_ = nullptr;
    SDL_Renderer* renderer_ = nullptr;
    SDL_Texture* texture_ = nullptr;
};

// SDL's keys under the names chapters/11_live/controls.hpp knows ("" for any other key).
struct KeyName {
    SDL_Keycode code;
    const char* name;
};
inline constexpr KeyName kKeys[] = {
    {SDLK_w, "w"}, {SDLK_a, "a"}, {SDLK_s, "s"}, {SDLK_d, "d"}, {SDLK_e, "e"}, {SDLK_q, "q"},
    {SDLK_UP, "up"}, {SDLK_DOWN, "down"}, {SDLK_LEFT, "left"}, {SDLK_RIGHT, "right"},
    {SDLK_PLUS, "plus"}, {SDLK_EQUALS, "plus"}, {SDLK_KP_PLUS, "plus"}, {SDLK_MINUS, "minus"},
    {SDLK_KP_MINUS, "minus"}, {SDLK_r, "r"}, {SDLK_p, "p"}, {SDLK_h, "h"}, {SDLK_F5, "f5"}, {SDLK_ESCAPE, "escape"},
    {SDLK_1, "1"}, {SDLK_2, "2"}, {SDLK_3, "3"}, {SDLK_4, "4"}, {SDLK_5, "5"}, {SDLK_6, "6"},
};

inline std::string key_name(SDL_Keycode code)
{
    for (const KeyName& k : kKeys)
        if (k.code == code) return k.name;
    return "";
}

inline SDL_Keycode key_code(const std::string& name)
{
    for (const KeyName& k : kKeys)
        if (name == k.name) return k.code;
    return SDLK_UNKNOWN;
}

}  // namespace raystep::live
