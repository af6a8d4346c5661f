// The reference image every other image is judged against: the same scene with many
// stratified samples a pixel (256 by default), rendered once and kept in a cache folder so
// later runs read it back in a blink. A cached file is used only if its header names exactly
// what the run would compute (scene, size, samples, the renderer's version) and it holds
// exactly the bytes that size needs; anything else is recomputed and the file replaced.
// The file is written atomically (common/shell/atomic_file.hpp): a reader never sees half.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>

#include "chapters/08_antialiasing/uniform.hpp"
#include "common/image/image.hpp"
#include "common/shell/atomic_file.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/timing.hpp"

namespace raystep {

// Raise it whenever a change to the renderer changes what a reference holds: every cached
// reference of an older version is then recomputed.
inline constexpr int kReferenceVersion = 2;

struct ReferenceKey {
    std::string scene;
    int width = 0;
    int height = 0;
    int samples = 0;

    std::string text() const
    {
        return "scene=" + scene + " size=" + std::to_string(width) + "x" + std::to_string(height) +
               " spp=" + std::to_string(samples) + " pattern=stratified version=" +
               std::to_string(kReferenceVersion);
    }
    std::string file_name() const
    {
        return scene + "-" + std::to_string(width) + "x" + std::to_string(height) + "-" +
               std::to_string(samples) + ".ref";
    }
};

// The file: a line "raystep-reference", a line with the key, then the pixels (RGB bytes).
inline std::string reference_bytes(const ReferenceKey& key, const Image& image)
{
    std::string bytes = "raystep-reference\n" + key.text() + "\n";
    bytes.append(reinterpret_cast<const char*>(image.bytes().data()), image.bytes().size());
    return bytes;
}

// The cached image, if the file at `path` is one for `key`; nothing if it is missing, stale
// or broken.
inline std::optional<Image> read_reference(const std::string& path, const ReferenceKey& key)
{
    const std::string header = "raystep-reference\n" + key.text() + "\n";
    const std::size_t pixels = static_cast<std::size_t>(key.width) * static_cast<std::size_t>(key.height) * 3;
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    // The size first: a file of any other length is not read at all.
    if (!in || static_cast<std::size_t>(in.tellg()) != header.size() + pixels) return std::nullopt;
    in.seekg(0);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() != header.size() + pixels || bytes.compare(0, header.size(), header) != 0)
        return std::nullopt;
    Image image(key.width, key.height);
    for (int y = 0; y < key.height; ++y) {
        for (int x = 0; x < key.width; ++x) {
            const std::size_t at = header.size() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(key.width) + static_cast<std::size_t>(x)) * 3;
            const auto channel = [&](std::size_t c) { return static_cast<float>(static_cast<unsigned char>(bytes[at + c])) / 255.0f; };
            image.set(x, y, vec3(channel(0), channel(1), channel(2)));
        }
    }
    return image;
}

// The folder beside the running program: <folder of the binary>/reference.
inline std::string default_reference_folder()
{
    char path[4096];
    const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
    if (n <= 0) return "reference";
    std::string exe(path, static_cast<std::size_t>(n));
    const std::size_t slash = exe.rfind('/');
    return (slash == std::string::npos ? std::string(".") : exe.substr(0, slash)) + "/reference";
}

// Writes the reference into `folder` (made if missing). The cache only saves time, so a
// folder that cannot be written is no error: the reason comes back, for the report.
inline std::string cache_reference(const std::string& folder, const ReferenceKey& key,
                                   const Image& image)
{
    if (::mkdir(folder.c_str(), 0755) != 0 && errno != EEXIST)
        return "not cached: cannot make " + printable(folder) + ": " + std::strerror(errno);
    const std::string path = folder + "/" + key.file_name();
    try {
        write_file_atomically(path, reference_bytes(key, image));
    } catch (const IoError& e) {
        return std::string("not cached: ") + e.what();
    }
    return "cached in " + printable(path);
}

struct Reference {
    Image image;
    double ms = 0.0;     // the time it took to compute (0 when read from the cache)
    std::string cached;  // empty, or why a computed reference could not be cached
};

// Seeds the reference's samples apart from those of the images it judges.
inline constexpr int kReferencePass = 1000;

//! region obtain_reference
inline Reference obtain_reference(const View& view, const ReferenceKey& key, int threads,
                                  const std::string& folder, bool quiet)
{
    const std::string path = folder + "/" + key.file_name();
    if (std::optional<Image> cached = read_reference(path, key))
        return {std::move(*cached), 0.0, ""};
    Film film(view.camera.width, view.camera.height);
    RayTally tally;
    Stopwatch watch;
    {
        Progress progress("08_antialiasing", "reference row",
                          static_cast<std::uint64_t>(view.camera.height), quiet);
        render_uniform(view, Pattern::stratified, key.samples, threads, film, tally,
                       kReferencePass, [&] { progress.advance(); });
    }
    const double ms = watch.elapsed_ms();
    Image image = film.developed();
    const std::string cached = cache_reference(folder, key, image);
    return {std::move(image), ms, cached.rfind("cached in ", 0) == 0 ? "" : cached};
}
//! endregion

}  // namespace raystep
