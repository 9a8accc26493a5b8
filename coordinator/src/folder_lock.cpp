#include "floe/coordinator/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <string>

#include "floe/config/section.hpp"

namespace floe::coordinator {

namespace fs = std::filesystem;

FolderLock::FolderLock(const fs::path& folder) : file_(folder / kFolderLockName) {
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec)) return;  // the folder check says what is wrong
  fs::create_directories(folder, ec);
  fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) return;  // a folder that cannot be made or written: the folder check says so
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    const std::string who = n > 0 ? " (pid " + std::string(pid, static_cast<std::size_t>(n)) + ")" : "";
    throw config::CaseError(folder.string() + ": another floecoupler run" + who +
                            " is writing to this folder; expected it to finish or be stopped before another run "
                            "starts or resumes here");
  }
  const std::string mine = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, mine.data(), mine.size(), 0) < 0) {
    // The pid is only for the message another run gives; the lock is what counts.
  }
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());  // while still held: a run that opens it now fails, one after makes a new one
  ::close(fd_);
}

}  // namespace floe::coordinator
