// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/study_report.hpp"

#include <fmt/format.h>

#include <algorithm>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "report/line_plot.hpp"

namespace brisance::app {
namespace {

/// A CSV field as RFC 4180 writes it: quoted, with its quotes doubled, when it holds a comma, a
/// quote or a line break (a label such as "Fig. 6: 11.5 m column, 3 m stemming").
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

constexpr double missing = std::numeric_limits<double>::quiet_NaN();

/// The number at a dotted summary.json path ("holes.hole.equivalent_radius"), NaN if absent.
double metric_value(const nlohmann::json& summary, const std::string& path) {
  std::string pointer;
  for (const char c : path) pointer += c == '.' ? '/' : c;
  const nlohmann::json::json_pointer at("/" + pointer);
  if (!summary.contains(at) || !summary.at(at).is_number()) return missing;
  return summary.at(at).get<double>();
}

std::string cell(double value) { return std::isfinite(value) ? fmt::format("{:.6g}", value) : ""; }

std::ofstream open(const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw Error(ExitCode::failure, fmt::format("cannot write {}", file.string()));
  return out;
}

/// The leading number of a label ("10 MPa" → 10), NaN when it has none.
double leading_number(const std::string& label) {
  try {
    std::size_t used = 0;
    const double value = std::stod(label, &used);
    return used > 0 ? value : missing;
  } catch (const std::exception&) {
    return missing;
  }
}

/// The abscissa of each value of an axis: its leading numbers when all have one, else 0, 1, 2...
std::vector<double> abscissae(const StudyAxis& axis, std::string& unit) {
  std::vector<double> x;
  bool numeric = true;
  for (const std::string& label : axis.labels) {
    x.push_back(leading_number(label));
    numeric = numeric && std::isfinite(x.back());
  }
  unit.clear();
  if (!numeric) {
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<double>(i);
    return x;
  }
  const std::string& first = axis.labels.front();
  std::size_t used = 0;
  std::stod(first, &used);
  unit = first.substr(used);
  unit.erase(0, unit.find_first_not_of(' '));
  return x;
}

std::string file_name(const std::string& text) {
  std::string out;
  for (const char c : text) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  return out;
}

/// "a=x, b=y" for the axes other than `skip` (all when skip is out of range).
std::string combination(const Study& study, const StudyRun& run, std::size_t skip) {
  std::string text;
  for (std::size_t a = 0; a < study.axes.size(); ++a) {
    if (a == skip) continue;
    text += (text.empty() ? "" : ", ") + study.axes[a].name + " = " + study.axes[a].labels[run.index[a]];
  }
  return text;
}

/// One PNG of `values[run]` against the axis `axis`, one series per combination of the others.
void plot_against_axis(const Study& study, const std::vector<StudyRun>& runs, const std::vector<double>& values, std::size_t axis,
                       const std::string& title, const std::filesystem::path& file, const std::vector<std::size_t>& only_runs) {
  std::string unit;
  const std::vector<double> x = abscissae(study.axes[axis], unit);
  std::map<std::string, report::PlotSeries> series;
  for (const std::size_t r : only_runs) {
    report::PlotSeries& s = series[combination(study, runs[r], axis)];
    s.name = combination(study, runs[r], axis);
    s.x.push_back(x[runs[r].index[axis]]);
    s.y.push_back(values[r]);
  }
  report::LinePlot plot;
  plot.title = title;
  plot.x_label = study.axes[axis].name + (unit.empty() ? "" : " [" + unit + "]");
  plot.y_label = title;
  for (auto& [name, s] : series) plot.series.push_back(std::move(s));
  report::write_line_plot(file, plot);
}

}  // namespace

void write_study_report(const Study& study, const std::vector<StudyRun>& runs, const std::vector<int>& exit_codes,
                        const std::filesystem::path& folder) {
  // metric[m][r]
  std::vector<std::vector<double>> metric(study.metrics.size(), std::vector<double>(runs.size(), missing));
  nlohmann::json example_summary;  // of the first successful run
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::ifstream in(folder / "runs" / runs[r].name / "summary.json");
    if (!in) continue;
    nlohmann::json summary;
    try {
      summary = nlohmann::json::parse(in);
    } catch (const std::exception&) {
      continue;
    }
    for (std::size_t m = 0; m < study.metrics.size(); ++m) metric[m][r] = metric_value(summary, study.metrics[m]);
    if (exit_codes[r] == 0 && example_summary.is_null()) example_summary = summary;
  }
  // A metric that no successful run has is misspelt (or of another engine): say so, not a blank column.
  std::vector<std::string> unknown_metrics;
  if (!example_summary.is_null())
    for (std::size_t m = 0; m < study.metrics.size(); ++m)
      if (std::none_of(metric[m].begin(), metric[m].end(), [](double v) { return std::isfinite(v); }))
        unknown_metrics.push_back(study.metrics[m]);

  StudyTables tables;
  std::ofstream csv = open(folder / "study.csv");
  std::ostringstream md;
  csv << "run";
  md << "|";
  for (const StudyAxis& axis : study.axes) csv << "," << csv_field(axis.name), md << " " << axis.name << " |";
  for (const std::string& m : study.metrics) csv << "," << m, md << " " << m << " |";
  csv << ",exit_code\n";
  md << " exit |\n|";
  for (std::size_t c = 0; c < study.axes.size() + study.metrics.size() + 1; ++c) md << "---|";
  md << "\n";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    csv << csv_field(runs[r].name);
    md << "|";
    for (std::size_t a = 0; a < study.axes.size(); ++a) {
      csv << "," << csv_field(study.axes[a].labels[runs[r].index[a]]);
      md << " " << study.axes[a].labels[runs[r].index[a]] << " |";
    }
    for (std::size_t m = 0; m < study.metrics.size(); ++m)
      csv << "," << cell(metric[m][r]), md << " " << cell(metric[m][r]) << " |";
    csv << "," << exit_codes[r] << "\n";
    md << " " << exit_codes[r] << " |\n";
  }

  std::vector<std::size_t> all(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) all[r] = r;
  for (std::size_t m = 0; m < study.metrics.size(); ++m) {
    plot_against_axis(study, runs, metric[m], 0, study.metrics[m], folder / (file_name(study.metrics[m]) + ".png"), all);
    tables.plots.emplace_back(study.metrics[m], file_name(study.metrics[m]) + ".png");
  }

  for (const StudyRatio& ratio : study.ratios) {
    // Pairs: runs at the numerator value, each with the run that differs only on the ratio's axis.
    std::vector<std::vector<double>> value(study.metrics.size(), std::vector<double>(runs.size(), missing));
    std::vector<std::size_t> numerators;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (runs[r].index[ratio.axis] != ratio.numerator) continue;
      std::vector<std::size_t> partner_index = runs[r].index;
      partner_index[ratio.axis] = ratio.denominator;
      for (std::size_t p = 0; p < runs.size(); ++p)
        if (runs[p].index == partner_index)
          for (std::size_t m = 0; m < study.metrics.size(); ++m) value[m][r] = metric[m][r] / metric[m][p];
      numerators.push_back(r);
    }
    const std::string stem = file_name(ratio.name);
    std::ofstream ratio_csv = open(folder / (stem + ".csv"));
    md << "\n## " << ratio.name << " = " << study.metrics.front() << " at " << study.axes[ratio.axis].name << " = "
       << study.axes[ratio.axis].labels[ratio.numerator] << " / at " << study.axes[ratio.axis].labels[ratio.denominator]
       << "\n\n|";
    bool first = true;
    for (std::size_t a = 0; a < study.axes.size(); ++a) {
      if (a == ratio.axis) continue;
      ratio_csv << (first ? "" : ",") << study.axes[a].name, md << " " << study.axes[a].name << " |";
      first = false;
    }
    for (const std::string& m : study.metrics)
      ratio_csv << (first ? "" : ",") << ratio.name << "(" << m << ")", md << " " << m << " |", first = false;
    ratio_csv << "\n";
    md << "\n|";
    for (std::size_t c = 0; c + 1 < study.axes.size() + study.metrics.size(); ++c) md << "---|";
    md << "\n";
    for (const std::size_t r : numerators) {
      first = true;
      md << "|";
      for (std::size_t a = 0; a < study.axes.size(); ++a) {
        if (a == ratio.axis) continue;
        ratio_csv << (first ? "" : ",") << study.axes[a].labels[runs[r].index[a]];
        md << " " << study.axes[a].labels[runs[r].index[a]] << " |";
        first = false;
      }
      for (std::size_t m = 0; m < study.metrics.size(); ++m)
        ratio_csv << (first ? "" : ",") << cell(value[m][r]), md << " " << cell(value[m][r]) << " |", first = false;
      ratio_csv << "\n";
      md << "\n";
    }
    const std::size_t other = ratio.axis == 0 ? (study.axes.size() > 1 ? 1 : 0) : 0;
    if (other != ratio.axis) {
      plot_against_axis(study, runs, value[0], other, ratio.name + " of " + study.metrics.front(), folder / (stem + ".png"),
                        numerators);
      tables.plots.emplace_back(ratio.name + " of " + study.metrics.front(), stem + ".png");
    }
    tables.ratio.push_back(std::move(value));
  }

  tables.markdown = md.str();
  tables.metric = std::move(metric);
  std::ofstream study_md = open(folder / "study.md");
  study_md << "# Study " << study.name << "\n\nBase scenario: `" << study.base.filename().string() << "`, " << runs.size()
           << " runs.\n\n"
           << tables.markdown;
  if (study.report.enabled) write_study_markdown(study, runs, exit_codes, tables, folder);
  if (!unknown_metrics.empty()) {
    std::string keys;
    for (const auto& [key, value] : example_summary.items()) keys += (keys.empty() ? "" : ", ") + key;
    throw InputError(
        fmt::format("study {}: metric '{}' is in no successful run's summary.json (its columns are blank); "
                    "a metric is a dotted path into summary.json, whose top-level entries are: {}. Fix it and rerun with "
                    "--report-only: the runs are kept",
                    study.name, unknown_metrics.front(), keys));
  }
}

}  // namespace brisance::app
