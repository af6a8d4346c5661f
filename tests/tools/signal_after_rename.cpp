// A library to preload into a program (LD_PRELOAD): right after the program's first rename that
// succeeds (rename() or renameat2()), it sends the program SIGTERM, as a signal that arrived
// between one rename and the next of a run that publishes two files would.
// tests/programs/signal_between_renames.sh uses it.
#include <dlfcn.h>
#include <signal.h>

#include <atomic>

namespace {

std::atomic<bool> g_sent{false};

int after_rename(int result)
{
    if (result == 0 && !g_sent.exchange(true)) ::raise(SIGTERM);
    return result;
}

template <typename Function>
Function next(const char* name)
{
    return reinterpret_cast<Function>(::dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" int rename(const char* from, const char* to)
{
    static const auto real = next<int (*)(const char*, const char*)>("rename");
    return after_rename(real(from, to));
}

extern "C" int renameat2(int from_folder, const char* from, int to_folder, const char* to, unsigned flags)
{
    static const auto real = next<int (*)(int, const char*, int, const char*, unsigned)>("renameat2");
    return after_rename(real(from_folder, from, to_folder, to, flags));
}
