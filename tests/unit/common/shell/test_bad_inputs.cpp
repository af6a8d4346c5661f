// The whole table of bad inputs, tests/programs/bad_inputs.txt, run through the shell itself:
// the command line, check_outputs and publish of an image under run_program, as every
// chapter's main() runs them. Each row runs in a child process (its own folder, limits,
// descriptors and user), in an empty folder with the row's setup, and is checked as
// tests/programs/bad_input.cmake checks a program: the exit code, the one line on stderr,
// nothing on stdout, nothing left behind. A row that names a path in /dev gets a /dev of its
// own (root only), which must hold afterwards what it held before. The rows about one
// chapter's own files (only:CHAPTER) run on that chapter only.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <grp.h>
#include <linux/fs.h>
#include <sched.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <regex>
#include <sstream>

#include "common/shell/program.hpp"
#include "common/shell/publish.hpp"
#include "tests/unit/support/scratch_files.hpp"

using namespace raystep;
using namespace scratch;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;  // g++
#elif defined(__has_feature)
constexpr bool kAddressSanitizer = __has_feature(address_sanitizer);  // clang
#else
constexpr bool kAddressSanitizer = false;
#endif

struct Row {
    std::string name, setup, args, message;
    int exit = 0;
    bool has(const std::string& item) const { return ("," + setup + ",").find("," + item) != std::string::npos; }
    std::string value_of(const std::string& item) const  // "earlier:x.png" -> "x.png"
    {
        const std::size_t at = ("," + setup).find("," + item + ":");
        return setup.substr(at + item.size() + 1, setup.find(',', at) - at - item.size() - 1);
    }
};

std::vector<Row> table()
{
    std::vector<Row> rows;
    std::istringstream file(read(RAYSTEP_SOURCE_DIR "/tests/programs/bad_inputs.txt"));
    static const std::regex entry(R"(^([a-z_]+) \| [^|]+ \| ([^ |]+) \| ([0-9]+) \| ([^|]+) \| (.+)$)");
    for (std::string line; std::getline(file, line);) {
        std::smatch m;
        if (!line.empty() && line[0] != '#' && std::regex_match(line, m, entry))
            rows.push_back({m[1], m[2], std::regex_replace(m[4].str(), std::regex("PROGRAM"), "prog"),
                            std::regex_replace(m[5].str(), std::regex("PROGRAM"), "prog"), std::stoi(m[3])});
    }
    return rows;
}

// An image that does not compress (a PNG about as large as its pixels, as a render's is).
Image noise(int width, int height)
{
    Image image(width, height);
    std::uint32_t state = 1;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            state = state * 1664525u + 1013904223u;
            image.set_bytes(x, y, static_cast<std::uint8_t>(state >> 24), static_cast<std::uint8_t>(state >> 16),
                            static_cast<std::uint8_t>(state >> 8));
        }
    return image;
}

// What a chapter's main() does with the shell: parse, check the outputs, draw, publish.
int shell_program(std::vector<std::string> words)
{
    words.insert(words.begin(), "prog");
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    CommandLine cli("prog", "the shell alone: an image of noise of the size asked for");
    Options options;
    if (!cli.parse(static_cast<int>(argv.size()), argv.data(), options)) return 0;
    check_outputs(options);
    const Image image = noise(options.width, options.height);
    Report report = start_report("prog", "noise", options);
    publish(options, image, report);
    return 0;
}

// The setups made in the child, just before the run; false: not possible here.
bool limit_and_become(const Row& row, bool as_root)
{
    if (row.has("fsize")) {
        ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG
        const rlimit size{static_cast<rlim_t>(std::stoi(row.value_of("fsize"))) * 512, RLIM_INFINITY};
        ::setrlimit(RLIMIT_FSIZE, &size);
    }
    if (row.has("vmem")) {
        const rlimit memory{static_cast<rlim_t>(std::stoi(row.value_of("vmem"))) * 1024, RLIM_INFINITY};
        ::setrlimit(RLIMIT_AS, &memory);
    }
    if (row.has("notty") && ::setsid() < 0) return false;
    if (row.has("stdout:full")) ::dup2(::open("/dev/full", O_WRONLY), STDOUT_FILENO);
    if (row.has("stdout:closed")) ::close(STDOUT_FILENO);
    if ((row.has("readonly") || row.has("nobody") || row.has("sticky")) && as_root)  // the user nobody
        return ::setgroups(0, nullptr) == 0 && ::setresgid(65534, 65534, 65534) == 0 &&
               ::setresuid(65534, 65534, 65534) == 0;
    return !row.has("nobody") && !row.has("sticky");  // another user's files need root to make
}

struct Outcome {
    int code = -1;
    std::string err, out, dev;
    std::string skipped;  // why the row could not be run here
};

Outcome run_row(const Row& row, const fs::path& folder, const fs::path& captured)
{
    const bool as_root = ::geteuid() == 0;
    const bool in_dev = row.args.find("/dev/") != std::string::npos && as_root;
    int channel[2];
    REQUIRE(::pipe(channel) == 0);
    const pid_t child = ::fork();
    if (child == 0) {
        ::close(channel[0]);
        const int out = ::open(captured.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
        ::dup2(out, STDOUT_FILENO);
        std::string result;
        if (in_dev && !private_dev()) result = "SKIP: no /dev of its own here";
        if (::chdir(folder.c_str()) != 0 || (result.empty() && !limit_and_become(row, as_root)))
            result = "SKIP: the setup cannot be made here";
        int code = 125;
        if (result.empty()) {
            std::ostringstream err;
            std::cerr.rdbuf(err.rdbuf());
            std::istringstream words(row.args);
            code = run_program("prog", [&] {
                return shell_program({std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()});
            });
            result = err.str() + '\0' + (in_dev ? dev_listing() : "");
        }
        const ssize_t ignored = ::write(channel[1], result.data(), result.size());
        (void)ignored;
        ::_exit(code);
    }
    ::close(channel[1]);
    std::string result;
    char buffer[4096];
    for (ssize_t n; (n = ::read(channel[0], buffer, sizeof buffer)) > 0;) result.append(buffer, static_cast<std::size_t>(n));
    ::close(channel[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    Outcome o;
    if (result.rfind("SKIP: ", 0) == 0) return {0, "", "", "", result};
    o.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    o.err = result.substr(0, result.find('\0'));
    o.dev = result.substr(std::min(result.size(), result.find('\0') + 1));
    o.out = read(captured);
    return o;
}

// The setups made before the run, in the row's folder; the names they made, which may stay.
std::vector<std::string> prepare(const Row& row, const fs::path& folder)
{
    std::vector<std::string> keep;
    std::istringstream items(row.setup);
    for (std::string item; std::getline(items, item, ',');) {
        const std::string kind = item.substr(0, item.find(':')), name = item.substr(item.find(':') + 1);
        const std::string path = (folder / name).string();
        if (kind == "file") write_file_atomically(path, "a regular file, not a folder\n");
        if (kind == "dir" || kind == "readonly") fs::create_directories(path);
        if (kind == "readonly") fs::permissions(path, fs::perms::owner_read | fs::perms::owner_exec);
        if (kind == "link") fs::create_symlink(name.substr(name.find('=') + 1), folder / name.substr(0, name.find('=')));
        if (kind == "fifo") ::mkfifo(path.c_str(), 0600);
        if (kind == "blockdev") ::mknod(path.c_str(), S_IFBLK | 0600, makedev(7, 0));
        if (kind == "earlier") write_file_atomically(path, encode_png(Image(8, 8)));
        if (kind == "immutable") write_file_atomically(path, "{}\n");
        if (kind == "open") ::chmod(path.c_str(), 0666);
        if (kind == "nobody" || kind == "sticky") ::chmod(folder.c_str(), kind == "sticky" ? 01777 : 0777);
        if (kind == "immutable") {
            const int fd = ::open(path.c_str(), O_RDONLY);
            int flags = FS_IMMUTABLE_FL;
            if (::ioctl(fd, FS_IOC_SETFLAGS, &flags) != 0) keep.push_back("SKIP");
            ::close(fd);
        }
        const std::string kept = kind == "link" ? name.substr(0, name.find('=')) : name;
        if (fs::exists(fs::symlink_status(folder / kept)) && kind != "open") keep.push_back(kept);
    }
    return keep;
}

}  // namespace

TEST_CASE("every row of the bad-input table, through the shell: its exit code, its one line, nothing left")
{
    const fs::path root = fresh_folder("bad-inputs");
    int run = 0;
    for (const Row& row : table()) {
        CAPTURE(row.name);
        if (row.has("only")) continue;
        if (row.has("vmem") && kAddressSanitizer) continue;  // it cannot run with so little address space
        const fs::path folder = root / row.name;
        fs::create_directories(folder);
        const std::vector<std::string> keep = prepare(row, folder);
        const std::string earlier = row.has("earlier") ? read(folder / row.value_of("earlier")) : "";
        const Outcome o = std::count(keep.begin(), keep.end(), "SKIP") ? Outcome{0, "", "", "", "SKIP: chattr"}
                                                                        : run_row(row, folder, root / "stdout");
        if (row.has("immutable")) {
            const int fd = ::open((folder / row.value_of("immutable")).c_str(), O_RDONLY);
            int flags = 0;
            ::ioctl(fd, FS_IOC_SETFLAGS, &flags);
            ::close(fd);
        }
        if (!o.skipped.empty()) {
            MESSAGE(row.name << ": " << o.skipped);
            continue;
        }
        ++run;
        CHECK(o.code == row.exit);
        CHECK(o.err == row.message + "\n");
        CHECK(o.out == "");
        if (!o.dev.empty()) CHECK(o.dev == "fd l;full c;null c;random c;stdout l;tty c;urandom c;zero c;");
        if (!earlier.empty()) CHECK(read(folder / row.value_of("earlier")) == earlier);
        for (const auto& entry : fs::directory_iterator(folder)) {
            const std::string name = entry.path().filename().string();
            if (std::find(keep.begin(), keep.end(), name) != keep.end()) continue;
            CAPTURE(name);
            const bool made_by_failure = row.exit == 1 && name.rfind(".raystep-", 0) != 0 && name != "x.png" &&
                                         name != "x.json" && name != "prog.png" && fs::file_size(entry.path()) > 0;
            CHECK(made_by_failure);
        }
    }
    CHECK(run >= 50);
    fs::remove_all(root);
}
