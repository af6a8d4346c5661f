// Running POV-Ray (Debian's povray, 3.7) on a scene exported with povray_scene
// (common/scene/scene_files.hpp): inside a folder of ours, with HOME pointed there too, so that
// nothing it reads or writes lies outside it; one ray a pixel (-A), no window (-D), a PNG. Its own
// statistics say how long it traced the image, apart from starting up, reading the scene and
// building its bounding boxes, and how many rays it traced. Used by the bench
// (bench/povray_rows.hpp: POV-Ray's rows) and by tests/tools/povray_compare.cpp, which compares
// POV-Ray's pictures with ours.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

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

// A new, private folder in the temporary directory ($TMPDIR, else /tmp), removed with
// everything in it when this goes out of scope: at the end of the run, or when an error
// unwinds it.
class TemporaryFolder {
public:
    explicit TemporaryFolder(const std::string& prefix)
    {
        std::string pattern = (std::filesystem::temp_directory_path() / (prefix + ".XXXXXX")).string();
        if (!mkdtemp(pattern.data())) throw IoError("cannot make a temporary folder: " + std::string(std::strerror(errno)));
        path_ = pattern;
    }
    ~TemporaryFolder()
    {
        std::error_code ignored;  // nothing to do about a folder that cannot be removed
        std::filesystem::remove_all(path_, ignored);
    }
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;

    const std::string& path() const { return path_; }

private:
    std::string path_;
};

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

// The rays POV-Ray's render statistics count. Its "Rays" are the camera's, reflected and
// refracted ones together (not the shadow rays, which it counts apart as "Shadow Ray Tests");
// a line it leaves out, as it does for a count of 0, reads 0 here.
struct PovRayRays {
    std::uint64_t rays = 0, shadow = 0, reflected = 0, refracted = 0, transmitted = 0;

    std::uint64_t camera() const
    {
        const std::uint64_t others = reflected + refracted + transmitted;
        return rays > others ? rays - others : 0;
    }
    std::uint64_t total() const { return rays + shadow; }
};

struct PovRayRun {
    double trace_seconds = 0.0;  // what POV-Ray's statistics call its trace time
    // The threads it says traced, and the CPU time they used together (0 when not printed):
    // less than threads x trace time when they waited.
    int trace_threads = 0;
    double trace_cpu_seconds = 0.0;
    PovRayRays rays;
    std::string log;             // everything it printed
};

inline std::string read_text(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The last line of `text` that holds more than blanks (what a failing program said last).
inline std::string last_line(const std::string& text)
{
    std::string last;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
        if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
    return last;
}

// The number after `label` in POV-Ray's statistics (0 when the line is not there).
inline std::uint64_t povray_count(const std::string& log, const std::string& label)
{
    std::smatch m;
    if (!std::regex_search(log, m, std::regex("(^|\\n)" + label + ":[ \\t]+([0-9]+)"))) return 0;
    return std::stoull(m[2].str());
}

inline PovRayRays povray_rays(const std::string& log)
{
    return {povray_count(log, "Rays"), povray_count(log, "Shadow Ray Tests"), povray_count(log, "Reflected Rays"),
            povray_count(log, "Refracted Rays"), povray_count(log, "Transmitted Rays")};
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
    PovRayRun run{0.0, 0, 0.0, {}, read_text(log)};
    std::smatch m;
    if (status != 0 || !std::regex_search(run.log, m, std::regex("Trace Time:[^(]*\\(([0-9.]+) seconds\\)")))
        throw IoError("povray failed on " + folder + "/" + scene + " (exit " + std::to_string(status) +
                      "); its log, " + log + ", ends: " + last_line(run.log));
    run.trace_seconds = std::stod(m[1].str());
    if (std::regex_search(run.log, m, std::regex("Trace Time:[^(]*\\([0-9.]+ seconds\\)\\s*using ([0-9]+) thread\\(s\\) "
                                                 "with ([0-9.]+) CPU-seconds"))) {
        run.trace_threads = std::stoi(m[1].str());
        run.trace_cpu_seconds = std::stod(m[2].str());
    }
    run.rays = povray_rays(run.log);
    return run;
}
//! endregion

}  // namespace raystep
