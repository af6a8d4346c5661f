// Writing a file so that readers see the old version or the whole new one, never half:
// write a temporary file beside the target, flush it to disk, then rename it over the target
// (rename is atomic within one file system on POSIX). A target that is a device or a pipe
// (/dev/stdout, /dev/full) is written in place instead: renaming over it would replace the
// device node itself; an existing file behind a symbolic link is replaced where it lies.
//
// StagedFile splits this in two, for a program that writes several files: first stage each
// one (everything that can fail for want of space or permission happens here), then commit
// them all (only the renames). A run that fails while staging leaves nothing behind.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/shell/errors.hpp"

namespace raystep {

namespace detail {

[[noreturn]] inline void cannot_write(const std::string& path, int error)
{
    throw IoError("cannot write " + printable(path) + ": " + std::strerror(error));
}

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

// A target that exists and is not a regular file. A character device or a pipe is written in
// place, since there is nothing to replace and renaming a file over a device node would
// destroy it (as root, /dev is writable); anything else is refused before any temporary
// file exists.
inline void write_in_place(const std::string& path, std::string_view bytes, mode_t mode)
{
    if (S_ISDIR(mode)) cannot_write(path, EISDIR);
    if (!S_ISCHR(mode) && !S_ISFIFO(mode))
        throw IoError("cannot write " + printable(path) + ": not a regular file, a device or a pipe");
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) cannot_write(path, errno);
    const int error = write_all(fd, bytes);
    // close() may report a deferred write error: count it too.
    if (::close(fd) != 0 && error == 0) cannot_write(path, errno);
    if (error != 0) cannot_write(path, error);
}

}  // namespace detail

class StagedFile {
public:
    // Writes `bytes` to a temporary file beside `path` and flushes it (or, for a device or a
    // pipe, writes them there now). Throws IoError, leaving nothing behind.
    StagedFile(std::string path, std::string_view bytes) : path_(std::move(path))
    {
        struct stat existing {};
        if (::stat(path_.c_str(), &existing) == 0) {
            if (!S_ISREG(existing.st_mode)) {
                detail::write_in_place(path_, bytes, existing.st_mode);
                return;
            }
            // An existing file reached through a symbolic link (/dev/stdout redirected to a
            // file, a link into another folder): replace the file it points to, beside it,
            // not the link itself (as root, /dev/stdout would otherwise become a PNG).
            if (char* real = ::realpath(path_.c_str(), nullptr)) {
                target_ = real;
                std::free(real);
            }
        }
        if (target_.empty()) target_ = path_;
        std::string pattern = target_ + ".tmp-XXXXXX";
        std::vector<char> name(pattern.begin(), pattern.end());
        name.push_back('\0');
        const int fd = ::mkstemp(name.data());
        if (fd < 0) detail::cannot_write(path_, errno);
        temp_ = name.data();

        int error = detail::write_all(fd, bytes);
        if (error == 0 && (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0)) error = errno;
        if (::close(fd) != 0 && error == 0) error = errno;
        if (error != 0) {
            discard();
            detail::cannot_write(path_, error);
        }
    }

    StagedFile(const StagedFile&) = delete;
    StagedFile& operator=(const StagedFile&) = delete;
    ~StagedFile() { discard(); }

    // Puts the staged file in place of `path`. Throws IoError (the old file, if any, stays).
    void commit()
    {
        if (temp_.empty()) return;  // written in place already, or committed
        if (::rename(temp_.c_str(), target_.c_str()) != 0) {
            const int error = errno;
            discard();
            detail::cannot_write(path_, error);
        }
        temp_.clear();
    }

private:
    void discard() noexcept
    {
        if (!temp_.empty()) ::unlink(temp_.c_str());
        temp_.clear();
    }

    std::string path_;    // as the user gave it (for messages)
    std::string target_;  // the file to replace: path_, or where its symbolic links lead
    std::string temp_;  // the staged file not yet renamed; empty when there is none
};

inline void write_file_atomically(const std::string& path, std::string_view bytes)
{
    StagedFile(path, bytes).commit();
}

}  // namespace raystep
