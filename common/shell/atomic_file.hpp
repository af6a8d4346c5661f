// Writing files so that readers see the old version or the whole new one, never half: write
// a temporary file in the target's folder, flush it to disk, then rename it over the target
// (rename is atomic within one file system on POSIX). Where a path leads (links, devices,
// pipes) is decided by common/shell/output_path.hpp; a device or a pipe is written in place.
//
// StagedFile splits this in two, for a program that writes several files: first stage each
// one (everything that can fail for want of space or permission happens here), then
// commit_all() renames them all or, if one rename fails, puts every earlier file back. A run
// that fails or is interrupted (common/shell/signal_cleanup.hpp) leaves nothing behind.
//
// A new file gets the usual mode (0666 less the umask); a replaced file keeps its mode and,
// where the user may set it (root), its owner.
// Introduced in chapter 01.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/shell/errors.hpp"
#include "common/shell/output_path.hpp"
#include "common/shell/signal_cleanup.hpp"

namespace raystep {

namespace detail {

// Writes all of `bytes` to `fd`, retrying short writes; returns 0 or the errno that stopped it.
inline int write_all(int fd, std::string_view bytes)
{
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return errno;
        if (n == 0) return ENOSPC;
        done += static_cast<std::size_t>(n);
    }
    return 0;
}

// A descriptor above 0-2: with stdout closed, a new file would otherwise become fd 1 and
// /dev/stdout (and any report printed) would lead into it.
inline int above_standard_streams(int fd)
{
    if (fd < 0 || fd > STDERR_FILENO) return fd;
    const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, STDERR_FILENO + 1);
    const int error = errno;
    ::close(fd);
    errno = error;
    return moved;
}

// The umask can only be read by setting it; files are staged by one thread at a time.
inline mode_t current_umask()
{
    const mode_t mask = ::umask(022);
    ::umask(mask);
    return mask;
}

inline void write_in_place(const OutputTarget& t, std::string_view bytes)
{
    int flags = O_WRONLY | O_CLOEXEC;
    if (t.kind == OutputTarget::Kind::pipe) flags |= O_NONBLOCK;  // never wait for a reader
    const int fd = above_standard_streams(::open(t.file.c_str(), flags));
    if (fd < 0 && errno == ENXIO) cannot_write(t.given, "a pipe (FIFO) that no program is reading");
    if (fd < 0) cannot_write(t.given, errno);
    if (flags & O_NONBLOCK) ::fcntl(fd, F_SETFL, O_WRONLY);  // a reader is there: now block
    const int error = write_all(fd, bytes);
    // close() may report a deferred write error: count it too.
    if (::close(fd) != 0 && error == 0) cannot_write(t.given, errno);
    if (error != 0) cannot_write(t.given, error);
}

// Why a temporary file could not be made. For a new file the reasons writing the file itself
// would meet (permission, space) are told plainly; others are about the temporary file
// (a folder like /proc that takes no new files), and say so.
[[noreturn]] inline void cannot_stage(const OutputTarget& t, int error)
{
    const bool plain = t.kind == OutputTarget::Kind::new_file &&
                       (error == EACCES || error == EPERM || error == EROFS || error == ENOSPC ||
                        error == EDQUOT || error == EFBIG);
    if (plain) cannot_write(t.given, error);
    cannot_write(t.given, "cannot create a temporary file in " + printable(t.shown_folder) +
                              ": " + std::strerror(error));
}

// A short hidden name in `folder` ("/.raystep-XXXXXX"): the target's own name may already
// be as long as a name can be.
inline std::string temp_pattern(const std::string& folder, const char* kind)
{
    return folder + (folder == "/" ? "" : "/") + ".raystep-" + kind + "-XXXXXX";
}

}  // namespace detail

class StagedFile {
public:
    // Writes `bytes` to a temporary file beside the target and flushes it (or, for a device
    // or a pipe, writes them there now). Throws IoError, leaving nothing behind.
    StagedFile(const std::string& path, std::string_view bytes)
        : StagedFile(resolve_output(path), bytes)
    {
    }

    StagedFile(OutputTarget target, std::string_view bytes) : target_(std::move(target))
    {
        if (target_.written_in_place()) {
            detail::write_in_place(target_, bytes);
            return;
        }
        std::string name = detail::temp_pattern(target_.folder, "new");
        const int fd = detail::above_standard_streams(::mkstemp(name.data()));
        if (fd < 0) detail::cannot_stage(target_, errno);
        temp_ = name;
        slot_ = interrupt::remove_on_signal(temp_);

        int error = detail::write_all(fd, bytes);
        if (error == 0) error = set_mode(fd);
        if (error == 0 && ::fsync(fd) != 0) error = errno;
        if (::close(fd) != 0 && error == 0) error = errno;
        if (error != 0) {
            discard();
            cannot_write(target_.given, error);
        }
    }

    StagedFile(const StagedFile&) = delete;
    StagedFile& operator=(const StagedFile&) = delete;
    ~StagedFile() { discard(); }

    // Puts the staged file in place of the target. Throws IoError (the old file, if any, stays).
    void commit()
    {
        if (temp_.empty()) return;  // written in place already, or committed
        if (::rename(temp_.c_str(), target_.file.c_str()) != 0) {
            const int error = errno;
            discard();
            cannot_write(target_.given, error);
        }
        done();
    }

    const OutputTarget& target() const { return target_; }
    bool pending() const { return !temp_.empty(); }

private:
    int set_mode(int fd) const
    {
        if (target_.kind == OutputTarget::Kind::new_file)
            return ::fchmod(fd, 0666 & ~detail::current_umask()) == 0 ? 0 : errno;
        // Only root may give a file away; anyone else's replacement is theirs, as an
        // editor's would be. chown() clears set-user-ID bits, so the mode comes after.
        const int ignored = ::fchown(fd, target_.owner, target_.group);
        (void)ignored;
        return ::fchmod(fd, target_.mode) == 0 ? 0 : errno;
    }

    void done() noexcept
    {
        interrupt::forget(slot_);
        slot_ = -1;
        temp_.clear();
    }

    void discard() noexcept
    {
        if (!temp_.empty()) ::unlink(temp_.c_str());
        done();
    }

    OutputTarget target_;
    std::string temp_;  // the staged file not yet renamed; empty when there is none
    int slot_ = -1;     // its place in the list a signal handler removes
};

// Renames every staged file over its target, all or nothing: each file about to be replaced
// is first kept under a second name (a hard link, so it costs no copy), and if a rename fails
// (an immutable file, a folder made read-only meanwhile) the files already renamed are put
// back, new ones removed, before the error is thrown.
inline void commit_all(const std::vector<StagedFile*>& files)
{
    struct Undo {
        std::string target;
        std::string kept;  // the old file's second name; empty: there was none (a new file)
        int slot = -1;
        bool was_new = false;  // nothing was there before: undone by removing it
    };
    std::vector<Undo> undo;
    const auto forget_kept = [&undo] {
        for (Undo& u : undo) {
            if (!u.kept.empty()) ::unlink(u.kept.c_str());
            interrupt::forget(u.slot);
        }
    };
    for (StagedFile* file : files) {
        if (!file->pending()) continue;
        const OutputTarget& t = file->target();
        Undo u{t.file, "", -1, t.kind == OutputTarget::Kind::new_file};
        if (t.kind == OutputTarget::Kind::regular_file) {
            // A free name for the link: make a file, then link in its place.
            std::string name = detail::temp_pattern(t.folder, "old");
            const int fd = ::mkstemp(name.data());
            if (fd >= 0) {
                ::close(fd);
                ::unlink(name.c_str());
                if (::link(t.file.c_str(), name.c_str()) == 0) u.kept = name;
            }
            u.slot = u.kept.empty() ? -1 : interrupt::remove_on_signal(u.kept);
        }
        try {
            file->commit();
        } catch (const IoError&) {
            for (auto it = undo.rbegin(); it != undo.rend(); ++it) {
                if (!it->kept.empty()) {
                    if (::rename(it->kept.c_str(), it->target.c_str()) == 0) it->kept.clear();
                } else if (it->was_new) {
                    ::unlink(it->target.c_str());
                }
            }
            if (!u.kept.empty()) ::unlink(u.kept.c_str());
            interrupt::forget(u.slot);
            forget_kept();
            throw;
        }
        undo.push_back(std::move(u));
    }
    forget_kept();
}

inline void write_file_atomically(const std::string& path, std::string_view bytes)
{
    StagedFile(path, bytes).commit();
}

}  // namespace raystep
