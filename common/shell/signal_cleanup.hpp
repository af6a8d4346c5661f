// What a signal that ends a program (Ctrl-C, kill, a closed terminal or pipe, a file size or
// CPU limit, a timer) must undo first: the temporary files not yet renamed, and a progress
// line on the terminal. The handler removes them, then ends the program by the same signal,
// so the shell still sees "killed by SIGTERM"; the faults only a bug raises (SIGSEGV, SIGBUS,
// SIGILL, SIGFPE, SIGABRT, SIGTRAP, SIGSYS) are left to the sanitizers, and a signal ignored
// at the start (nohup) stays ignored. The thread that installs the handlers (run_program's)
// writes the files: a signal that reaches another thread is passed on to it, so the handler
// never runs beside the code whose files it removes, and that thread holds signals back
// (Holdback) while it makes a temporary file or renames files: a signal comes before or
// after, never between. The handler calls only async-signal-safe functions (POSIX.1-2017,
// section 2.4.3).
// Introduced in chapter 01.
#pragma once

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <cstring>
#include <string>

namespace raystep::interrupt {

inline constexpr int kSlots = 64;
inline constexpr std::size_t kMaxPath = 4096;
inline constexpr std::size_t kMaxLine = 512;

inline std::atomic<bool> g_used[kSlots];  // slot i holds a file to remove, at g_paths[i]
inline char g_paths[kSlots][kMaxPath] = {};
inline char g_erase[kMaxLine] = {};  // what erases the progress line, "\r    \r"
inline std::atomic<std::size_t> g_erase_length{0};
inline pthread_t g_writer{};  // the thread that writes the files, and cleans up

inline const sigset_t& fatal_signals()
{
    static const sigset_t set = [] {
        sigset_t s;
        ::sigemptyset(&s);
        for (const int n : {SIGHUP, SIGINT, SIGQUIT, SIGPIPE, SIGALRM, SIGTERM, SIGUSR1, SIGUSR2,
                            SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF, SIGIO, SIGPWR, SIGSTKFLT})
            ::sigaddset(&s, n);
        for (int n = SIGRTMIN; n <= SIGRTMAX; ++n) ::sigaddset(&s, n);
        return s;
    }();
    return set;
}

extern "C" inline void on_fatal_signal(int signal_number)
{
    if (::pthread_equal(::pthread_self(), g_writer) == 0) {
        ::pthread_kill(g_writer, signal_number);  // held back there, if it is renaming
        return;
    }
    for (int i = 0; i < kSlots; ++i)
        if (g_used[i].load()) ::unlink(g_paths[i]);
    if (const std::size_t length = g_erase_length.load(); length > 0) {
        [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, g_erase, length);
    }
    ::signal(signal_number, SIG_DFL);
    ::raise(signal_number);  // delivered when the handler returns: the signal's default end
}

// Installs the handlers, once, and makes the calling thread the one that cleans up.
inline void install_once()
{
    [[maybe_unused]] static const bool installed = [] {
        g_writer = ::pthread_self();
        struct sigaction handler {};
        handler.sa_handler = on_fatal_signal;
        handler.sa_mask = fatal_signals();
        handler.sa_flags = SA_RESTART;  // a thread that passes a signal on goes on as it was
        for (int n = 1; n < NSIG; ++n) {
            struct sigaction old {};
            const bool ignored = ::sigaction(n, nullptr, &old) == 0 && old.sa_handler == SIG_IGN;
            if (::sigismember(&fatal_signals(), n) == 1 && !ignored) ::sigaction(n, &handler, nullptr);
        }
        return true;
    }();
}

// While one lives, the fatal signals wait on this thread (they are delivered when it ends).
class Holdback {
public:
    Holdback() { ::pthread_sigmask(SIG_BLOCK, &fatal_signals(), &saved_); }
    Holdback(const Holdback&) = delete;
    Holdback& operator=(const Holdback&) = delete;
    ~Holdback() { ::pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }

private:
    sigset_t saved_{};
};

// Makes a new file from `pattern` (its last six characters XXXXXX, replaced) that a fatal
// signal removes until forget(slot). Returns its descriptor, or -1 with errno set; `slot` is
// -1 when every slot is taken (the file then stays if a signal comes).
inline int create_temporary(std::string& pattern, int& slot)
{
    install_once();
    const Holdback held;  // no signal between making the file and remembering it
    const int fd = ::mkostemp(pattern.data(), O_CLOEXEC);
    slot = -1;
    for (int i = 0; i < kSlots && slot < 0 && fd >= 0 && pattern.size() < kMaxPath; ++i)
        if (!g_used[i].exchange(true)) {
            std::memcpy(g_paths[i], pattern.c_str(), pattern.size() + 1);
            slot = i;
        }
    return fd;
}

// The file was renamed or removed: no longer the handler's to remove.
inline void forget(int slot)
{
    if (slot >= 0 && slot < kSlots) g_used[slot].store(false);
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
