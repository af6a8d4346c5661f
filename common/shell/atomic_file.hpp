// Writing what common/shell/output_path.hpp resolved, by its rules. A regular file's bytes go
// to a temporary file beside it (".raystep-XXXXXX": short, so the longest name still fits),
// flushed, given the mode and owner of the file it replaces, then renamed into place: a
// reader sees the old file or the whole new one. Several outputs (write_outputs): the
// temporary files first, then the in-place outputs, then the files go in place together,
// each by an exchange (renameat2's RENAME_EXCHANGE) that leaves the old file under the
// temporary name, so that when one fails (an immutable file, another user's in a sticky
// folder) the ones done are swapped back; the old files go once all are in place. Other
// runs wait meanwhile (a lock on each folder), so two runs at once leave all the files of
// one, and so do fatal signals (common/shell/program.hpp).
// Introduced in chapter 01.
#pragma once

#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/shell/errors.hpp"
#include "common/shell/output_path.hpp"
#include "common/shell/program.hpp"

namespace raystep {

namespace detail {

inline void write_through(const Target& t, std::string_view bytes)
{
    const int error = write_all(*t.fd, bytes);
    const int closed = ::close(*t.fd) == 0 ? 0 : errno;  // close() may report a deferred error
    *t.fd = -1;
    if (error != 0 || closed != 0) cannot_write(t.given, error != 0 ? error : closed);
}

// A new file gets 0666 less the umask (which can only be read by setting it); a replaced one
// keeps its mode and, where the user may set it, its owner: only root may give a file away,
// and anyone else's replacement is theirs, as an editor's would be. chown() clears
// set-user-ID bits, so the mode comes after.
inline int set_mode(int fd, const Target& t)
{
    const mode_t mask = ::umask(022);
    ::umask(mask);
    if (t.exists && ::fchown(fd, t.owner, t.group) != 0 && errno != EPERM) return errno;
    return ::fchmod(fd, t.exists ? t.mode : 0666 & ~mask) == 0 ? 0 : errno;
}

// An exclusive lock on each folder, taken in one order (device, inode) by every run, so that
// two runs never wait for each other in a circle; one per folder (a second open of it would
// wait on the first). A folder that cannot be opened is not locked.
class FolderLocks {
public:
    explicit FolderLocks(const std::vector<std::string>& folders)
    {
        for (const std::string& folder : folders) {
            const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
            struct stat st {};
            if (fd >= 0 && (::fstat(fd, &st) != 0 || !locks_.emplace(std::pair{st.st_dev, st.st_ino}, fd).second))
                ::close(fd);
        }
        for (const auto& [folder, fd] : locks_)
            while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {}
    }
    FolderLocks(const FolderLocks&) = delete;
    FolderLocks& operator=(const FolderLocks&) = delete;
    ~FolderLocks()
    {
        for (const auto& [folder, fd] : locks_) ::close(fd);  // closing releases the lock
    }

private:
    std::map<std::pair<dev_t, ino_t>, int> locks_;  // in that order, one descriptor a folder
};

}  // namespace detail

// The new bytes of one regular file, in a temporary file beside it until swapped in.
class StagedFile {
public:
    // Throws IoError, leaving nothing behind.
    StagedFile(const Target& target, std::string_view bytes)
        : target_(target), temp_(detail::join(detail::folder_of(target.file), ".raystep-XXXXXX"))
    {
        const int fd = detail::above_standard_streams(interrupt::create_temporary(temp_, slot_));
        if (fd < 0) {
            const int error = errno;
            temp_.clear();
            detail::cannot_stage(target, error);
        }
        int error = detail::write_all(fd, bytes);
        if (error == 0) error = detail::set_mode(fd, target);
        if (error == 0 && ::fsync(fd) != 0) error = errno;
        if (::close(fd) != 0 && error == 0) error = errno;
        if (error != 0) {
            discard();
            cannot_write(target.given, error);
        }
    }
    StagedFile(const StagedFile&) = delete;
    StagedFile& operator=(const StagedFile&) = delete;
    ~StagedFile() { discard(); }

    const Target& target() const { return target_; }

    // Puts the new file in place, the old one (if any) under the temporary name; on a file
    // system that cannot exchange (EINVAL: FAT, NFS), a plain rename, which cannot be undone.
    // False, with errno set, when the rename fails.
    bool swap_in()
    {
        const char* temp = temp_.c_str();
        const char* file = target_.file.c_str();
        if (::renameat2(AT_FDCWD, temp, AT_FDCWD, file, RENAME_EXCHANGE) == 0) {
            state_ = State::exchanged;
            struct stat old {};  // an exchange takes anything: a folder made there meanwhile
            if (::lstat(temp, &old) != 0 || S_ISREG(old.st_mode) || S_ISLNK(old.st_mode)) return true;
            swap_back();
            errno = S_ISDIR(old.st_mode) ? EISDIR : EEXIST;
            return false;
        }
        if (errno != ENOENT && errno != EINVAL) return false;
        const State after = errno == ENOENT ? State::created : State::replaced;
        if (::rename(temp, file) != 0) return false;
        state_ = after;
        return true;
    }

    // Undoes swap_in(): the old file back in place (a new file taken away again).
    void swap_back()
    {
        if (state_ == State::exchanged)
            ::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, target_.file.c_str(), RENAME_EXCHANGE);
        if (state_ == State::created) ::rename(target_.file.c_str(), temp_.c_str());
        if (state_ != State::replaced) state_ = State::staged;
    }

    // Once every file is in place: the old file goes, the temporary name is forgotten.
    void finish()
    {
        if (state_ != State::exchanged) temp_.clear();
        discard();
    }

private:
    enum class State { staged, exchanged, created, replaced };

    void discard() noexcept
    {
        if (!temp_.empty()) ::unlink(temp_.c_str());
        interrupt::forget(slot_);
        slot_ = -1;
        temp_.clear();
    }

    const Target& target_;
    std::string temp_;  // the temporary name; empty once nothing is left under it
    int slot_ = -1;     // its place in the list a signal handler removes
    State state_ = State::staged;
};

// One output and its bytes; `wanted` false: checked, but this run had nothing to put there.
struct Output {
    NamedOutput name;
    Target target;
    std::string bytes;
    bool wanted = false;
};

// Throws IoError; a failure leaves every file as it was (a device or a pipe may have had its
// bytes already).
inline void write_outputs(std::vector<Output>& outputs)
{
    std::vector<std::unique_ptr<StagedFile>> files;
    std::vector<std::string> folders;
    for (Output& o : outputs)
        if (o.wanted && o.target.is_file()) {
            files.push_back(std::make_unique<StagedFile>(o.target, o.bytes));
            folders.push_back(detail::folder_of(o.target.file));
        }
    for (Output& o : outputs)
        if (o.wanted && !o.target.is_file()) detail::write_through(o.target, o.bytes);
    const detail::FolderLocks locks(folders);  // then all in place, or none (see the top)
    const interrupt::Holdback held;
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (files[i]->swap_in()) continue;
        const int error = errno;
        for (std::size_t j = i; j-- > 0;) files[j]->swap_back();
        cannot_write(files[i]->target().given, error);
    }
    for (const auto& f : files) f->finish();
}

inline void write_file_atomically(const std::string& path, std::string_view bytes)
{
    std::vector<Output> one{{{"", path}, resolve_output(path), std::string(bytes), true}};
    write_outputs(one);
}

}  // namespace raystep
