// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// A run's output folder: a second run into a folder that holds results is refused unless asked
/// to overwrite, and then the earlier run's files go first, so that no picture or table of one run
/// is ever read as another's.
#include <filesystem>
#include <string_view>

namespace brisance::output {

/// Every file and folder a `brisance run` writes into its output folder (tests/unit/io checks that a
/// run writes nothing else). A checkpoint folder belongs to the run too.
inline constexpr std::string_view run_output_names[] = {
    "summary.json", "scenario.toml", "energy.csv", "probes.csv", "gas.csv",       "holes.csv",    "fragments.csv", "passing.csv",
    "passing.png",  "joints.csv",    "fields.pvd", "fields",     "particles.pvd", "particles",    "particles.vtu", "bonds.vtu",
    "cracks.vtu",   "cracks.png",    "insitu.vtu", "insitu.png", "mesh.vtu",      "boundary.vtu", "checkpoint"};

/// The file by which a run holds its output folder while it writes (FolderLock); removed when the
/// run ends, so a finished run leaves only run_output_names behind.
inline constexpr std::string_view folder_lock_name = ".brisance-lock";

/// Holds a run's output folder for the life of the object: creates the folder and
/// `folder_lock_name` in it, locks that file (flock, exclusive) and writes this process's id into
/// it. A second run (or --overwrite, or resume) into a folder that a live process holds is refused
/// with InputError naming that process, so that one run can never delete or interleave with
/// another's files. The kernel drops the lock when the process ends, however it ends, so a file
/// left by a killed run holds nothing.
class FolderLock {
public:
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

private:
  std::filesystem::path file_;
  int descriptor_ = -1;  ///< the open, locked file
};

/// True when `folder` holds an earlier run's results (its summary.json or scenario.toml).
bool holds_run_results(const std::filesystem::path& folder);

/// Creates `folder` for a run. When it holds an earlier run's results, throws InputError (exit 2)
/// naming it, unless `overwrite`: then every file of run_output_names in it is removed first (files
/// of other names, such as a study's log.txt, stay).
void prepare_output_folder(const std::filesystem::path& folder, bool overwrite);

}  // namespace brisance::output
