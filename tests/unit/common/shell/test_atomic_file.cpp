// Writing (common/shell/atomic_file.hpp): a regular file is replaced whole or not at all, keeps
// its mode, and leaves no temporary file; several files are put in place all or none; one
// run's commit waits for another's.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <linux/fs.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <thread>

#include "tests/unit/support/scratch_files.hpp"

using namespace raystep;
using namespace scratch;

namespace {

// Stages and commits several outputs, the way publish() does.
std::string write_several(const std::vector<std::pair<std::string, std::string>>& files,
                          const std::function<void()>& before_writing = [] {})
{
    std::vector<Output> outputs;
    for (const auto& [path, bytes] : files) outputs.push_back({{"--out", path}, resolve_output(path), bytes, true});
    before_writing();
    try {
        write_outputs(outputs);
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}

// chattr +i / -i; false where the file system or the user cannot.
bool set_immutable(const std::string& path, bool on)
{
    const int fd = ::open(path.c_str(), O_RDONLY);
    int flags = 0;
    bool done = fd >= 0 && ::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0;
    flags = on ? flags | FS_IMMUTABLE_FL : flags & ~FS_IMMUTABLE_FL;
    done = done && ::ioctl(fd, FS_IOC_SETFLAGS, &flags) == 0;
    if (fd >= 0) ::close(fd);
    return done;
}

}  // namespace

TEST_CASE("a write replaces the old file whole, and leaves only the file")
{
    const fs::path dir = fresh_folder("replace");
    const std::string path = (dir / "a.txt").string();
    write_file_atomically(path, "first version\n");
    write_file_atomically(path, "second\n");
    CHECK(read(path) == "second\n");
    CHECK(entries(dir) == 1);
    fs::remove_all(dir);
}

TEST_CASE("a new file follows the umask; a replaced file keeps its mode")
{
    const fs::path dir = fresh_folder("modes");
    const mode_t saved = ::umask(027);
    const std::string fresh = (dir / "new.txt").string();
    write_file_atomically(fresh, "x\n");
    CHECK(mode_of(fresh) == 0640);
    ::umask(saved);
    const std::string secret = (dir / "secret.txt").string();
    write_file_atomically(secret, "first\n");
    REQUIRE(::chmod(secret.c_str(), 0600) == 0);
    write_file_atomically(secret, "second\n");
    CHECK(mode_of(secret) == 0600);
    REQUIRE(::chmod(secret.c_str(), 0664) == 0);
    write_file_atomically(secret, "third\n");
    CHECK(mode_of(secret) == 0664);
    CHECK(read(secret) == "third\n");
    fs::remove_all(dir);
}

TEST_CASE("a name as long as a name may be is written (the temporary name is short)")
{
    const fs::path dir = fresh_folder("long-name");
    const std::string path = (dir / (std::string(251, 'n') + ".png")).string();  // 255 bytes
    CHECK(error_of(path, "x") == "");
    CHECK(read(path) == "x");
    CHECK(entries(dir) == 1);
    fs::remove_all(dir);
}

TEST_CASE("a failed temporary file says so, and where")
{
    CHECK(error_of("/proc/version", "x") ==
          "cannot write /proc/version: cannot create a temporary file in /proc: No such file or directory");
}

TEST_CASE("several files are all or nothing: a failed rename swaps back the ones already done")
{
    const fs::path dir = fresh_folder("all-or-nothing");
    const std::string image = (dir / "x.png").string(), fresh = (dir / "new.txt").string();
    const std::string json = (dir / "x.json").string();
    write_file_atomically(image, "old image\n");
    // A folder, not empty, made where the JSON goes once the paths were checked.
    const std::string error = write_several({{image, "new image\n"}, {fresh, "a new file\n"}, {json, "{}\n"}},
                                            [&] { fs::create_directories(dir / "x.json" / "inside"); });
    CHECK(error == "cannot write " + json + ": Is a directory");
    CHECK(read(image) == "old image\n");
    CHECK_FALSE(fs::exists(fresh));
    CHECK(fs::exists(dir / "x.json" / "inside"));
    CHECK(entries(dir) == 2);  // x.png and the folder x.json: no temporary file
    fs::remove_all(dir);
}

TEST_CASE("an immutable second file: the first is not replaced, and no second name is needed")
{
    const fs::path dir = fresh_folder("immutable");
    const std::string image = (dir / "x.png").string(), json = (dir / "x.json").string();
    write_file_atomically(image, "old image\n");
    write_file_atomically(json, "{}\n");
    if (!set_immutable(json, true)) {
        MESSAGE("skipped: chattr +i does not work here (needs root and a file system that has it)");
        fs::remove_all(dir);
        return;
    }
    const std::string error = write_several({{image, "new image\n"}, {json, "{\"new\": 1}\n"}});
    set_immutable(json, false);
    CHECK(error == "cannot write " + json + ": Operation not permitted");
    CHECK(read(image) == "old image\n");
    CHECK(read(json) == "{}\n");
    CHECK(entries(dir) == 2);
    fs::remove_all(dir);
}

TEST_CASE("all committed: every file new, nothing else left")
{
    const fs::path dir = fresh_folder("all-committed");
    const std::string image = (dir / "x.png").string();
    write_file_atomically(image, "old\n");
    CHECK(write_several({{image, "new\n"}, {(dir / "x.json").string(), "{}\n"}}) == "");
    CHECK(read(image) == "new\n");
    CHECK(read(dir / "x.json") == "{}\n");
    CHECK(entries(dir) == 2);
    fs::remove_all(dir);
}

TEST_CASE("links: a dangling one creates its target, a loop is an error, the link stays")
{
    const fs::path dir = fresh_folder("links");
    fs::create_symlink("made.txt", dir / "dangling");
    CHECK(error_of((dir / "dangling").string(), "made\n") == "");
    CHECK(fs::is_symlink(dir / "dangling"));
    CHECK(read(dir / "made.txt") == "made\n");
    fs::create_symlink("loop", dir / "loop");
    CHECK(error_of((dir / "loop").string(), "x") ==
          "cannot write " + (dir / "loop").string() + ": Too many levels of symbolic links");
    CHECK(fs::is_symlink(dir / "loop"));
    CHECK(entries(dir) == 3);
    fs::remove_all(dir);
}

TEST_CASE("a write through a symbolic link replaces the file it points to, not the link")
{
    const fs::path dir = fresh_folder("symlink");
    fs::create_directories(dir / "real");
    write_file_atomically((dir / "real" / "a.txt").string(), "old\n");
    fs::create_symlink(dir / "real" / "a.txt", dir / "link.txt");
    write_file_atomically((dir / "link.txt").string(), "new\n");
    CHECK(fs::is_symlink(dir / "link.txt"));
    CHECK(read(dir / "real" / "a.txt") == "new\n");
    CHECK(entries(dir) == 2);           // the folder and the link: no temporary file
    CHECK(entries(dir / "real") == 1);  // the temporary file was made beside the real one
    fs::remove_all(dir);
}

TEST_CASE("with stdout closed, a temporary file does not become descriptor 1")
{
    const fs::path dir = fresh_folder("fd1");
    const Target target = resolve_output((dir / "x.png").string());
    const int saved = ::dup(STDOUT_FILENO);
    REQUIRE(saved >= 0);
    ::close(STDOUT_FILENO);
    std::string error;
    {
        const StagedFile staged(target, "x");
        struct stat st {};
        error = ::fstat(STDOUT_FILENO, &st) == 0 ? "descriptor 1 is open" : "";
    }
    ::dup2(saved, STDOUT_FILENO);
    ::close(saved);
    CHECK(error == "");
    fs::remove_all(dir);
}

TEST_CASE("a staged file changes nothing until committed, and goes if never committed")
{
    const fs::path dir = fresh_folder("staged");
    const std::string path = (dir / "b.txt").string();
    write_file_atomically(path, "old\n");
    const Target target = resolve_output(path);
    {
        const StagedFile staged(target, "new\n");
        CHECK(read(path) == "old\n");
        CHECK(entries(dir) == 2);  // the target and the temporary file
    }
    CHECK(read(path) == "old\n");
    CHECK(entries(dir) == 1);
    fs::remove_all(dir);
}

TEST_CASE("failures name the path and the reason, and change nothing")
{
    const fs::path dir = fresh_folder("failures");
    CHECK(error_of((dir / "missing" / "x").string(), "x") ==
          "cannot write " + (dir / "missing" / "x").string() + ": No such file or directory");
    CHECK(error_of(dir.string(), "x") == "cannot write " + dir.string() + ": Is a directory");
    write_file_atomically((dir / "plain").string(), "a file\n");
    CHECK(error_of((dir / "plain" / "x").string(), "x") ==
          "cannot write " + (dir / "plain" / "x").string() + ": Not a directory");
    CHECK(entries(dir) == 1);
    fs::remove_all(dir);
}

TEST_CASE("a run's commit waits while another holds the folder, so pairs of files stay pairs")
{
    const fs::path dir = fresh_folder("lock");
    const std::string image = (dir / "x.png").string();
    write_file_atomically(image, "old\n");
    interrupt::install_once();  // this thread writes the files; the other only commits here
    const int folder = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    REQUIRE(::flock(folder, LOCK_EX) == 0);  // another run, in the middle of its commit
    std::thread writer([&] { write_file_atomically(image, "new\n"); });
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    CHECK(read(image) == "old\n");
    ::close(folder);  // the other run is done
    writer.join();
    CHECK(read(image) == "new\n");
    CHECK(entries(dir) == 1);
    fs::remove_all(dir);
}
