// What every scene's report does the same way: printf-formatted text for its CSV rows and
// console lines, null for a summary value its run did not measure, the indented lines under
// its console headline (the observers' notes among them), and what it says after its plot
// script; and the headline of those that say their status and its message. Header-only, so the run
// layer's library sources are unchanged.
#pragma once

#include <cstdarg>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/stats.hpp"
#include "run/run_record.hpp"

namespace rm {

// printf's `format` with its arguments, as a string of any length.
[[gnu::format(printf, 1, 0)]] inline std::string formatTextV(const char* format,
                                                             std::va_list args) {
  std::va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, again);
  va_end(again);
  std::string s(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(s.data(), s.size() + 1, format, args);
  return s;
}

[[gnu::format(printf, 1, 2)]] inline std::string formatText(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::string s = formatTextV(format, args);
  va_end(args);
  return s;
}

// Appends printf's `format` with its arguments to `out`: a CSV row, a line of a message.
[[gnu::format(printf, 2, 3)]] inline void appendText(std::string& out, const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  out += formatTextV(format, args);
  va_end(args);
}

// A summary value: `value` where the run measured it, null where it did not (never a 0 that
// reads like a measurement).
inline nlohmann::json valueOrNull(bool measured, double value) {
  return measured ? nlohmann::json(value) : nlohmann::json(nullptr);
}

// A sample's mean with its 95 % interval for a summary: {n, mean, sd, ci95_half_width}, the
// half width null below two samples.
inline nlohmann::json intervalJson(const MeanInterval& m) {
  return {{"n", m.n},
          {"mean", m.mean},
          {"sd", m.sd},
          {"ci95_half_width", valueOrNull(m.n >= 2, m.half_width)}};
}

// " +- H<what> (95 %, n N)" for a console line, values times `scale` (100 for percent); empty
// below two samples.
inline std::string intervalText(const MeanInterval& m, double scale, const char* what) {
  if (m.n < 2) return "";
  return formatText(" +- %.2g%s (95 %%, n %d)", scale * m.half_width, what, m.n);
}

// A scene's console headline: "<scene>: <status> (<status message>), <what>", without the
// parentheses when the run has no message. `status`, when given, is the word the summary
// writes instead of the record's (e.g. "finished_with_misses", run/run_state.hpp).
inline void printReportHeadline(const std::string& scene, const RunRecord& r,
                                const std::string& what, const std::string& status = "") {
  const std::string word = status.empty() ? runStatusName(r.status) : status;
  const std::string message = r.message.empty() ? "" : " (" + r.message + ")";
  std::printf("%s: %s%s, %s\n", scene.c_str(), word.c_str(), message.c_str(), what.c_str());
}

// One indented line of a console report, under its headline: "  <text>".
inline void printReportLine(const std::string& text) {
  std::printf("  %s\n", text.c_str());
}

// The observers' notes (frames, videos, VTK written; SceneOutputs::finish), one line each.
inline void printReportNotes(const std::vector<std::string>& notes) {
  for (const std::string& note : notes) printReportLine(note);
}

// After `scene`'s plot script returned `exitCode`: "  <shown>" on stdout if it succeeded, else
// on stderr that it failed (its results are written either way).
inline void reportPlotScript(const std::string& scene, int exitCode, const std::string& shown) {
  if (exitCode == 0) {
    printReportLine(shown);
  } else {
    std::cerr << scene << ": the plot script failed (results are written)\n";
  }
}

}  // namespace rm
