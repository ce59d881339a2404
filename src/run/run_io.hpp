// Run plumbing shared by every scene executable: output folder, atomic writes, progress on
// stderr, and interruption by a signal.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace rm {

// Writes `content` to `path` through a temporary file in the same folder and a rename, so a
// reader (or an interrupted run) never sees a half-written file.
void writeFileAtomic(const std::filesystem::path& path, const std::string& content);

// The whole file as bytes. Throws std::runtime_error naming it if it cannot be opened.
std::string readFileText(const std::filesystem::path& path);

// Creates the output folder (and parents) if needed; throws with a clear message if it cannot.
void prepareOutputDir(const std::filesystem::path& dir);

// The rule for a run's output folder (README, "Output folder"): a folder that does not exist
// or is empty is used as it is. A non-empty one is refused (std::invalid_argument, bad input)
// unless `force`, which first deletes the entries named in `outputs` (what the executable
// writes) and any temporary files left by an earlier run; other entries are left alone.
// Throws std::invalid_argument if `dir` is a file or cannot be created or cleared.
void claimOutputDir(const std::filesystem::path& dir, const std::vector<std::string>& outputs,
                    bool force, const std::string& forceOption = "--force");

// A fresh identifier for one run: UTC time, process id and random bits. A run writes it into
// its config.yaml ("# run_id: ...") and its summary.json ("run_id"), so a summary can be
// matched to the config it was produced with.
std::string newRunId();

// SIGINT / SIGTERM set a flag that long loops poll. With exitOnSecond a second signal exits at
// once (130); without it, signals are only counted (a parent that must reap its children).
void installInterruptHandler(bool exitOnSecond = true);
bool interruptRequested();
int interruptCount();

// Prints "simulated time, rate, estimated time left" to stderr at most every `period`.
class Progress {
 public:
  Progress(std::string label, double endTime, bool enabled, double periodSeconds = 2.0);
  void update(double simTime, const std::string& extra = "");
  void finish(double simTime, const std::string& extra = "");
  // A better end than the one given at construction, once the run knows it.
  void setEndTime(double endTime) { endTime_ = endTime; }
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
