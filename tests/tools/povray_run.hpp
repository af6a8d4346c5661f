// Running POV-Ray (Debian's povray, 3.7) on a scene the chapters export with --export-pov
// (povray_scene, common/scene/scene_files.hpp): inside a folder of ours, with HOME pointed there too, so that
// nothing it reads or writes lies outside it; one ray a pixel (-A), no window (-D), a PNG. Its
// own statistics say how long it traced the image, apart from starting up, reading the scene
// and building its bounding boxes. Used by tests/tools/povray_compare.cpp, which compares
// POV-Ray's pictures with ours.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <stb/stb_image.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/image/image.hpp"
#include "common/shell/errors.hpp"

extern char** environ;

namespace raystep {

// The program `name` as the shell would find it on PATH, or "" when it is not installed.
inline std::string find_on_path(const std::string& name)
{
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
        struct stat st {};
        if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(candidate.c_str(), X_OK) == 0)
            return candidate;
    }
    return "";
}

// The environment of this process with HOME replaced.
inline std::vector<std::string> environment_with_home(const std::string& home)
{
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
        if (std::strncmp(*e, "HOME=", 5) != 0) env.emplace_back(*e);
    env.push_back("HOME=" + home);
    return env;
}

// Runs `program` with `args` in `folder`, stdout and stderr into `log`; its exit status
// (-1: killed by a signal).
inline int run_in(const std::string& folder, const std::string& program, const std::vector<std::string>& args,
                  const std::string& log)
{
    std::vector<std::string> argv_text{program};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv, envp;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env = environment_with_home(folder);
    for (std::string& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addchdir_np(&actions, folder.c_str());
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    pid_t pid = 0;
    const int error = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) throw IoError("cannot run " + program + ": " + std::strerror(error));
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) throw IoError("cannot wait for " + program + ": " + std::strerror(errno));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct PovRayRun {
    double trace_seconds = 0.0;  // what POV-Ray's statistics call its trace time
    std::string log;             // everything it printed
};

inline std::string read_text(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The PNG POV-Ray wrote, decoded to 8-bit RGB.
inline Image read_png(const std::string& path)
{
    int w = 0, h = 0, channels = 0;
    const std::unique_ptr<unsigned char, void (*)(void*)> pixels(stbi_load(path.c_str(), &w, &h, &channels, 3),
                                                                 stbi_image_free);
    if (!pixels) throw IoError("cannot decode " + path + ": " + stbi_failure_reason());
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const unsigned char* p = pixels.get() + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                                                         static_cast<std::size_t>(x));
            image.set_bytes(x, y, p[0], p[1], p[2]);
        }
    return image;
}

//! region run_povray
// POV-Ray's command line: the scene, the PNG, the size, no anti-aliasing, no window, threads.
inline PovRayRun run_povray(const std::string& povray, const std::string& folder, const std::string& scene,
                            const std::string& image, int width, int height, int threads)
{
    const std::vector<std::string> args{"+I" + scene, "+O" + image, "+FN", "+W" + std::to_string(width),
                                        "+H" + std::to_string(height), "-A", "-D", "+WT" + std::to_string(threads)};
    const std::string log = folder + "/povray.log";
    const int status = run_in(folder, povray, args, log);
    PovRayRun run{0.0, read_text(log)};
    std::smatch m;
    if (status != 0 || !std::regex_search(run.log, m, std::regex("Trace Time:[^(]*\\(([0-9.]+) seconds\\)")))
        throw IoError("povray failed on " + folder + "/" + scene + " (exit " + std::to_string(status) +
                      "); its log is " + log);
    run.trace_seconds = std::stod(m[1].str());
    return run;
}
//! endregion

}  // namespace raystep
