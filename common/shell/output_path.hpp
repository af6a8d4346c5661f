// Where an output path really leads, decided before anything is written:
//   - every symbolic link is followed, as Unix tools do (`echo > link` writes the link's
//     target): a link to a file replaces that file, a dangling link creates its target, and
//     a loop of links is an error. The link itself is never replaced.
//   - an existing regular file is replaced (keeping its mode); a missing one is created in
//     its folder, which must exist.
//   - a character device (/dev/null, /dev/full, a terminal) is written in place; so is a pipe
//     (a FIFO, or /dev/stdout into `| head`), but only one a program is reading: with none,
//     the write would wait for ever. Anything else (a folder, a block device, a socket) is
//     refused, naming what it is.
// Two outputs are the same file when they resolve to the same device and inode (or, for a
// file still to be created, the same folder and name), whatever their spelling.
// Introduced in chapter 01.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "common/shell/errors.hpp"

namespace raystep {

[[noreturn]] inline void cannot_write(const std::string& path, const std::string& reason)
{
    throw IoError("cannot write " + printable(path) + ": " + reason);
}

[[noreturn]] inline void cannot_write(const std::string& path, int error)
{
    cannot_write(path, std::strerror(error));
}

struct OutputTarget {
    enum class Kind { new_file, regular_file, device, pipe };
    std::string given;  // as the user wrote it: what messages name
    std::string file;   // the path to write, every symbolic link followed
    std::string folder; // where the temporary file goes (the file's own folder) ...
    std::string shown_folder;  // ... as messages name it (relative when the path was)
    Kind kind = Kind::new_file;
    dev_t device = 0;   // identity: the file's, or for a new file its folder's ...
    ino_t inode = 0;
    std::string name;   // ... with its name in that folder
    mode_t mode = 0;    // an existing file's permissions and owner, which a replacement keeps
    uid_t owner = 0;
    gid_t group = 0;

    bool written_in_place() const { return kind == Kind::device || kind == Kind::pipe; }
    bool same_file_as(const OutputTarget& other) const
    {
        return !written_in_place() && !other.written_in_place() && device == other.device &&
               inode == other.inode && name == other.name;
    }
};

namespace detail {

inline std::string folder_of(const std::string& path)
{
    const std::size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

inline std::string name_of(const std::string& path)
{
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

inline std::string real_path(const std::string& path)
{
    char* real = ::realpath(path.c_str(), nullptr);
    if (real == nullptr) return path;
    std::string result = real;
    std::free(real);
    return result;
}

// A FIFO: writable only while some program has it open for reading. Opening it without
// O_NONBLOCK would wait for a reader; with it, no reader is ENXIO at once (POSIX open()).
inline void check_pipe_has_reader(const std::string& given, const std::string& path)
{
    const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0 && errno == ENXIO) cannot_write(given, "a pipe (FIFO) that no program is reading");
    if (fd < 0) cannot_write(given, errno);
    ::close(fd);
}

inline void describe_existing(OutputTarget& t, const std::string& path, const struct stat& st)
{
    if (S_ISDIR(st.st_mode)) cannot_write(t.given, EISDIR);
    if (S_ISBLK(st.st_mode)) cannot_write(t.given, "a block device, not a regular file");
    if (S_ISSOCK(st.st_mode)) cannot_write(t.given, "a socket, not a regular file");
    t.device = st.st_dev;
    t.inode = st.st_ino;
    if (S_ISCHR(st.st_mode)) {
        t.kind = OutputTarget::Kind::device;
        t.file = path;
    } else if (S_ISFIFO(st.st_mode)) {
        t.kind = OutputTarget::Kind::pipe;
        t.file = path;
        check_pipe_has_reader(t.given, path);
    } else if (S_ISREG(st.st_mode)) {
        t.kind = OutputTarget::Kind::regular_file;
        t.file = real_path(path);  // also through /proc/self/fd's links to files
        t.folder = folder_of(t.file);
        t.shown_folder = real_path(folder_of(path)) == t.folder ? folder_of(path) : t.folder;
        t.mode = st.st_mode & 07777;
        t.owner = st.st_uid;
        t.group = st.st_gid;
    } else {
        cannot_write(t.given, "not a regular file");
    }
}

inline void describe_new(OutputTarget& t, const std::string& path)
{
    t.name = name_of(path);
    if (t.name.empty() || t.name == "." || t.name == "..") cannot_write(t.given, EISDIR);
    const std::string folder = folder_of(path);
    struct stat st {};
    if (::stat(folder.c_str(), &st) != 0) cannot_write(t.given, errno);
    if (!S_ISDIR(st.st_mode)) cannot_write(t.given, ENOTDIR);
    // /dev/stdout leads to /proc/self/fd/1; missing there means the descriptor is closed.
    const std::string real_folder = real_path(folder);
    if (real_folder.rfind("/proc/", 0) == 0 && name_of(real_folder) == "fd")
        cannot_write(t.given, "file descriptor " + printable(t.name) + " is closed");
    t.kind = OutputTarget::Kind::new_file;
    t.device = st.st_dev;
    t.inode = st.st_ino;
    t.folder = real_folder;
    t.shown_folder = folder;
    t.file = t.folder + (t.folder == "/" ? "" : "/") + t.name;
}

}  // namespace detail

// Follows `path` to what would be written; throws IoError for a target that cannot be.
inline OutputTarget resolve_output(const std::string& path)
{
    OutputTarget t;
    t.given = path;
    std::string current = path;
    for (int links = 0;; ++links) {
        struct stat st {};
        if (::stat(current.c_str(), &st) == 0) {
            detail::describe_existing(t, current, st);
            return t;
        }
        if (errno != ENOENT) cannot_write(path, errno);  // ELOOP: a loop of links
        // Missing, or a dangling link: follow the link by hand to the file it would create.
        struct stat link {};
        if (::lstat(current.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) {
            detail::describe_new(t, current);
            return t;
        }
        if (links >= 40) cannot_write(path, ELOOP);  // Linux's own limit (path_resolution(7))
        std::string target(static_cast<std::size_t>(link.st_size) + 256, '\0');
        const ssize_t n = ::readlink(current.c_str(), target.data(), target.size());
        if (n < 0) cannot_write(path, errno);
        target.resize(static_cast<std::size_t>(n));
        if (target[0] == '/') {
            current = target;
        } else {
            current = detail::folder_of(current).append("/").append(target);
        }
    }
}

// One output of a run and how messages name it: by its flag ("--out", "--json"), or, for a
// file a chapter writes beside its image, by what it is ("written beside --out").
struct NamedOutput {
    std::string role;
    std::string path;

    std::string describe() const
    {
        const bool flag = role.rfind("--", 0) == 0;
        return flag ? role + " '" + printable(path) + "'" : "'" + printable(path) + "' (" + role + ")";
    }
};

// Resolves every output; throws UsageError when two are one file under two names (the
// second would silently replace the first), IoError when one cannot be written at all.
inline std::vector<OutputTarget> resolve_outputs(const std::vector<NamedOutput>& outputs)
{
    std::vector<OutputTarget> targets;
    for (const NamedOutput& output : outputs) {
        OutputTarget t = resolve_output(output.path);
        for (std::size_t i = 0; i < targets.size(); ++i)
            if (t.same_file_as(targets[i]))
                throw UsageError(output.describe() + " is the same file as " +
                                 outputs[i].describe());
        targets.push_back(std::move(t));
    }
    return targets;
}

}  // namespace raystep
