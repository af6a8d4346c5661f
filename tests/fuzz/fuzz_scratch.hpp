// A private temporary folder for a fuzz target whose reader takes a path, not bytes
// (fuzz_obj.cpp): made once per process, with mkdtemp under $TMPDIR (or /tmp), and removed
// however the process ends.
//
// Why more than an atexit handler: a normal end (-max_total_time, -runs) runs atexit handlers,
// but libFuzzer ends a process that crashed, timed out, leaked or ran out of memory with
// _Exit, which runs none, and minimising a crash (-minimize_crash=1) starts hundreds of such
// processes. So making the folder also forks a watchdog: a small process that holds the
// reading end of a pipe whose writing end only the fuzzer has. However the fuzzer ends, even
// by SIGKILL, the kernel closes its end, the watchdog's read returns, and the watchdog removes
// the folder. On a normal end the atexit handler removes the folder first and writes one byte
// to say so, and the watchdog then leaves alone a name that another process may have reused.
// Call it from LLVMFuzzerInitialize, before libFuzzer starts any thread: fork copies only the
// thread that calls it, and a lock another thread held would stay held in the copy for ever.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace fuzz_scratch {

[[noreturn]] inline void broken(const char* what)
{
    std::perror(what);  // the harness itself cannot work: not a finding in the code under test
    std::abort();
}

// The watchdog's whole life: wait for the fuzzer to end, then remove what it left.
[[noreturn]] inline void watch(int from_fuzzer, const std::string& folder)
{
    // The signals a terminal or a CI runner sends to the whole process group (Ctrl-C, a
    // timeout's SIGTERM) end the fuzzer; the watchdog must outlive it to clean up.
    std::signal(SIGINT, SIG_IGN);
    std::signal(SIGTERM, SIG_IGN);
    std::signal(SIGHUP, SIG_IGN);
    // Not holding the fuzzer's stdout and stderr open: whoever reads its log through a pipe
    // would otherwise wait for the watchdog too.
    const int null = ::open("/dev/null", O_RDWR);
    for (int fd = 0; fd <= 2; ++fd) ::dup2(null, fd);
    char byte = 0;
    ssize_t n = 0;
    while ((n = ::read(from_fuzzer, &byte, 1)) < 0 && errno == EINTR) {
    }
    if (n <= 0) {  // the fuzzer ended without removing the folder
        std::error_code ignored;
        std::filesystem::remove_all(folder, ignored);
    }
    ::_exit(0);  // not exit(): no atexit handler of the fuzzer's, no leak check, in this copy
}

// The folder's path, made on the first call; later calls return the same one.
inline const std::string& folder(const char* name)
{
    static const std::string made = [name] {
        const char* tmp = std::getenv("TMPDIR");
        const std::string pattern =
            std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/" + name + ".XXXXXX";
        std::vector<char> path(pattern.begin(), pattern.end());
        path.push_back('\0');
        if (::mkdtemp(path.data()) == nullptr) broken("fuzz_scratch: mkdtemp");
        return std::string(path.data());
    }();
    static const bool watched = [] {
        int ends[2];
        // O_CLOEXEC: a program the fuzzer starts (libFuzzer's -fork runs itself again) must not
        // hold the writing end, or the watchdog would wait for that program as well.
        if (::pipe2(ends, O_CLOEXEC) != 0) broken("fuzz_scratch: pipe2");
        const pid_t pid = ::fork();
        if (pid < 0) broken("fuzz_scratch: fork");
        if (pid == 0) {
            ::close(ends[1]);
            watch(ends[0], made);
        }
        ::close(ends[0]);
        static int to_watchdog = ends[1];
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(made, ignored);
            const char removed = 'x';
            (void)!::write(to_watchdog, &removed, 1);
        });
        return true;
    }();
    (void)watched;
    return made;
}

// Writes `bytes` as the file at `path`, replacing what was there. Removed and made anew rather
// than truncated: ext4 writes a file out to the disk when it is closed after a truncation (so
// that a program replacing a file this way cannot leave it empty after a crash), which made
// each input wait for the disk (measured: a corpus of 888 inputs took 5.6 s with /tmp on ext4,
// 1.7 s on a tmpfs, and 2.5 s on ext4 with the files made anew, the machine busy).
inline void write_file(const std::string& path, std::string_view bytes)
{
    if (::unlink(path.c_str()) != 0 && errno != ENOENT) broken(("fuzz_scratch: " + path).c_str());
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) broken(("fuzz_scratch: writing " + path).c_str());
}

}  // namespace fuzz_scratch
