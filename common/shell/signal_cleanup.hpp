// What a program must undo when it is interrupted (Ctrl-C, kill, a closed terminal): the
// temporary files it has staged but not yet renamed, and a progress line on the terminal.
// On SIGINT, SIGTERM or SIGHUP the handler removes them, then dies of the same signal, so the
// shell still sees "killed by SIGTERM". A signal the program was started with ignored
// (nohup ignores SIGHUP) stays ignored.
//
// A handler may only call async-signal-safe functions (POSIX.1-2017, section 2.4.3): it reads
// fixed buffers filled in advance and calls unlink(), write(), sigaction() and raise().
// Introduced in chapter 01.
#pragma once

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <cstring>
#include <string>

namespace raystep::interrupt {

inline constexpr int kSlots = 32;
inline constexpr std::size_t kMaxPath = 4096;
inline constexpr std::size_t kMaxLine = 512;

// A slot is free (0), being filled (1), or holds a path to remove (2).
struct PathSlot {
    std::atomic<int> state{0};
    char path[kMaxPath] = {};
};

inline PathSlot g_paths[kSlots];
inline char g_erase[kMaxLine] = {};  // what erases the progress line, "\r    \r"
inline std::atomic<std::size_t> g_erase_length{0};

extern "C" inline void on_fatal_signal(int signal_number)
{
    for (PathSlot& slot : g_paths)
        if (slot.state.load() == 2) ::unlink(slot.path);
    const std::size_t length = g_erase_length.load();
    if (length > 0) {
        const ssize_t ignored = ::write(STDERR_FILENO, g_erase, length);
        (void)ignored;
    }
    struct sigaction fallback {};
    fallback.sa_handler = SIG_DFL;
    ::sigemptyset(&fallback.sa_mask);
    ::sigaction(signal_number, &fallback, nullptr);
    ::raise(signal_number);  // delivered when the handler returns: the signal's default end
}

inline void install_once()
{
    static const bool installed = [] {
        for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
            struct sigaction old {};
            if (::sigaction(signal_number, nullptr, &old) != 0 || old.sa_handler == SIG_IGN)
                continue;
            struct sigaction handler {};
            handler.sa_handler = on_fatal_signal;
            ::sigemptyset(&handler.sa_mask);
            for (const int other : {SIGINT, SIGTERM, SIGHUP}) ::sigaddset(&handler.sa_mask, other);
            ::sigaction(signal_number, &handler, nullptr);
        }
        return true;
    }();
    (void)installed;
}

// Marks `path` for removal on a signal; returns its slot for forget(), or -1 when the path
// is too long or every slot is taken (the file then stays if a signal comes).
inline int remove_on_signal(const std::string& path)
{
    if (path.size() >= kMaxPath) return -1;
    install_once();
    for (int i = 0; i < kSlots; ++i) {
        int expected = 0;
        if (!g_paths[i].state.compare_exchange_strong(expected, 1)) continue;
        std::memcpy(g_paths[i].path, path.c_str(), path.size() + 1);
        g_paths[i].state.store(2);
        return i;
    }
    return -1;
}

inline void forget(int slot)
{
    if (slot >= 0 && slot < kSlots) g_paths[slot].state.store(0);
}

// The text a signal writes to stderr to erase the progress line (empty: nothing to erase).
inline void set_erase_text(const std::string& text)
{
    g_erase_length.store(0);
    if (text.empty() || text.size() >= kMaxLine) return;
    std::memcpy(g_erase, text.c_str(), text.size() + 1);  // with its terminating NUL
    g_erase_length.store(text.size());
    install_once();
}

}  // namespace raystep::interrupt
