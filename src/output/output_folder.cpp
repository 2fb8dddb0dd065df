// SPDX-License-Identifier: GPL-3.0-or-later
#include "output/output_folder.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/error.hpp"

namespace brisance::output {

bool holds_run_results(const std::filesystem::path& folder) {
  return std::filesystem::exists(folder / "summary.json") || std::filesystem::exists(folder / "scenario.toml");
}

namespace {

/// True if a process with this id exists (kill with signal 0 probes without sending anything).
bool process_alive(long pid) { return pid > 0 && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& folder) : file_(folder / folder_lock_name) {
  if (std::filesystem::exists(folder) && !std::filesystem::is_directory(folder))
    throw InputError(fmt::format("-o {}: exists and is not a folder", folder.string()));
  std::filesystem::create_directories(folder);
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int descriptor = open(file_.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (descriptor >= 0) {
      const std::string pid = fmt::format("{}\n", static_cast<long>(getpid()));
      const bool written = write(descriptor, pid.data(), pid.size()) == static_cast<ssize_t>(pid.size());
      close(descriptor);
      if (!written) break;
      return;
    }
    if (errno != EEXIST) break;
    long holder = 0;
    std::ifstream(file_) >> holder;
    if (process_alive(holder))
      throw InputError(
          fmt::format("-o {}: another brisance run (process {}) is writing this folder; wait until it "
                      "ends, or choose another folder (remove {} only if no such run exists)",
                      folder.string(), holder, file_.string()));
    std::filesystem::remove(file_);  // left by a run that was killed: take it over
  }
  throw InputError(fmt::format("-o {}: cannot create {} ({})", folder.string(), file_.string(), std::strerror(errno)));
}

FolderLock::~FolderLock() {
  std::error_code ignored;
  std::filesystem::remove(file_, ignored);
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
