// Signals (common/shell/program.hpp): every signal that ends a program from outside
// removes the temporary files and ends the program by that signal; one that reaches another
// thread is passed on to the writing thread; one that comes while the files are renamed waits.
// Each case runs in a child process, which the signal ends.
#include <doctest/doctest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>

#include "tests/unit/support/scratch_files.hpp"

using namespace raystep;
using namespace scratch;

namespace {

// Runs `body` in a child process; returns the signal that ended it (0: it exited).
template <typename Body>
int signal_that_ends(Body body)
{
    const pid_t child = ::fork();
    if (child == 0) {
        const rlimit no_core{0, 0};  // SIGQUIT's default end writes a core file
        ::setrlimit(RLIMIT_CORE, &no_core);
        body();
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFSIGNALED(status) ? WTERMSIG(status) : 0;
}

}  // namespace

TEST_CASE("the signals that end a program from outside are all handled, the faults of a bug none")
{
    for (const int n : {SIGHUP, SIGINT, SIGQUIT, SIGPIPE, SIGALRM, SIGTERM, SIGUSR1, SIGUSR2, SIGXCPU, SIGXFSZ,
                        SIGVTALRM, SIGPROF, SIGIO, SIGPWR, SIGRTMIN, SIGRTMAX}) {
        CAPTURE(n);
        CHECK(::sigismember(&interrupt::fatal_signals(), n) == 1);
    }
    for (const int n : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT, SIGTRAP, SIGSYS, SIGCHLD, SIGWINCH, SIGCONT}) {
        CAPTURE(n);
        CHECK(::sigismember(&interrupt::fatal_signals(), n) == 0);
    }
}

TEST_CASE("each of them removes the temporary file first, then ends the program by itself")
{
    interrupt::install_once();
    const fs::path dir = fresh_folder("signals");
    for (int n = 1; n < NSIG; ++n) {
        if (::sigismember(&interrupt::fatal_signals(), n) != 1) continue;
        CAPTURE(n);
        CHECK(signal_that_ends([&] {
                  // The handler install_once() puts on every one of them (the test runner
                  // puts its own on SIGINT and SIGTERM around each test).
                  struct sigaction handler {};
                  handler.sa_handler = interrupt::on_fatal_signal;
                  handler.sa_mask = interrupt::fatal_signals();
                  ::sigaction(n, &handler, nullptr);
                  const Target target = resolve_output((dir / "x.png").string());
                  const StagedFile staged(target, "half an image");
                  ::raise(n);
              }) == n);
        CHECK(entries(dir) == 0);
        for (const auto& left : fs::directory_iterator(dir)) fs::remove(left.path());
    }
    fs::remove_all(dir);
}

TEST_CASE("a signal to another thread is passed on to the one that writes the files")
{
    interrupt::install_once();
    const fs::path dir = fresh_folder("signal-thread");
    CHECK(signal_that_ends([&] {
              const Target target = resolve_output((dir / "x.png").string());
              const StagedFile staged(target, "half an image");
              std::thread other([] { ::pthread_kill(::pthread_self(), SIGUSR1); });
              other.join();
              for (;;) ::pause();  // the handler ends the program here
          }) == SIGUSR1);
    CHECK(entries(dir) == 0);
    fs::remove_all(dir);
}

TEST_CASE("a signal that comes while the files are renamed waits until they are")
{
    interrupt::install_once();
    const fs::path dir = fresh_folder("signal-held");
    CHECK(signal_that_ends([&] {
              const interrupt::Holdback held;
              ::raise(SIGUSR2);
              write_file_atomically((dir / "after.txt").string(), "written\n");
          }) == SIGUSR2);
    CHECK(read(dir / "after.txt") == "written\n");
    CHECK(entries(dir) == 1);
    fs::remove_all(dir);
}
