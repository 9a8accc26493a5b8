#pragma once
// One run per output folder at a time: an exclusive advisory lock (flock) on a file in the
// folder, held for the life of the run. The kernel releases it when the process ends however it
// ends, so a killed run leaves no stale lock.
#include <filesystem>

namespace floe::coordinator {

inline constexpr const char* kFolderLockName = ".floecoupler.lock";

class FolderLock {
 public:
  // Makes the folder if needed and takes its lock, or throws config::CaseError naming the pid
  // of the run that holds it. A folder that cannot be made or written is not locked (the run's
  // folder check refuses it with the reason).
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

}  // namespace floe::coordinator
