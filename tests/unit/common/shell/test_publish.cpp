// check_outputs and publish (common/shell/publish.hpp): every output a mode writes is checked
// before the work, by the name its flag gives it; nothing is written beside an --out that is
// not a file; a mode without an image never looks at --out; stdout that carries a file gets
// no report.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <unistd.h>

#include <stdexcept>

#include "common/shell/publish.hpp"
#include "tests/unit/support/scratch_files.hpp"

using namespace raystep;
using namespace scratch;

namespace {

// Options as a chapter's command line leaves them, with an output flag --plot of its own.
Options options_for(const std::string& out, const std::string& json = "", const std::string& plot = "")
{
    Options o;
    o.out = out;
    o.json = json;
    if (!json.empty()) o.outputs.push_back({"--json", json});
    if (!plot.empty()) o.outputs.push_back({"--plot", plot});
    return o;
}

template <typename Error>
std::string message_of(Options options, const Writes& writes = {})
{
    try {
        check_outputs(options, writes);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("the JSON may not replace the image, nor a file beside it, under any name")
{
    const fs::path dir = fresh_folder("clash");
    const std::string x = (dir / "x.png").string();
    CHECK(message_of<UsageError>(options_for(x, x)) == "--json '" + x + "' is the same file as --out '" + x + "'");
    CHECK(message_of<UsageError>(options_for(x, (dir / "." / "x.png").string())) != "");
    const std::string linear = (dir / "x-linear.png").string();
    CHECK(message_of<UsageError>(options_for(x, linear), {.beside = {"linear.png"}}) ==
          "--json '" + linear + "' is the same file as '" + linear + "' (written beside --out)");
    CHECK(message_of<UsageError>(options_for(x, (dir / "x.json").string())) == "");
    fs::remove_all(dir);
}

TEST_CASE("a chapter's output flag is named by its flag, and checked before the work")
{
    const fs::path dir = fresh_folder("plot");
    const std::string x = (dir / "x.png").string();
    CHECK(message_of<UsageError>(options_for(x, "", x)) == "--plot '" + x + "' is the same file as --out '" + x + "'");
    const std::string missing = (dir / "missing" / "p.svg").string();
    CHECK(message_of<IoError>(options_for(x, "", missing)) == "cannot write " + missing + ": No such file or directory");
    CHECK(entries(dir) == 0);
    fs::remove_all(dir);
}

TEST_CASE("nothing is written beside an --out that is not a file")
{
    CHECK(message_of<UsageError>(options_for("/dev/null"), {.beside = {"linear.png"}}) ==
          "--out '/dev/null' is not a file, so '/dev/null-linear.png' cannot be written beside it");
    CHECK(message_of<UsageError>(options_for("/dev/stdout"), {.beside = {"acne.png"}}) ==
          "--out '/dev/stdout' is not a file, so '/dev/stdout-acne.png' cannot be written beside it");
    CHECK(message_of<UsageError>(options_for("/dev/null")) == "");  // an image alone may go there
}

TEST_CASE("a mode that writes no image does not look at --out")
{
    const fs::path dir = fresh_folder("no-image");
    CHECK(message_of<IoError>(options_for(dir.string())) == "cannot write " + dir.string() + ": Is a directory");
    CHECK(message_of<IoError>(options_for(dir.string()), {.image = false}) == "");
    const std::string json = (dir / "w.json").string();
    CHECK(message_of<UsageError>(options_for(dir.string(), json), {.image = false}) == "");
    fs::remove_all(dir);
}

TEST_CASE("publish writes the image, the files beside it and the JSON, and only what was checked")
{
    const fs::path dir = fresh_folder("publish");
    Options options = options_for((dir / "x.png").string(), (dir / "x.json").string());
    options.quiet = true;
    Image image(2, 1);
    Report report("prog");
    CHECK_THROWS_AS(publish(options, image, report), std::logic_error);  // not checked first
    check_outputs(options, {.beside = {"linear.png"}});
    CHECK_THROWS_AS(publish(options, image, report, {extra_png(options.out, "acne", image)}), std::logic_error);
    CHECK(entries(dir) == 0);
    check_outputs(options, {.beside = {"linear.png"}});
    publish(options, image, report, {extra_png(options.out, "linear", image)});
    CHECK(read(dir / "x.png").substr(1, 3) == "PNG");
    CHECK(read(dir / "x-linear.png") == read(dir / "x.png"));
    CHECK(read(dir / "x.json").find("\"image\": \"" + options.out + " (2x1)\"") != std::string::npos);
    CHECK(entries(dir) == 3);
    fs::remove_all(dir);
}

TEST_CASE("an output that is stdout itself mutes the report there; one elsewhere does not")
{
    int pipe_fds[2];
    REQUIRE(::pipe(pipe_fds) == 0);
    const int saved = ::dup(STDOUT_FILENO);
    ::dup2(pipe_fds[1], STDOUT_FILENO);  // stdout a pipe, as in `prog --json /dev/stdout | jq`
    g_report_muted.store(false);
    Options null_only = options_for("/dev/null"), to_stdout = options_for("/dev/null", "/dev/stdout");
    check_outputs(null_only);
    const bool muted_by_null = g_report_muted.load();
    check_outputs(to_stdout);
    const bool muted_by_stdout = g_report_muted.load();
    g_report_muted.store(false);
    ::dup2(saved, STDOUT_FILENO);
    ::close(saved);
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    CHECK_FALSE(muted_by_null);
    CHECK(muted_by_stdout);
    CHECK(message_of<UsageError>(options_for("/dev/stdout", "/dev/fd/1")) ==
          "--json '/dev/fd/1' is the same file as --out '/dev/stdout'");
    g_report_muted.store(false);
}
