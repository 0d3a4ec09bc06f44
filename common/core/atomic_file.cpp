#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/errors.hpp"
#include "core/language.hpp"

namespace fs = std::filesystem;
using ms::i18n::format;

namespace ms {

namespace {
std::atomic<unsigned> tempCounter{0};  // two writers in one process (F12 during a recording) never share a name

[[noreturn]] void fail(const std::string& target, int err, const std::string& temp = "") {
    if (!temp.empty()) ::unlink(temp.c_str());
    throw RuntimeError(format(_("cannot write {1}: {2}"), {target, errnoText(err)}));
}

// A link to a file kept elsewhere (a presets file in a dotfiles repository) is written through,
// not replaced by a plain file.
std::string resolved(const std::string& path) {
    std::error_code ec;
    if (fs::is_symlink(path, ec)) {
        const fs::path real = fs::weakly_canonical(path, ec);
        if (!ec) return real.string();
    }
    return path;
}

// ".NAME.tmp-PID-N" in the target's folder: hidden, and unique to this process and call.
int openTemp(const std::string& target, std::string& temp) {
    const fs::path t(target);
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string name = "." + t.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                                 std::to_string(tempCounter.fetch_add(1));
        temp = (t.parent_path() / name).string();
        const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) return fd;
        if (errno != EEXIST) fail(target, errno);
    }
    fail(target, EEXIST);
}

// Every byte written, then fsync (a full disk can show only there) and close, each checked.
void writeAllAndClose(int fd, std::string_view bytes, const std::string& target, const std::string& temp) {
    // Over RLIMIT_FSIZE the kernel sends SIGXFSZ, which kills by default: the write's EFBIG
    // is the error to report instead.
    std::signal(SIGXFSZ, SIG_IGN);
    const char* data = bytes.data();
    size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, data, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int err = n < 0 ? errno : ENOSPC;
            ::close(fd);
            fail(target, err, temp);
        }
        data += n;
        left -= size_t(n);
    }
    if (::fsync(fd) != 0) {
        const int err = errno;
        ::close(fd);
        fail(target, err, temp);
    }
    if (::close(fd) != 0) fail(target, errno, temp);
}

// The new name survives a power cut only once its folder is synced; a filesystem that cannot
// sync a folder (EINVAL) has already made the rename as durable as it can.
void syncFolderOf(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    const int dir = ::open(parent.empty() ? "." : parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir < 0) return;
    ::fsync(dir);
    ::close(dir);
}
}  // namespace

std::string errnoText(int err) { return std::strerror(err); }

void writeFileAtomic(const std::string& pathGiven, std::string_view bytes) {
    const std::string path = resolved(pathGiven);
    std::string temp;
    const int fd = openTemp(path, temp);
    struct stat old {};
    if (::stat(path.c_str(), &old) == 0)
        ::fchmod(fd, old.st_mode & 07777);  // a presets file kept private stays private
    writeAllAndClose(fd, bytes, pathGiven, temp);
    if (::rename(temp.c_str(), path.c_str()) != 0) fail(pathGiven, errno, temp);
    syncFolderOf(path);
}

std::string writeFileNew(const std::function<std::string(int)>& candidate, std::string_view bytes) {
    const std::string first = candidate(1);
    std::string temp;
    const int fd = openTemp(first, temp);
    writeAllAndClose(fd, bytes, first, temp);
    for (int i = 1; i <= 100000; ++i) {
        const std::string name = candidate(i);
        if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, name.c_str(), RENAME_NOREPLACE) == 0) {
            syncFolderOf(name);
            return name;
        }
        if (errno == EEXIST) continue;
        if (errno != EINVAL && errno != ENOSYS) fail(name, errno, temp);
        // A filesystem without RENAME_NOREPLACE: link() also refuses a name that exists.
        if (::link(temp.c_str(), name.c_str()) == 0) {
            ::unlink(temp.c_str());
            syncFolderOf(name);
            return name;
        }
        if (errno != EEXIST) fail(name, errno, temp);
    }
    fail(first, EEXIST, temp);
}

std::string numberedName(const std::string& stem, const std::string& ext, int i) {
    return i <= 1 ? stem + ext : stem + "-" + std::to_string(i) + ext;
}

std::string makeTempFileBeside(const std::string& target) {
    std::string temp;
    const int fd = openTemp(target, temp);
    if (::close(fd) != 0) fail(target, errno, temp);
    return temp;
}

void commitTempFile(const std::string& temp, const std::string& target) {
    const int fd = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail(target, errno, temp);
    if (::fsync(fd) != 0) {
        const int err = errno;
        ::close(fd);
        fail(target, err, temp);
    }
    ::close(fd);  // read-only: nothing left to flush
    if (::rename(temp.c_str(), target.c_str()) != 0) fail(target, errno, temp);
    syncFolderOf(target);
}

}  // namespace ms
