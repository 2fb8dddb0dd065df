// SPDX-License-Identifier: GPL-3.0-or-later
#include "output/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace brisance::output {

ProgressLine::ProgressLine(bool enabled, double end_time)
    : enabled_(enabled),
      terminal_(isatty(fileno(stderr)) != 0),
      end_time_(end_time),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

bool ProgressLine::due() {
  if (!enabled_) return false;
  const auto now = std::chrono::steady_clock::now();
  const auto interval = terminal_ ? std::chrono::duration<double>(0.5) : std::chrono::duration<double>(log_interval);
  if (now - last_ < interval) return false;
  last_ = now;
  return true;
}

void ProgressLine::print(const std::string& text) {
  if (terminal_) {
    fmt::print(stderr, "\r{}   ", text);
    drawn_ = true;
  } else {
    fmt::print(stderr, "brisance: {}\n", text);
  }
  std::fflush(stderr);
}

void ProgressLine::update(double time, std::int64_t steps) {
  if (!due()) return;
  const double elapsed = std::chrono::duration<double>(last_ - start_).count();
  const double fraction = time / end_time_;
  const double remaining = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  print(fmt::format("[{:5.1f}%] t = {:.4e} s  step {}  {:.3g} steps/s  ETA {:.0f} s", 100.0 * fraction, time, steps,
                    static_cast<double>(steps) / elapsed, remaining));
}

void ProgressLine::update_text(const std::string& text) {
  if (due()) print(text);
}

void ProgressLine::finish() {
  if (drawn_) fmt::print(stderr, "\n");
  drawn_ = false;
}

}  // namespace brisance::output
