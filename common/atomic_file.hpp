// Writing a file so that readers see the old version or the whole new one, never half:
// write a temporary file beside the target, flush it to disk, then rename it over the target
// (rename is atomic within one file system on POSIX).
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "common/errors.hpp"

namespace raystep {

inline void write_file_atomically(const std::string& path, std::string_view bytes)
{
    std::string temp = path + ".tmp-XXXXXX";
    std::vector<char> name(temp.begin(), temp.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) throw IoError("cannot write " + path + ": " + std::strerror(errno));
    temp = name.data();

    auto fail = [&](int error) {
        ::close(fd);
        ::unlink(temp.c_str());
        throw IoError("cannot write " + path + ": " + std::strerror(error));
    };
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail(n < 0 ? errno : ENOSPC);
        done += static_cast<std::size_t>(n);
    }
    if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) fail(errno);
    if (::close(fd) != 0) {
        const int error = errno;
        ::unlink(temp.c_str());
        throw IoError("cannot write " + path + ": " + std::strerror(error));
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        const int error = errno;
        ::unlink(temp.c_str());
        throw IoError("cannot write " + path + ": " + std::strerror(error));
    }
}

}  // namespace raystep
