// Where an output leads (common/shell/output_path.hpp), and the rule for each kind of place:
// a descriptor of the program's own is written through, as cat writes its stdout; a device
// or a FIFO is opened once and written in place; nothing but a regular file is renamed over.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sstream>
#include <thread>

#include "tests/unit/support/scratch_files.hpp"

using namespace raystep;
using namespace scratch;

namespace {

std::string through(int fd) { return "/proc/self/fd/" + std::to_string(fd); }

std::string contents_of(int fd)
{
    std::string s(4096, '\0');
    const ssize_t n = ::pread(fd, s.data(), s.size(), 0);
    s.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return s;
}

}  // namespace

TEST_CASE("the same place under two names is found; two different places are not")
{
    const fs::path dir = fresh_folder("same-place");
    fs::create_directories(dir / "sub");
    const std::string a = (dir / "a.png").string();
    const auto same = [&](const std::string& other) { return resolve_output(a).same_place_as(resolve_output(other)); };
    CHECK(same((dir / "sub" / ".." / "a.png").string()));
    CHECK(same((dir / "." / "a.png").string()));
    CHECK_FALSE(same((dir / "sub" / "a.png").string()));
    write_file_atomically(a, "x");
    fs::create_symlink(a, dir / "link.png");
    CHECK(same((dir / "link.png").string()));
    fs::create_hard_link(a, dir / "hard.png");
    CHECK(same((dir / "hard.png").string()));
    CHECK_FALSE(same("/dev/null"));
    CHECK(resolve_output("/dev/null").same_place_as(resolve_output("/dev/null")));
    fs::remove_all(dir);
}

TEST_CASE("a pipe nobody reads is refused at once; a block device and a socket are named")
{
    const fs::path dir = fresh_folder("kinds");
    const std::string fifo = (dir / "fifo").string();
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    CHECK(error_of(fifo, "x") == "cannot write " + fifo + ": a pipe (FIFO) that no program is reading");
    const std::string socket_path = (dir / "socket").string();
    const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    socket_path.copy(address.sun_path, sizeof address.sun_path - 1);
    REQUIRE(::bind(s, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0);
    CHECK(error_of(socket_path, "x") == "cannot write " + socket_path + ": a socket, not a regular file");
    ::close(s);
    const std::string block = (dir / "block").string();
    if (::mknod(block.c_str(), S_IFBLK | 0600, makedev(7, 0)) == 0)
        CHECK(error_of(block, "x") == "cannot write " + block + ": a block device, not a regular file");
    CHECK(entries(dir) <= 3);  // nothing but what the test made
    fs::remove_all(dir);
}

TEST_CASE("a FIFO whose reader waits in open() gets every byte, checked long before it is written")
{
    const fs::path dir = fresh_folder("fifo-reader");
    const std::string fifo = (dir / "fifo").string();
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    std::string got;
    std::thread reader([&] {  // as `cat fifo > got.png &` does
        const int fd = ::open(fifo.c_str(), O_RDONLY);
        char buffer[256];
        for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) got.append(buffer, static_cast<std::size_t>(n));
        ::close(fd);
    });
    std::vector<Output> outputs;
    for (int tries = 0; outputs.empty() && tries < 500; ++tries) {  // until the reader is there
        try {
            outputs.push_back({{"--out", fifo}, resolve_output(fifo), "the image\n", true});
        } catch (const IoError&) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
    REQUIRE(outputs.size() == 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the render
    write_outputs(outputs);
    reader.join();
    CHECK(got == "the image\n");
    fs::remove_all(dir);
}

TEST_CASE("a device is written in place, and /dev/full stays a device, with nothing beside it")
{
    const std::string result = in_private_dev([] {
        return error_of("/dev/full", "bytes") + "\n" + error_of("/dev/null", "bytes") + "\n" + dev_listing();
    });
    if (result.rfind("SKIP: ", 0) == 0) {
        MESSAGE(result);
        return;
    }
    std::istringstream lines(result);
    std::string full, null, listing;
    std::getline(lines, full);
    std::getline(lines, null);
    std::getline(lines, listing);
    CHECK(full == "cannot write /dev/full: No space left on device");
    CHECK(null == "");
    if (::geteuid() == 0) CHECK(listing == "fd l;full c;null c;random c;stdout l;tty c;urandom c;zero c;");
}

TEST_CASE("/dev/tty without a terminal is named as what it is, not as a pipe")
{
    int channel[2];
    REQUIRE(::pipe(channel) == 0);
    const pid_t child = ::fork();
    if (child == 0) {  // a session of its own: no controlling terminal
        ::setsid();
        const std::string message = error_of("/dev/tty", "x");
        const ssize_t ignored = ::write(channel[1], message.data(), message.size());
        (void)ignored;
        ::_exit(0);
    }
    ::close(channel[1]);
    int status = 0;
    ::waitpid(child, &status, 0);
    char message[256] = {};
    const ssize_t n = ::read(channel[0], message, sizeof message - 1);
    ::close(channel[0]);
    CHECK(n > 0);
    CHECK(std::string(message) == "cannot write /dev/tty: No such device or address");
}

TEST_CASE("one of the program's own descriptors is written through, as cat writes its stdout")
{
    const fs::path dir = fresh_folder("descriptors");
    const std::string path = (dir / "r.jsonl").string();
    write_file_atomically(path, "first\n");
    const int appending = ::open(path.c_str(), O_WRONLY | O_APPEND);  // >> r.jsonl
    CHECK(error_of(through(appending), "second\n") == "");
    CHECK(error_of("/dev/fd/" + std::to_string(appending), "third\n") == "");
    CHECK(read(path) == "first\nsecond\nthird\n");
    ::close(appending);

    const int shared = ::open(path.c_str(), O_WRONLY | O_TRUNC);  // { echo a; prog; echo b; } > f
    CHECK(::write(shared, "a\n", 2) == 2);
    CHECK(error_of(through(shared), "PNG") == "");
    CHECK(::write(shared, "b\n", 2) == 2);
    CHECK(read(path) == "a\nPNGb\n");
    ::close(shared);
    CHECK(entries(dir) == 1);
    fs::remove_all(dir);
}

TEST_CASE("a deleted file behind a descriptor, and a link to the descriptor: written through, never renamed over")
{
    const fs::path dir = fresh_folder("deleted");
    const std::string path = (dir / "gone.json").string();
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT, 0644);
    ::unlink(path.c_str());
    CHECK(error_of(through(fd), "{}\n") == "");
    CHECK(contents_of(fd) == "{}\n");
    fs::create_symlink(through(fd), dir / "L");
    CHECK(error_of((dir / "L").string(), "again\n") == "");
    CHECK(fs::is_symlink(dir / "L"));
    CHECK(contents_of(fd) == "{}\nagain\n");
    CHECK(entries(dir) == 1);  // the link alone
    ::close(fd);
    fs::remove_all(dir);
}

TEST_CASE("a closed descriptor, or one open for reading only, is refused by its number")
{
    const int fd = ::open("/dev/null", O_RDONLY);
    CHECK(error_of(through(fd), "x") == "cannot write " + through(fd) + ": file descriptor " +
                                            std::to_string(fd) + " is open for reading only");
    ::close(fd);
    CHECK(error_of(through(fd), "x") ==
          "cannot write " + through(fd) + ": file descriptor " + std::to_string(fd) + " is closed");
    CHECK(error_of("/dev/fd/x", "x") == "cannot write /dev/fd/x: file descriptor x is closed");
}
