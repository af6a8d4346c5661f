// Atomic file writes (common/shell/atomic_file.hpp): the old file or the whole new one, never half,
// never a temporary file left behind, never a device node replaced.
#include <doctest/doctest.h>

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
    struct stat st {};
    REQUIRE(::stat(path.c_str(), &st) == 0);
    CHECK((st.st_mode & 0777) == 0644);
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
