// What the tests of the file writer share: a fresh folder of their own under the temporary
// folder, a file's bytes, how many entries a folder holds, the message a write ends with,
// and a child process with a /dev of its own for the writes that name a device.
#pragma once

#include <sched.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iterator>
#include <string>

#include "common/shell/atomic_file.hpp"

namespace scratch {

namespace fs = std::filesystem;

inline fs::path fresh_folder(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("raystep-test-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

inline std::string read(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::size_t entries(const fs::path& dir)
{
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

inline mode_t mode_of(const std::string& path)
{
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 ? st.st_mode & 07777 : 0;
}

// "" when the write succeeds, else its message.
inline std::string error_of(const std::string& path, const std::string& bytes)
{
    try {
        raystep::write_file_atomically(path, bytes);
    } catch (const raystep::IoError& e) {
        return e.what();
    }
    return "";
}

// A tmpfs over /dev in a mount namespace of this process alone, with the usual nodes.
inline bool private_dev()
{
    if (::unshare(CLONE_NEWNS) != 0 || ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
        ::mount("raystep-private-dev", "/dev", "tmpfs", 0, "mode=755") != 0)
        return false;
    for (const auto& [name, minor] : {std::pair{"null", 3}, {"zero", 5}, {"full", 7}, {"random", 8}, {"urandom", 9}})
        ::mknod(("/dev/" + std::string(name)).c_str(), S_IFCHR | 0666, makedev(1, static_cast<unsigned>(minor)));
    ::mknod("/dev/tty", S_IFCHR | 0666, makedev(5, 0));
    return ::symlink("/proc/self/fd", "/dev/fd") == 0 && ::symlink("/proc/self/fd/1", "/dev/stdout") == 0;
}

inline std::string dev_listing()
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator("/dev")) names.push_back(e.path().filename().string() + (e.is_symlink() ? " l" : e.is_character_file() ? " c" : " ?"));
    std::sort(names.begin(), names.end());
    std::string s;
    for (const std::string& n : names) s += n + ";";
    return s;
}

// Runs `body` in a child process with a /dev of its own (as root; elsewhere /dev is not
// writable anyway), so that a write that wrongly lands in /dev damages nothing. Returns
// what `body` returns, or "SKIP: ..." where no private /dev can be made.
inline std::string in_private_dev(const std::function<std::string()>& body)
{
    int channel[2];
    if (::pipe(channel) != 0) return "SKIP: no pipe";
    const pid_t child = ::fork();
    if (child == 0) {
        const std::string result = ::geteuid() == 0 && !private_dev() ? "SKIP: no /dev of its own here" : body();
        [[maybe_unused]] const ssize_t written = ::write(channel[1], result.data(), result.size());
        ::_exit(0);
    }
    ::close(channel[1]);
    std::string result;
    char buffer[4096];
    for (ssize_t n; (n = ::read(channel[0], buffer, sizeof buffer)) > 0;) result.append(buffer, static_cast<std::size_t>(n));
    ::close(channel[0]);
    ::waitpid(child, nullptr, 0);
    return result;
}

}  // namespace scratch
