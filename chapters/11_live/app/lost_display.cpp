// The one piece of Xlib in chapter 11, in a file of its own (Xlib's header defines macros such
// as None and Status that would leak into the rest). When the X server closes the window's
// connection (xkill, the server ending), Xlib calls its I/O error handler and then exits;
// its own prints two lines about requests. Ours prints the program's one line and exits 1.
#include "chapters/11_live/app/screen.hpp"

#ifdef RAYSTEP_HAVE_X11
#include <X11/Xlib.h>
#include <unistd.h>

namespace {

extern "C" int on_lost_display(Display*)
{
    // Only write() and _exit() here: the main thread is inside an Xlib call, and no file is
    // being written then (the screenshots are written between Xlib calls, by the same thread).
    static const char line[] =
        RAYSTEP_CHAPTER ": error: the window's display is gone (the window was killed, or its X server ended)\n";
    const ssize_t ignored = ::write(STDERR_FILENO, line, sizeof line - 1);
    (void)ignored;
    ::_exit(1);
    return 1;  // not reached (for the analysers: Xlib's handler type returns int)
}

}  // namespace

void raystep::live::end_on_lost_display() { XSetIOErrorHandler(on_lost_display); }
#else
void raystep::live::end_on_lost_display() {}
#endif
