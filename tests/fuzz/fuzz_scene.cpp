// libFuzzer target: the scene file's reader (read_scene_text, common/scene/scene_file.cpp).
// Bytes -> the file's text. Properties: the reader returns a scene that passes validate(), or
// throws SettingError with one non-empty printable line that starts "line L, column C: " with
// L a line of the input; nothing else is thrown (anything else escapes and libFuzzer reports
// it). What chapters 04 and 08 cannot draw of a scene it returns is a message of that form.
// A scene it returns, written by scene_file_text and read again, gives the same text: the
// writer and the reader agree on every value the reader accepts.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "common/scene/scene_files.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail)
{
    std::cerr << "fuzz_scene: " << what << ": " << detail << "\n";
    std::abort();
}

// How many inputs ended each way, printed at exit: to show that the fuzzer gets past the
// syntax to files the reader accepts.
struct Tally {
    unsigned long long inputs = 0, syntax = 0, refused = 0, read = 0, objects = 0;
} tally;

const bool print_tally_at_exit = [] {
    std::atexit([] {
        std::fprintf(stderr,
                     "tally: inputs %llu, refused as JSON %llu, refused as a scene %llu, read %llu (objects %llu)\n",
                     tally.inputs, tally.syntax, tally.refused, tally.read, tally.objects);
    });
    return true;
}();

// The message of a refusal: one printable line that names a line and column of the input.
void check_message(const std::string& message, const std::string& text)
{
    if (message.empty()) fail("empty message", "");
    for (const char c : message) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte == 0x7f) fail("control character in the message", message);
    }
    unsigned long line = 0, column = 0;
    int used = 0;
    if (std::sscanf(message.c_str(), "line %lu, column %lu: %n", &line, &column, &used) != 2 || used == 0)
        fail("message does not start 'line L, column C: '", message);
    unsigned long lines = 1;
    for (const char c : text) lines += c == '\n';
    if (line < 1 || line > lines || column < 1) fail("message names a place outside the input", message);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    ++tally.inputs;
    const std::string text(reinterpret_cast<const char*>(data), size);
    raystep::SceneFile file;
    try {
        file = raystep::read_scene_text(text);
    } catch (const raystep::SettingError& e) {
        check_message(e.what(), text);
        ++(std::string(e.what()).find("syntax error") != std::string::npos ? tally.syntax : tally.refused);
        return 0;
    }
    ++tally.read;
    tally.objects += file.scene.objects.size();
    try {
        raystep::validate(file.scene);
    } catch (const raystep::SceneError& e) {
        fail("a scene read that does not validate", e.what());
    }
    if (file.material_of.size() != file.scene.objects.size()) fail("a material name missing", "");
    // What chapters 04 and 08 cannot draw (a mirror, glass) is a message of the same form.
    for (const int chapter : {4, 8})
        if (const auto beyond = raystep::beyond_chapter(file, chapter, "a chapter")) check_message(*beyond, text);
    const std::string written = raystep::scene_file_text(file);
    const std::string again = raystep::scene_file_text(raystep::read_scene_text(written));
    if (again != written) fail("written, read and written again, the text changed", written + "\n---\n" + again);
    return 0;
}
