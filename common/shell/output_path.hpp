// Where an output path leads, decided before any work, and the rule for each kind of place:
//   - a regular file, or a name not yet taken in a folder, links followed as `echo > link`
//     follows them: written to a temporary file beside it, then renamed into place.
//   - one of the program's own descriptors (/dev/stdout, /dev/fd/N, /proc/self/fd/N, or a
//     link to one): written through that descriptor, as `cat` writes its stdout.
//   - a character device (/dev/null, a terminal), a named pipe (FIFO) or another program's
//     descriptor: opened now, once, as `>` opens it, and written in place; a FIFO nobody
//     reads is refused now, as a write to it would wait for ever.
//   - anything else (a folder, a block device, a socket, a closed descriptor) is refused.
// Only a regular file is renamed over, and only beside one is there room for more files.
// Two outputs are one place when they lead to one device and inode (for a file still to be
// made, one folder and name), whatever their spelling.
// Introduced in chapter 01.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <memory>
#include <string>

#include "common/shell/errors.hpp"

namespace raystep {

struct Target {
    std::string given;         // as the user wrote it: what messages name
    std::string file;          // a regular file: its path, links followed
    std::shared_ptr<int> fd;   // anything else: the descriptor it is written through
    dev_t device = 0;          // identity: the file's, or a new file's folder's with its name
    ino_t inode = 0;
    std::string name;
    bool exists = false;  // a regular file there now, whose mode and owner are kept
    mode_t mode = 0;
    uid_t owner = 0;
    gid_t group = 0;

    bool is_file() const { return fd == nullptr; }
    bool same_place_as(const Target& o) const { return device == o.device && inode == o.inode && name == o.name; }
};

namespace detail {

inline std::string folder_of(const std::string& path)
{
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

inline std::string name_of(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

inline std::string join(const std::string& folder, const std::string& name)
{
    return folder + (folder == "/" ? "" : "/") + name;
}

// A descriptor above 0-2: with stdout closed, a new file would otherwise become fd 1 and
// the report printed would go into it.
inline int above_standard_streams(int fd)
{
    if (fd < 0 || fd > STDERR_FILENO) return fd;
    const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, STDERR_FILENO + 1);
    const int error = errno;
    ::close(fd);
    errno = error;
    return moved;
}

inline void keep_descriptor(Target& t, int fd)
{
    if (fd < 0) cannot_write(t.given, errno);
    t.fd = std::shared_ptr<int>(new int(fd), [](const int* p) { ::close(*p); delete p; });
    struct stat st {};
    ::fstat(fd, &st);
    if (S_ISDIR(st.st_mode)) cannot_write(t.given, EISDIR);
    t.device = st.st_dev;
    t.inode = st.st_ino;
}

// The folder of `path`, every link in it resolved; it must exist and be a folder.
inline std::string real_folder(const Target& t, const std::string& path)
{
    const std::unique_ptr<char, decltype(&std::free)> real(::realpath(folder_of(path).c_str(), nullptr), &std::free);
    struct stat st {};
    if (!real || ::stat(real.get(), &st) != 0) cannot_write(t.given, errno);
    if (!S_ISDIR(st.st_mode)) cannot_write(t.given, ENOTDIR);
    return real.get();
}

// The process whose descriptors `folder` lists (/proc/PID/fd, /proc/PID/task/TID/fd), or 0.
inline long descriptor_folder_pid(const std::string& folder)
{
    if (folder.rfind("/proc/", 0) != 0 || name_of(folder) != "fd") return 0;
    char* rest = nullptr;
    const long pid = std::strtol(folder.c_str() + 6, &rest, 10);
    const std::string after = rest;  // "/fd" or "/task/TID/fd"
    return after == "/fd" || (after.rfind("/task/", 0) == 0 && after.find('/', 6) == after.size() - 3) ? pid : 0;
}

inline void own_descriptor(Target& t, const std::string& name)
{
    const bool number = !name.empty() && name.size() < 10 && name.find_first_not_of("0123456789") == std::string::npos;
    const int n = number ? std::atoi(name.c_str()) : -1;
    const int flags = n < 0 ? -1 : ::fcntl(n, F_GETFL);
    if (flags < 0) cannot_write(t.given, "file descriptor " + printable(name) + " is closed");
    if ((flags & O_ACCMODE) == O_RDONLY) cannot_write(t.given, "file descriptor " + name + " is open for reading only");
    keep_descriptor(t, ::fcntl(n, F_DUPFD_CLOEXEC, STDERR_FILENO + 1));
}

// Opened as `>` opens a path, without making a file; O_NONBLOCK makes a FIFO without a
// reader fail at once (ENXIO, POSIX open()), and is then taken off, so that writes wait.
inline void open_in_place(Target& t, const std::string& path, bool fifo)
{
    const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0 && errno == ENXIO && fifo) cannot_write(t.given, "a pipe (FIFO) that no program is reading");
    if (fd >= 0) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    keep_descriptor(t, above_standard_streams(fd));
}

// Why the temporary file for `t` cannot be made: for a new file, as writing it would fail
// (permission, space); for a file there already, about the temporary file and its folder.
[[noreturn]] inline void cannot_stage(const Target& t, int error)
{
    if (!t.exists) cannot_write(t.given, error);
    cannot_write(t.given, "cannot create a temporary file in " + printable(folder_of(t.file)) + ": " +
                              std::strerror(error));
}

// A regular file there (`st`) or to be made: its folder must take the temporary file.
inline void file_in(Target& t, const std::string& folder, const std::string& name, const struct stat* st)
{
    t.file = join(folder, name);
    t.exists = st != nullptr;
    if (::access(folder.c_str(), W_OK | X_OK) != 0) cannot_stage(t, errno);
    struct stat here {};
    if (!t.exists) ::stat(folder.c_str(), &here);  // a new file: the folder, with the name
    const struct stat& id = t.exists ? *st : here;
    t.device = id.st_dev;
    t.inode = id.st_ino;
    t.name = t.exists ? "" : name;
    t.mode = id.st_mode & 07777;
    t.owner = id.st_uid;
    t.group = id.st_gid;
}

}  // namespace detail

// Follows `given` a link at a time (to Linux's limit of 40, path_resolution(7)) to where it
// leads. Throws IoError for a place that cannot be written.
inline Target resolve_output(const std::string& given)
{
    Target t;
    t.given = given;
    std::string path = given;
    for (int links = 0; links <= 40; ++links) {
        const std::string folder = detail::real_folder(t, path), name = detail::name_of(path);
        if (name.empty() || name == "." || name == "..") cannot_write(given, EISDIR);
        const std::string full = detail::join(folder, name);
        const long pid = detail::descriptor_folder_pid(folder);  // another's: its link followed
        struct stat st {};
        if (pid == ::getpid()) {
            detail::own_descriptor(t, name);
        } else if ((pid != 0 ? ::stat(full.c_str(), &st) : ::lstat(full.c_str(), &st)) != 0) {
            if (errno != ENOENT || pid != 0) cannot_write(given, errno);
            detail::file_in(t, folder, name, nullptr);
        } else if (S_ISLNK(st.st_mode)) {
            std::string target(static_cast<std::size_t>(st.st_size) + 256, '\0');
            const ssize_t n = ::readlink(full.c_str(), target.data(), target.size());
            if (n <= 0) cannot_write(given, n < 0 ? errno : ENOENT);
            target.resize(static_cast<std::size_t>(n));
            path = target[0] == '/' ? target : detail::join(folder, target);
            continue;
        } else if (S_ISREG(st.st_mode) && pid == 0) {
            detail::file_in(t, folder, name, &st);
        } else if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode) || pid != 0) {
            detail::open_in_place(t, full, S_ISFIFO(st.st_mode));
        } else {
            cannot_write(given, S_ISDIR(st.st_mode)   ? std::strerror(EISDIR)
                                : S_ISBLK(st.st_mode) ? "a block device, not a regular file"
                                                      : "a socket, not a regular file");
        }
        return t;
    }
    cannot_write(given, ELOOP);
}

// One output of a run and how messages name it: by its flag ("--out", "--json"), or, for a
// file a chapter writes beside its image, by what it is ("written beside --out").
struct NamedOutput {
    std::string role;
    std::string path;

    std::string describe() const
    {
        std::string quoted = "'";  // appended, not `"'" + ...`: g++ 12 warns falsely on that
        quoted += printable(path);
        quoted += '\'';
        return role.rfind("--", 0) == 0 ? role + " " + quoted : quoted + " (" + role + ")";
    }
};

}  // namespace raystep
