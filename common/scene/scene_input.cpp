// --scene-file PATH, for every chapter from 04 on: the file's bytes read (at most
// kSceneFileMaxBytes, so /dev/zero ends too; a folder or a pipe refused), its text turned into
// a scene (scene_file.cpp), and the check that this chapter can draw what it holds. Part of
// the scene-file library that common/scene/scene_files.hpp declares.
#include "common/scene/scene_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <string>

#include "common/maths/checks.hpp"
#include "common/scene/json_tree.hpp"

namespace raystep {

namespace scene_input_detail {

// Closes the file however the read ends.
struct FileDescriptor {
    int fd;
    ~FileDescriptor()
    {
        if (fd >= 0) ::close(fd);
    }
};

[[noreturn]] inline void cannot_read(const std::string& path, const std::string& why)
{
    throw SettingError("cannot read scene file " + json_detail::quoted(path, 200) + ": " + why);
}

// Opened without waiting (a pipe with no writer would block the open for ever), and refused
// unless it is something a read ends on: a folder, a pipe or a socket is not a scene file.
inline int open_for_reading(const std::string& path)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) cannot_read(path, std::strerror(errno));
    struct stat st {};
    const bool looked = ::fstat(fd, &st) == 0;
    const int error = errno;
    const char* refused = !looked                ? std::strerror(error)
                          : S_ISDIR(st.st_mode)  ? "it is a folder, not a file"
                          : S_ISFIFO(st.st_mode) ? "it is a pipe, not a file"
                          : S_ISSOCK(st.st_mode) ? "it is a socket, not a file"
                                                 : nullptr;
    if (refused == nullptr && ::fcntl(fd, F_SETFL, 0) != 0) refused = std::strerror(errno);  // reads may wait again
    if (refused != nullptr) {
        ::close(fd);
        cannot_read(path, refused);
    }
    return fd;
}

}  // namespace scene_input_detail

// The file's bytes, refused past the size limit before more are read.
std::string read_scene_bytes(const std::string& path)
{
    const scene_input_detail::FileDescriptor file{scene_input_detail::open_for_reading(path)};
    std::string bytes;
    char buffer[1 << 16];
    for (;;) {
        const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) scene_input_detail::cannot_read(path, std::strerror(errno));
        if (n == 0) return bytes;
        bytes.append(buffer, static_cast<std::size_t>(n));
        if (bytes.size() > kSceneFileMaxBytes)
            throw SettingError(json_detail::escaped(path, 200) + ": larger than " +
                               std::to_string(kSceneFileMaxBytes >> 20) + " MiB, the most a scene file may be");
    }
}

int chapter_number(const std::string& program)
{
    const bool numbered = program.size() >= 2 && program[0] >= '0' && program[0] <= '9' && program[1] >= '0' &&
                          program[1] <= '9';
    return numbered ? (program[0] - '0') * 10 + (program[1] - '0') : 0;
}

// The scene of --scene-file PATH, if this chapter can draw it.
SceneFile scene_file_for(const std::string& path, const std::string& program)
{
    const std::string name = json_detail::escaped(path, 200);
    SceneFile file;
    try {
        file = read_scene_text(read_scene_bytes(path));
    } catch (const SceneFileError& e) {
        throw SettingError(name + ": " + e.what());
    }
    if (const std::optional<std::string> beyond = beyond_chapter(file, chapter_number(program), program))
        throw SettingError(name + ": " + *beyond);
    return file;
}

}  // namespace raystep
