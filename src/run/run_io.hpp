// Run plumbing shared by every scene executable: output folder, atomic writes, progress on
// stderr, and interruption by a signal.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>

namespace rm {

// Writes `content` to `path` through a temporary file in the same folder and a rename, so a
// reader (or an interrupted run) never sees a half-written file.
void writeFileAtomic(const std::filesystem::path& path, const std::string& content);

// Creates the output folder (and parents) if needed; throws with a clear message if it cannot.
void prepareOutputDir(const std::filesystem::path& dir);

// SIGINT / SIGTERM set a flag that long loops poll; a second signal exits at once.
void installInterruptHandler();
bool interruptRequested();

// Prints "simulated time, rate, estimated time left" to stderr at most every `period`.
class Progress {
 public:
  Progress(std::string label, double endTime, bool enabled, double periodSeconds = 2.0);
  void update(double simTime, const std::string& extra = "");
  void finish(double simTime, const std::string& extra = "");
  double wallSeconds() const;

 private:
  std::string label_;
  double endTime_;
  bool enabled_;
  double period_;
  std::chrono::steady_clock::time_point start_, last_;
};

std::string formatDuration(double seconds);

}  // namespace rm
