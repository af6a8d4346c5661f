// The reference image every other image is judged against: the same scene with many
// stratified samples a pixel (256 by default), rendered once and kept in a cache folder so
// later runs read it back in a blink. A cached file is used only if its header names exactly
// what the run would compute (scene, size, samples, the renderer's version) and it holds
// exactly the bytes that size needs; anything else is recomputed and the file replaced.
// The cache holds regular files only: an entry that is anything else (a FIFO, a device, a
// folder, a link to one of those or to nothing) is neither read nor written, and the report
// says why the reference was not cached. A computed reference is staged beside its place
// (common/shell/atomic_file.hpp: a reader never sees half) and put there only once the run
// has written its own files: a run that fails leaves the cache as it was.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <optional>
#include <string>

#include "chapters/08_antialiasing/uniform.hpp"
#include "common/image/image.hpp"
#include "common/shell/atomic_file.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/report.hpp"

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

// What the entry at `path` is when it is not a regular file (nor a link to one), or "" when it
// is one, or when nothing is there yet.
inline std::string not_a_cache_file(const std::string& path)
{
    struct stat s {};
    if (::stat(path.c_str(), &s) != 0) {
        const int error = errno;
        if (error == ENOENT && ::lstat(path.c_str(), &s) != 0) return "";  // nothing there
        return printable(path) + (error == ENOENT ? " is a link to nothing" : std::string(": ") + std::strerror(error));
    }
    if (S_ISREG(s.st_mode)) return "";
    const char* kind = S_ISFIFO(s.st_mode) ? "a pipe (FIFO)"
                       : S_ISDIR(s.st_mode) ? "a folder"
                       : S_ISCHR(s.st_mode) || S_ISBLK(s.st_mode) ? "a device"
                                                                  : "a socket";
    return printable(path) + " is " + kind + ", not a regular file";
}

// All of a regular file's bytes, if `path` is one of exactly `size` bytes. Opened without
// waiting (a FIFO put there meanwhile would block a plain open for ever) and checked by the
// open descriptor, so nothing else is ever read.
inline std::optional<std::string> regular_file_bytes(const std::string& path, std::size_t size)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return std::nullopt;
    struct stat s {};
    std::string bytes;
    if (::fstat(fd, &s) == 0 && S_ISREG(s.st_mode) && static_cast<std::size_t>(s.st_size) == size) {
        bytes.resize(size + 1);  // one more: a file grown meanwhile is seen to be longer
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) break;  // the end, or a read error: the size check below refuses it
            done += static_cast<std::size_t>(n);
        }
        bytes.resize(done);
    }
    ::close(fd);
    if (bytes.size() != size) return std::nullopt;
    return bytes;
}

// The cached image, if the file at `path` is one for `key`; nothing if it is missing, stale
// or broken, or not a regular file.
inline std::optional<Image> read_reference(const std::string& path, const ReferenceKey& key)
{
    const std::string header = "raystep-reference\n" + key.text() + "\n";
    const std::size_t pixels = static_cast<std::size_t>(key.width) * static_cast<std::size_t>(key.height) * 3;
    // The size first: a file of any other length is not read at all.
    const std::optional<std::string> bytes = regular_file_bytes(path, header.size() + pixels);
    if (!bytes || bytes->compare(0, header.size(), header) != 0) return std::nullopt;
    Image image(key.width, key.height);
    for (int y = 0; y < key.height; ++y) {
        for (int x = 0; x < key.width; ++x) {
            const std::size_t at = header.size() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(key.width) + static_cast<std::size_t>(x)) * 3;
            const auto channel = [&](std::size_t c) { return static_cast<float>(static_cast<unsigned char>((*bytes)[at + c])) / 255.0f; };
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

// A computed reference on its way into the cache folder (made if missing): its place checked
// now, the file written by keep(), once the run has succeeded; a folder made for it goes
// again if keep() is never called. The cache only saves time, so a place that cannot take
// it is no error: why_not() says why, for the report.
class CacheEntry {
public:
    CacheEntry(const std::string& folder, const ReferenceKey& key, const Image& image)
        : folder_(folder), path_(folder + "/" + key.file_name())
    {
        if (::mkdir(folder.c_str(), 0755) == 0) {
            made_folder_ = true;
        } else if (errno != EEXIST) {
            why_not_ = "not cached: cannot make " + printable(folder) + ": " + std::strerror(errno);
            return;
        }
        if (const std::string other = not_a_cache_file(path_); !other.empty()) {
            why_not_ = "not cached: " + other;
            return;
        }
        bytes_ = reference_bytes(key, image);
    }
    CacheEntry(const CacheEntry&) = delete;
    CacheEntry& operator=(const CacheEntry&) = delete;
    ~CacheEntry()
    {
        if (made_folder_) ::rmdir(folder_.c_str());
    }

    // The file in its place, whole (common/shell/atomic_file.hpp). A write that fails now
    // (the folder changed meanwhile) only means the next run computes the reference again.
    void keep()
    {
        if (!why_not_.empty()) return;
        try {
            write_file_atomically(path_, bytes_);
            made_folder_ = false;
        } catch (const IoError& e) {
            why_not_ = std::string("not cached: ") + e.what();
        } catch (const UsageError& e) {
            why_not_ = std::string("not cached: ") + e.what();
        }
        bytes_.clear();
    }

    const std::string& why_not() const { return why_not_; }
    const std::string& path() const { return path_; }

private:
    std::string folder_, path_;
    std::string bytes_;     // the file's bytes, until keep()
    std::string why_not_;  // empty: to be cached
    bool made_folder_ = false;
};

// Writes the reference into the cache at once: "cached in PATH", or why not.
inline std::string cache_reference(const std::string& folder, const ReferenceKey& key, const Image& image)
{
    CacheEntry entry(folder, key, image);
    entry.keep();
    return entry.why_not().empty() ? "cached in " + printable(entry.path()) : entry.why_not();
}

struct Reference {
    Image image;
    double ms = 0.0;  // the time it took to compute (0 when read from the cache)
    std::unique_ptr<CacheEntry> entry;  // a computed reference for the cache; null when read from it

    // Empty, or why a computed reference cannot be cached.
    std::string not_cached() const { return entry ? entry->why_not() : ""; }
    // Once the run has written its files: the computed reference into the cache.
    void keep()
    {
        if (entry) entry->keep();
    }
};

// Seeds the reference's samples apart from those of the images it judges.
inline constexpr int kReferencePass = 1000;

//! region obtain_reference
inline Reference obtain_reference(const View& view, const ReferenceKey& key, int threads,
                                  const std::string& folder, bool quiet)
{
    const std::string path = folder + "/" + key.file_name();
    if (std::optional<Image> cached = read_reference(path, key))
        return {std::move(*cached), 0.0, nullptr};
    Film film(view.camera.width, view.camera.height);
    Counters tally;
    Stopwatch watch;
    {
        Progress progress("08_antialiasing", "reference row",
                          static_cast<std::uint64_t>(view.camera.height), quiet);
        render_uniform(view, Pattern::stratified, key.samples, threads, film, tally,
                       kReferencePass, [&] { progress.advance(); });
    }
    const double ms = watch.elapsed_ms();
    Image image = film.developed();
    auto entry = std::make_unique<CacheEntry>(folder, key, image);
    return {std::move(image), ms, std::move(entry)};
}
//! endregion

}  // namespace raystep
