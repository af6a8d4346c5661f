// Chapter 11's inputs, bounded and each one used: an event script's line length and event
// count, nothing after a quit, the events a headless run refuses, and screenshots that never
// replace a file.
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

#include "chapters/11_live/app/events.hpp"
#include "chapters/11_live/app/headless.hpp"
#include "chapters/11_live/app/screenshots.hpp"

using namespace raystep;
using namespace raystep::live;

namespace {

std::vector<ScriptEvent> parse(const std::string& text)
{
    std::istringstream in(text);
    return parse_events(in, "s.txt");
}

std::string file_text(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The names in `folder`, hidden ones too, sorted.
std::string names_in(const std::string& folder)
{
    std::set<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) names.insert(entry.path().filename());
    std::string list;
    for (const std::string& name : names) list += name + " ";
    return list;
}

struct TempFolder {
    TempFolder()
    {
        char pattern[] = "/tmp/raystep-shots-XXXXXX";
        if (::mkdtemp(pattern) != nullptr) path = pattern;
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
    ~TempFolder() { std::filesystem::remove_all(path); }
    std::string path;
};

}  // namespace

TEST_CASE("an event script's lines are bounded: 4096 characters are read, one more is an error")
{
    const std::string event = "3 key w #";
    const std::string longest = event + std::string(kMaxEventLine - event.size(), 'x');
    CHECK(parse(longest + "\n").size() == 1);
    CHECK(parse(longest).size() == 1);  // the last line needs no newline
    CHECK_THROWS_WITH_AS(parse("1 key w\n" + longest + "x\n"), "--events s.txt line 2: longer than 4096 characters",
                         UsageError);
    CHECK_THROWS_WITH_AS(parse(std::string(100000, '\0')), "--events s.txt line 1: longer than 4096 characters",
                         UsageError);
}

TEST_CASE("an event script holds at most 100000 events, and nothing after its quit")
{
    std::string many;
    for (std::size_t i = 0; i < kMaxEvents; ++i) many += "5 key w\n";
    CHECK(parse(many).size() == kMaxEvents);
    CHECK_THROWS_WITH_AS(parse(many + "5 key w\n"), "--events s.txt line 100001: more than 100000 events", UsageError);
    CHECK_THROWS_WITH_AS(parse("1 key w\n2 quit\n# the end\n2 key s\n"),
                         "--events s.txt line 4: comes after the quit on line 2, so never happens", UsageError);
    CHECK(parse("1 key w\n2 quit\n# the end\n\n").back().line == 2);
}

TEST_CASE("a headless run refuses the events it would ignore: past its last frame, and the window's own keys")
{
    const std::vector<ScriptEvent> fine = parse("0 key w\n4 drag 3 4\n9 key s\n");
    CHECK_NOTHROW(refuse_unused_events(fine, "s.txt", 10));
    CHECK_THROWS_WITH_AS(refuse_unused_events(fine, "s.txt", 9),
                         "--events s.txt line 3: frame 9 comes after the last frame drawn (--frames 9)", UsageError);
    const std::vector<std::pair<std::string, std::string>> window_keys{
        {"2 key 6\n", "--events s.txt line 1: key 6 switches the scene: needs --window"},
        {"0 key w\n2 key p\n", "--events s.txt line 2: key p takes a screenshot: needs --window"},
        {"2 key h\n", "--events s.txt line 1: key h shows or hides the help line: needs --window"},
        {"2 key escape\n", "--events s.txt line 1: key escape closes the window: needs --window"},
        {"0 quit\n", "--events s.txt line 1: quit closes the window: needs --window (the headless run draws --frames frames)"},
    };
    for (const auto& [text, message] : window_keys)
        CHECK_THROWS_WITH_AS(refuse_unused_events(parse(text), "s.txt", 10), message.c_str(), UsageError);
}

TEST_CASE("screenshots take the first free number and never replace a file, and a failure leaves nothing")
{
    const TempFolder folder;
    REQUIRE_FALSE(folder.path.empty());
    const std::string first = folder.path + "/11_live-shot-001.png";
    std::ofstream(first) << "an earlier session's screenshot";
    ShotWriter shots(folder.path);
    CHECK(shots.write("png one") == folder.path + "/11_live-shot-002.png");
    CHECK(file_text(first) == "an earlier session's screenshot");
    CHECK(file_text(folder.path + "/11_live-shot-002.png") == "png one");
    std::ofstream(folder.path + "/11_live-shot-003.png") << "another program's file";
    CHECK(shots.write("png two") == folder.path + "/11_live-shot-004.png");
    CHECK(file_text(folder.path + "/11_live-shot-003.png") == "another program's file");
    CHECK(names_in(folder.path) ==
          "11_live-shot-001.png 11_live-shot-002.png 11_live-shot-003.png 11_live-shot-004.png ");
    struct stat s {};
    REQUIRE(::stat((folder.path + "/11_live-shot-004.png").c_str(), &s) == 0);
    const mode_t mask = ::umask(022);
    ::umask(mask);
    CHECK((s.st_mode & 0777) == (0666 & ~mask));  // a new file's usual mode, not mkstemp's 0600

    ShotWriter nowhere(folder.path + "/missing");
    CHECK_THROWS_WITH_AS(nowhere.write("png"),
                         ("cannot write " + folder.path + "/missing/11_live-shot-001.png: No such file or directory").c_str(),
                         IoError);
    CHECK_THROWS_WITH_AS(check_shot_folder(folder.path + "/missing"),
                         ("--shots: cannot use '" + folder.path + "/missing': No such file or directory").c_str(),
                         UsageError);
    CHECK_THROWS_WITH_AS(check_shot_folder(first), ("--shots: '" + first + "' is not a folder").c_str(), UsageError);
    CHECK(names_in(folder.path).find(".11_live") == std::string::npos);
}
