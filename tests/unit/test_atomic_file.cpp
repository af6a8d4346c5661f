// Atomic file writes (common/shell/atomic_file.hpp): the old file or the whole new one, never half,
// never a temporary file left behind, never a device node replaced.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

#include "common/shell/atomic_file.hpp"

using namespace raystep;
namespace fs = std::filesystem;

namespace {

fs::path fresh_folder(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() /
                         ("raystep-test-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string read(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t entries(const fs::path& dir)
{
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

std::string error_of(const std::string& path, const std::string& bytes)
{
    try {
        write_file_atomically(path, bytes);
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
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

namespace {

mode_t mode_of(const std::string& path)
{
    struct stat st {};
    REQUIRE(::stat(path.c_str(), &st) == 0);
    return st.st_mode & 07777;
}

}  // namespace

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

TEST_CASE("committing several files is all or nothing: a failed rename puts the others back")
{
    const fs::path dir = fresh_folder("all-or-nothing");
    const std::string image = (dir / "x.png").string();
    const std::string fresh = (dir / "new.txt").string();
    const std::string json = (dir / "x.json").string();
    write_file_atomically(image, "old image\n");
    StagedFile a(image, "new image\n");
    StagedFile b(fresh, "a new file\n");
    StagedFile c(json, "{}\n");
    // Now a folder, not empty, where the JSON goes: its rename must fail.
    fs::create_directories(dir / "x.json" / "inside");
    try {
        commit_all({&a, &b, &c});
        FAIL("the commit succeeded");
    } catch (const IoError& e) {
        CHECK(std::string(e.what()).rfind("cannot write " + json + ": ", 0) == 0);
    }
    CHECK(read(image) == "old image\n");
    CHECK_FALSE(fs::exists(fresh));
    CHECK(entries(dir) == 2);  // x.png and the folder x.json: no staged or kept file
    fs::remove_all(dir);
}

TEST_CASE("all committed: every file new, nothing else left")
{
    const fs::path dir = fresh_folder("all-committed");
    const std::string image = (dir / "x.png").string();
    write_file_atomically(image, "old\n");
    StagedFile a(image, "new\n");
    StagedFile b((dir / "x.json").string(), "{}\n");
    commit_all({&a, &b});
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

TEST_CASE("the same file under two names is found; two different files are not")
{
    const fs::path dir = fresh_folder("same-file");
    fs::create_directories(dir / "sub");
    const std::string a = (dir / "a.png").string();
    const auto same = [&](const std::string& other) {
        try {
            resolve_outputs({{"--out", a}, {"--json", other}});
        } catch (const UsageError&) {
            return true;
        }
        return false;
    };
    CHECK(same((dir / "sub" / ".." / "a.png").string()));
    CHECK(same((dir / "." / "a.png").string()));
    CHECK_FALSE(same((dir / "sub" / "a.png").string()));
    write_file_atomically(a, "x");
    fs::create_symlink(a, dir / "link.png");
    CHECK(same((dir / "link.png").string()));
    fs::create_hard_link(a, dir / "hard.png");
    CHECK(same((dir / "hard.png").string()));
    CHECK_FALSE(same("/dev/null"));
    fs::remove_all(dir);
}

TEST_CASE("with stdout closed, a staged file does not become descriptor 1")
{
    const fs::path dir = fresh_folder("fd1");
    const int saved = ::dup(STDOUT_FILENO);
    REQUIRE(saved >= 0);
    ::close(STDOUT_FILENO);
    std::string error;
    {
        StagedFile staged((dir / "x.png").string(), "x");
        struct stat st {};
        error = ::fstat(STDOUT_FILENO, &st) == 0 ? "descriptor 1 is open" : "";
    }
    ::dup2(saved, STDOUT_FILENO);
    ::close(saved);
    CHECK(error == "");
    fs::remove_all(dir);
}

TEST_CASE("staged files: nothing appears before commit, nothing stays if never committed")
{
    const fs::path dir = fresh_folder("staged");
    const std::string path = (dir / "b.txt").string();
    write_file_atomically(path, "old\n");
    {
        StagedFile staged(path, "new\n");
        CHECK(read(path) == "old\n");
        CHECK(entries(dir) == 2);  // the target and the staged temporary file
    }                              // dropped without commit
    CHECK(read(path) == "old\n");
    CHECK(entries(dir) == 1);
    StagedFile staged(path, "new\n");
    staged.commit();
    staged.commit();  // a second commit is harmless
    CHECK(read(path) == "new\n");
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

TEST_CASE("a pipe nobody reads is refused at once; a block device is named")
{
    const fs::path dir = fresh_folder("fifo");
    const std::string fifo = (dir / "fifo").string();
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    CHECK(error_of(fifo, "x") == "cannot write " + fifo + ": a pipe (FIFO) that no program is reading");
    CHECK(entries(dir) == 1);
    // With a reader (this test, through a descriptor that never blocks), it is written.
    const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
    REQUIRE(reader >= 0);
    CHECK(error_of(fifo, "through") == "");
    char got[16] = {};
    CHECK(::read(reader, got, sizeof got) == 7);
    CHECK(std::string(got) == "through");
    ::close(reader);
    fs::remove_all(dir);
}

TEST_CASE("a device is written in place, and /dev/full stays a device")
{
    CHECK(error_of("/dev/full", "bytes") == "cannot write /dev/full: No space left on device");
    struct stat st {};
    REQUIRE(::stat("/dev/full", &st) == 0);
    CHECK(S_ISCHR(st.st_mode));
    CHECK(error_of("/dev/null", "bytes") == "");
    REQUIRE(::stat("/dev/null", &st) == 0);
    CHECK(S_ISCHR(st.st_mode));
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
    CHECK(entries(dir / "real") == 1);  // the staged file was made beside the real one
    fs::remove_all(dir);
}
