// The window's screenshots (P): each a new file in the --shots folder, 11_live-shot-001.png,
// -002 and on, under the first number free, never over a file that is there (a screenshot of
// an earlier session, or anything else). A screenshot is written whole to a hidden temporary
// file in that folder first, then given its name by link(), which, unlike rename(), fails
// rather than replace: two windows writing into one folder at once still take two names.
// (Where the file system has no hard links, FAT, a rename into a name checked free stands in.)
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

#include "common/shell/errors.hpp"
#include "common/shell/program.hpp"

namespace raystep::live {

// Checked before the window opens: --shots must name a folder that is there.
inline void check_shot_folder(const std::string& folder)
{
    struct stat s {};
    if (::stat(folder.c_str(), &s) != 0)
        throw UsageError("--shots: cannot use '" + printable(folder) + "': " + std::strerror(errno));
    if (!S_ISDIR(s.st_mode)) throw UsageError("--shots: '" + printable(folder) + "' is not a folder");
}

class ShotWriter {
public:
    explicit ShotWriter(std::string folder) : folder_(std::move(folder)) {}

    // The next screenshot's path (for messages; the number may still move on if taken).
    std::string next_path() const { return path_of(number_); }

    // Writes `png` under the first free name from the last one on and returns its path.
    // Throws IoError, leaving nothing behind.
    std::string write(std::string_view png)
    {
        std::string temp = folder_ + "/." RAYSTEP_CHAPTER "-shot-XXXXXX";
        int slot = -1;
        const int fd = interrupt::create_temporary(temp, slot);  // a fatal signal removes it
        if (fd < 0) fail(next_path(), errno);
        const auto discard = [&](const std::string& path, int error) {
            ::unlink(temp.c_str());
            interrupt::forget(slot);
            fail(path, error);
        };
        int error = detail::write_all(fd, png);  // common/shell/program.hpp
        if (error == 0 && ::fchmod(fd, 0666 & ~current_umask()) != 0) error = errno;  // mkstemp's is 0600
        if (error == 0 && ::fsync(fd) != 0) error = errno;
        if (::close(fd) != 0 && error == 0) error = errno;
        if (error != 0) discard(next_path(), error);
        for (;; ++number_) {
            if (number_ > kLastNumber) discard(folder_ + "/" RAYSTEP_CHAPTER "-shot-*.png", EEXIST);
            if (::link(temp.c_str(), next_path().c_str()) == 0) break;
            if (errno == EEXIST) continue;
            // A file system without hard links (FAT): the name is checked free just before.
            if (errno != EPERM && errno != EOPNOTSUPP) discard(next_path(), errno);
            if (::access(next_path().c_str(), F_OK) == 0) continue;
            if (::rename(temp.c_str(), next_path().c_str()) != 0) discard(next_path(), errno);
            break;
        }
        ::unlink(temp.c_str());
        interrupt::forget(slot);
        return path_of(number_++);
    }

private:
    static constexpr int kLastNumber = 999999;

    std::string path_of(int number) const
    {
        char name[48];
        std::snprintf(name, sizeof name, "/%s-shot-%03d.png", RAYSTEP_CHAPTER, number);
        return folder_ + name;
    }

    [[noreturn]] static void fail(const std::string& path, int error)
    {
        throw IoError("cannot write " + printable(path) + ": " + std::strerror(error));
    }

    // The umask can only be read by setting it; only the window's main thread makes files.
    static mode_t current_umask()
    {
        const mode_t mask = ::umask(022);
        ::umask(mask);
        return mask;
    }

    std::string folder_;
    int number_ = 1;
};

}  // namespace raystep::live
