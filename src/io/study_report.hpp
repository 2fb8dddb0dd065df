// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The tables and plots of a finished study (io/study.hpp).
#include <filesystem>
#include <vector>

#include "io/study.hpp"

namespace brisance::io {

/// Reads each run's summary.json and writes study.csv, study.md, <metric>.png and <ratio>.csv
/// (with a .png) into `folder`. A metric a run lacks (or a failed run) is left empty (NaN in plots).
void write_study_report(const Study& study, const std::vector<StudyRun>& runs, const std::vector<int>& exit_codes,
                        const std::filesystem::path& folder);

}  // namespace brisance::io
