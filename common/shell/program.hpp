// The skeleton of every chapter's main(): parse the command line, run, and turn failures into
// one line on stderr and an exit code: 2 for bad input (UsageError, and the tracer's
// SettingError: a render setting it cannot use); 1 for a file that cannot be written
// (IoError), for memory that ran out, or anything else the machine refused;
// 3 for the program's own mistake (std::logic_error: a built-in scene that fails validation,
// a NaN colour), which no input of the user's can fix. Around that: the signals that end a
// program, and what they undo first (first below), and stdout as a stream whose every write
// is checked (CheckedStdout).
// Introduced in chapter 01.
#pragma once

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <string_view>

#include "common/maths/checks.hpp"
#include "common/shell/errors.hpp"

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

namespace raystep {

namespace detail {

// Writes all of `bytes` to `fd`, retrying short writes; returns 0 or the errno that stopped it.
inline int write_all(int fd, std::string_view bytes)
{
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return errno;
        if (n == 0) return ENOSPC;
        done += static_cast<std::size_t>(n);
    }
    return 0;
}

}  // namespace detail

// stdout as a program's report needs it: every write checked, and the reason of the first
// that failed kept (a full disk behind `> file`, a closed stdout after `>&-`). The standard
// stream only remembers that something failed, and errno is long overwritten by the time
// the program asks. Installed by run_program (common/shell/program.hpp) for the whole run.
// On a terminal each line is written when it ends, as stdio would; elsewhere in blocks.
// When one of the run's outputs is stdout itself (--json /dev/stdout | jq), the report is
// not printed: stdout carries the file (g_report_muted, set by check_outputs).

inline std::atomic<bool> g_report_muted{false};

class CheckedStdout : public std::streambuf {
public:
    CheckedStdout() : line_by_line_(::isatty(STDOUT_FILENO) != 0) {}

    // 0, or the errno of the first write that failed.
    int error() const { return error_; }

protected:
    int_type overflow(int_type c) override
    {
        if (traits_type::eq_int_type(c, traits_type::eof()))
            return sync() == 0 ? traits_type::not_eof(c) : traits_type::eof();
        buffer_[used_++] = traits_type::to_char_type(c);
        const bool line_end = line_by_line_ && traits_type::to_char_type(c) == '\n';
        if ((used_ == sizeof buffer_ || line_end) && sync() != 0) return traits_type::eof();
        return c;
    }

    int sync() override
    {
        if (used_ > 0 && error_ == 0 && !g_report_muted.load())
            error_ = detail::write_all(STDOUT_FILENO, {buffer_, used_});
        used_ = 0;
        return error_ == 0 ? 0 : -1;
    }

private:
    char buffer_[1 << 15] = {};
    std::size_t used_ = 0;
    int error_ = 0;
    bool line_by_line_;
};

// Puts std::cout back as it was, however the run ends.
class StdoutSwap {
public:
    explicit StdoutSwap(std::streambuf* replacement) : saved_(std::cout.rdbuf(replacement)) {}
    StdoutSwap(const StdoutSwap&) = delete;
    StdoutSwap& operator=(const StdoutSwap&) = delete;
    ~StdoutSwap()
    {
        std::cout.flush();
        std::cout.rdbuf(saved_);
    }

private:
    std::streambuf* saved_;
};

// The exit code and the line on stderr for the exception being handled.
inline int report_failure(const std::string& name)
{
    const auto say = [&](const std::string& line, int code) {
        std::cout.flush();  // what was printed before the failure comes before its line
        std::cerr << name << line << '\n';
        return code;
    };
    try {
        // cppcheck-suppress rethrowNoCurrentException ; called only inside run_program's catch
        throw;
    } catch (const UsageError& e) {
        return say(std::string(": error: ") + e.what(), 2);
    } catch (const SettingError& e) {  // a tracer's setting out of its range (common/maths/checks.hpp)
        return say(std::string(": error: ") + e.what(), 2);
    } catch (const IoError& e) {
        return say(std::string(": error: ") + e.what(), 1);
    } catch (const std::logic_error& e) {
        return say(std::string(": internal error (a bug in the program, not in your input): ") + e.what(), 3);
    } catch (const std::bad_alloc&) {
        return say(": error: out of memory (try a smaller --size)", 1);  // a large --size on a small machine
    } catch (const std::exception& e) {
        return say(std::string(": internal error: ") + e.what(), 1);
    }
}

// The report (and chapter 03's table, chapter 10's timings) is written to stdout, and a
// write there can fail as any other: a full disk behind `> file`, a closed stdout (`>&-`).
// A pipe whose reader has gone (`| head -1`) ends the program quietly by SIGPIPE, as for any
// Unix tool, unless SIGPIPE is ignored: then the write fails with EPIPE and is reported like
// the others.
template <typename Body>
int run_program(const std::string& name, Body&& body)
{
    interrupt::install_once();  // from this thread, the one that writes the files
    CheckedStdout out;
    const StdoutSwap swap(&out);
    try {
        const int code = body();
        std::cout.flush();
        if (out.error() != 0)
            throw IoError(std::string("cannot write the report to stdout: ") + std::strerror(out.error()));
        return code;
    } catch (const std::exception&) {
        return report_failure(name);
    }
}

}  // namespace raystep
