// One writer per output: a run file, a study folder.
//
// A FileLock holds an exclusive flock(2) on a lock file beside the output (RUN.h5.lock,
// STUDY_DIR/study.lock) for its lifetime; the file holds the holder's PID. A second writer is
// refused at once with a RuntimeFailure that names the holder's PID. The kernel drops a flock
// with the process that held it, so the lock of a process that died (kill -9, a power cut) is
// free: the next writer takes it over and says so. On release the lock file is removed; a
// writer that opened it just before checks after locking that the path still names the file
// it locked, and otherwise locks the new one.
#pragma once

#include <string>

namespace conepen {

class FileLock {
  public:
    // `what` names the output in messages ("run file out/run.h5"); `quiet`: no note on taking
    // over a dead process' lock.
    FileLock(std::string lock_path, std::string what, bool quiet = false);
    ~FileLock();
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;

    const std::string& path() const { return path_; }

  private:
    std::string path_;
    int fd_ = -1;
};

// RUN.h5 -> RUN.h5.lock
std::string run_lock_path(const std::string& run_path);
// DIR -> DIR/study.lock
std::string study_lock_path(const std::string& study_dir);

}  // namespace conepen
