// SPDX-License-Identifier: GPL-3.0-or-later
#include "output/output_folder.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "core/error.hpp"

namespace brisance::output {

bool holds_run_results(const std::filesystem::path& folder) {
  return std::filesystem::exists(folder / "summary.json") || std::filesystem::exists(folder / "scenario.toml");
}

FolderLock::FolderLock(const std::filesystem::path& folder) : file_(folder / folder_lock_name) {
  if (std::filesystem::exists(folder) && !std::filesystem::is_directory(folder))
    throw InputError(fmt::format("-o {}: exists and is not a folder", folder.string()));
  std::filesystem::create_directories(folder);
  // An advisory lock (flock) on the file, not the file's existence: the kernel releases it when
  // the process ends however it ends, so a run killed with SIGKILL leaves nothing that holds the
  // folder, and two runs starting together cannot both take it.
  descriptor_ = open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (descriptor_ < 0)
    throw InputError(fmt::format("-o {}: cannot create {} ({})", folder.string(), file_.string(), std::strerror(errno)));
  if (flock(descriptor_, LOCK_EX | LOCK_NB) != 0) {
    char text[32] = {};
    const ssize_t length = pread(descriptor_, text, sizeof text - 1, 0);
    close(descriptor_);
    descriptor_ = -1;
    const long holder = length > 0 ? std::strtol(text, nullptr, 10) : 0;
    throw InputError(
        fmt::format("-o {}: another brisance run (process {}) is writing this folder; wait until it ends, "
                    "or choose another folder",
                    folder.string(), holder));
  }
  const std::string pid = fmt::format("{}\n", static_cast<long>(getpid()));
  if (ftruncate(descriptor_, 0) != 0 || pwrite(descriptor_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    close(descriptor_);
    descriptor_ = -1;
    throw InputError(fmt::format("-o {}: cannot write {} ({})", folder.string(), file_.string(), std::strerror(errno)));
  }
}

FolderLock::~FolderLock() {
  if (descriptor_ < 0) return;
  // Removed while still locked, so that a run that opens the name afterwards makes a new file.
  std::error_code ignored;
  std::filesystem::remove(file_, ignored);
  close(descriptor_);
}

void prepare_output_folder(const std::filesystem::path& folder, bool overwrite) {
  if (std::filesystem::exists(folder) && !std::filesystem::is_directory(folder))
    throw InputError(fmt::format("-o {}: exists and is not a folder", folder.string()));
  if (holds_run_results(folder)) {
    if (!overwrite)
      throw InputError(
          fmt::format("-o {}: the folder holds the results of an earlier run; choose another folder, "
                      "or add --overwrite to replace them",
                      folder.string()));
    for (const std::string_view name : run_output_names) std::filesystem::remove_all(folder / name);
  }
  std::filesystem::create_directories(folder);
}

}  // namespace brisance::output
