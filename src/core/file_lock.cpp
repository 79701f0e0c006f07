#include "core/file_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace conepen {

namespace {

std::string read_holder(int fd) {
    char buf[64] = {};
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    std::string s = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}

bool same_inode(int fd, const std::string& path) {
    struct stat a {
    }, b{};
    return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev &&
           a.st_ino == b.st_ino;
}

}  // namespace

FileLock::FileLock(std::string lock_path, std::string what, bool quiet)
    : path_(std::move(lock_path)) {
    const auto parent = std::filesystem::path(path_).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    for (int attempt = 0; attempt < 100; ++attempt) {
        const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd < 0) throw WriteFailure("cannot create the lock " + io_error_text(path_, errno));
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            const int err = errno;
            const std::string holder = read_holder(fd);
            ::close(fd);
            if (err != EWOULDBLOCK)
                throw RuntimeFailure("cannot lock " + io_error_text(path_, err));
            throw RuntimeFailure(fmt::format(
                "{} is being written by another conepen (process {}, lock {}); wait for it to "
                "finish, or stop that process",
                what, holder.empty() ? "unknown" : holder, path_));
        }
        if (!same_inode(fd, path_)) {  // its holder removed it between our open and flock
            ::close(fd);
            continue;
        }
        const std::string before = read_holder(fd);
        if (!before.empty() && !quiet)
            std::fprintf(stderr,
                         "conepen: note: taking over the lock %s left by process %s, which is no "
                         "longer running\n",
                         path_.c_str(), before.c_str());
        const std::string pid = std::to_string(::getpid()) + "\n";
        if (::ftruncate(fd, 0) != 0 ||
            ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
            const int err = errno;
            ::close(fd);
            throw WriteFailure("cannot write the lock " + io_error_text(path_, err));
        }
        fd_ = fd;
        return;
    }
    throw RuntimeFailure("cannot lock " + path_ + ": it keeps being replaced");
}

FileLock::~FileLock() {
    if (fd_ < 0) return;
    ::unlink(path_.c_str());  // while still locked: no one else holds this inode
    ::close(fd_);
}

std::string run_lock_path(const std::string& run_path) { return run_path + ".lock"; }

std::string study_lock_path(const std::string& study_dir) {
    return (std::filesystem::path(study_dir) / "study.lock").string();
}

}  // namespace conepen
