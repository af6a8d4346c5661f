// Event scripts (--events FILE): what a learner would do, written down, one event a line:
//   FRAME key NAME      press a key (names as in chapters/11_live/controls.hpp: w, up, p, 3 ...)
//   FRAME drag DX DY    move the mouse DX, DY pixels with the left button held
//   FRAME quit          close the window
// FRAME is the frame after which the event comes (non-decreasing); '#' starts a comment.
// The window pushes each event into SDL's own queue when that many frames have been shown;
// the headless run applies it to the camera before drawing the next frame.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "chapters/11_live/controls.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/errors.hpp"

namespace raystep::live {

struct ScriptEvent {
    enum class Kind { key, drag, quit } kind = Kind::key;
    int frame = 0;
    std::string key;  // Kind::key
    int dx = 0, dy = 0;  // Kind::drag
};

// Reads a script; a bad line is a UsageError naming the file and the line.
inline std::vector<ScriptEvent> parse_events(std::istream& in, const std::string& name)
{
    std::vector<ScriptEvent> events;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const std::string where = "--events " + printable(name) + " line " + std::to_string(number) + ": ";
        std::istringstream words(line.substr(0, line.find('#')));
        std::string frame, kind;
        if (!(words >> frame)) continue;  // blank or comment
        ScriptEvent e;
        try {
            e.frame = parse_int("frame", frame, 0, kMaxFrames);
        } catch (const UsageError& error) {
            throw UsageError(where + error.what());
        }
        if (!events.empty() && e.frame < events.back().frame)
            throw UsageError(std::string(where).append("frame ").append(frame).append(" comes before frame ")
                                 .append(std::to_string(events.back().frame)));
        words >> kind;
        std::string a, b, extra;
        words >> a >> b >> extra;
        if (kind == "key" && !a.empty() && b.empty() && control_for_key(a)) {
            e.kind = ScriptEvent::Kind::key;
            e.key = a;
        } else if (kind == "drag" && !b.empty() && extra.empty()) {
            e.kind = ScriptEvent::Kind::drag;
            try {
                e.dx = parse_int("dx", a, -10000, 10000);
                e.dy = parse_int("dy", b, -10000, 10000);
            } catch (const UsageError& error) {
                throw UsageError(where + error.what());
            }
        } else if (kind == "quit" && a.empty()) {
            e.kind = ScriptEvent::Kind::quit;
        } else {
            throw UsageError(where + "expected 'key NAME', 'drag DX DY' or 'quit', got '" + printable(line) + "'");
        }
        events.push_back(e);
    }
    return events;
}

// What an event does to the live state (the window turns SDL's events into these too).
inline void apply_event(LiveState& s, const ScriptEvent& e)
{
    if (e.kind == ScriptEvent::Kind::key) press(s, *control_for_key(e.key));
    else if (e.kind == ScriptEvent::Kind::drag) s.camera = dragged(s.camera, e.dx, e.dy);
    else s.quit = true;
}

inline std::vector<ScriptEvent> read_events(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw UsageError("--events: cannot read '" + printable(path) + "'");
    return parse_events(in, path);
}

}  // namespace raystep::live
