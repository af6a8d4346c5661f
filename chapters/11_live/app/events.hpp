// Event scripts (--events FILE): what a learner would do, written down, one event a line:
//   FRAME key NAME      press a key (names as in chapters/11_live/controls.hpp: w, up, p, 3 ...)
//   FRAME drag DX DY    move the mouse DX, DY pixels with the left button held
//   FRAME quit          close the window
// FRAME is the frame after which the event comes (non-decreasing); '#' starts a comment.
// The window pushes each event into SDL's own queue when that many frames have been shown;
// the headless run applies it to the camera before drawing the next frame.
#pragma once

#include <cstddef>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "chapters/11_live/controls.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/errors.hpp"

namespace raystep::live {

// A script is read a line at a time, and bounded: a line past kMaxEventLine characters (a
// binary file, /dev/zero) or a script of more than kMaxEvents events is an error, not held.
inline constexpr std::size_t kMaxEventLine = 4096;
inline constexpr std::size_t kMaxEvents = 100000;

struct ScriptEvent {
    enum class Kind { key, drag, quit } kind = Kind::key;
    int frame = 0;
    std::string key;  // Kind::key
    int dx = 0, dy = 0;  // Kind::drag
    int line = 0;  // where it is in the script, for messages
};

// The start of a message about line `line` of script `name`.
inline std::string event_place(const std::string& name, int line)
{
    return "--events " + printable(name) + " line " + std::to_string(line) + ": ";
}

// The next line into `line`, without its newline; false at the end of the script.
inline bool next_script_line(std::istream& in, std::string& line, const std::string& name, int number)
{
    std::vector<char> buffer(kMaxEventLine + 1);
    in.getline(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    // The file buffer's read error (a folder, a failing disk) is caught by getline as badbit.
    if (in.bad()) throw UsageError("--events: cannot read '" + printable(name) + "': read error");
    const auto extracted = static_cast<std::size_t>(in.gcount());
    if (in.fail() && !in.eof())  // kMaxEventLine characters and still no newline
        throw UsageError(event_place(name, number) + "longer than " + std::to_string(kMaxEventLine) + " characters");
    if (in.fail()) return false;  // nothing left
    line.assign(buffer.data(), in.eof() ? extracted : extracted - 1);  // the newline is counted, not stored
    return true;
}

// One line's event; false for a blank line or a comment. A bad line is a UsageError.
inline bool parse_event_line(const std::string& line, const std::string& where, ScriptEvent& e)
{
    std::istringstream words(line.substr(0, line.find('#')));
    std::string frame, kind;
    if (!(words >> frame)) return false;
    try {
        e.frame = parse_int("frame", frame, 0, kMaxFrames);
    } catch (const UsageError& error) {
        throw UsageError(where + error.what());
    }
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
    return true;
}

// Reads a script; a bad line is a UsageError naming the file and the line. Frames may not go
// back, and nothing may follow a quit: it would never happen.
inline std::vector<ScriptEvent> parse_events(std::istream& in, const std::string& name)
{
    std::vector<ScriptEvent> events;
    std::string line;
    for (int number = 1; next_script_line(in, line, name, number); ++number) {
        const std::string where = event_place(name, number);
        ScriptEvent e;
        e.line = number;
        if (!parse_event_line(line, where, e)) continue;  // blank or comment
        if (!events.empty() && e.frame < events.back().frame)
            throw UsageError(where + "frame " + std::to_string(e.frame) + " comes before frame " +
                             std::to_string(events.back().frame));
        if (!events.empty() && events.back().kind == ScriptEvent::Kind::quit)
            throw UsageError(where + "comes after the quit on line " + std::to_string(events.back().line) +
                             ", so never happens");
        if (events.size() == kMaxEvents)
            throw UsageError(where + "more than " + std::to_string(kMaxEvents) + " events");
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
