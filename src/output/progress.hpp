// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The progress report of a run on stderr: percent of the end time, simulated time, steps/s and
/// the estimated time left. On a terminal one line redrawn twice a second; otherwise (a batch log,
/// a pipe) a new line every `log_interval`, so that a log shows how far a run got.
#include <chrono>
#include <cstdint>
#include <string>

namespace brisance::output {

class ProgressLine {
public:
  /// Seconds between lines when stderr is not a terminal.
  static constexpr double log_interval = 5.0;

  /// `enabled`: report at all (a library caller may not want it).
  ProgressLine(bool enabled, double end_time);
  /// Reports when the interval has passed since the last report.
  void update(double time, std::int64_t steps);
  /// Reports `text` instead of the percent line, at the same pace (e.g. a stage with no end time).
  void update_text(const std::string& text);
  /// Ends the terminal line (newline) if anything was drawn.
  void finish();

private:
  /// True (and the clock reset) when a report is due.
  bool due();
  void print(const std::string& text);

  bool enabled_;
  bool terminal_;
  bool drawn_ = false;
  double end_time_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace brisance::output
