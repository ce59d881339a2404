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

// The rule for a run's output folder (docs/command-line.md, "Output folder"): a folder that does
// not exist or is empty is used as it is. A non-empty one is refused (std::invalid_argument, bad
// input) unless `force`, which first deletes the entries named in `outputs` (what the executable
// writes) and its own temporaries ("<output>.tmp.<pid>", left by an interrupted atomic
// write); other entries are left alone. Even with `force`, a folder holding another
// executable's run (a config.yaml or summary.json it wrote, campaign.json, ...) is refused.
// `writer` is this executable's name as its config.yaml and summary.json record it (""
// for the running executable's file name).
//
// The folder is claimed atomically: a lock file (.ribbonmill.lock, created with O_EXCL and
// holding a flock) is made before the folder is looked at and kept until the process ends,
// so of two runs racing into one folder exactly one gets it; the other is refused. A lock
// whose process died (a killed run) is recognised and replaced.
// Throws std::invalid_argument if `dir` is a file, cannot be created or cleared, or is in use.
void claimOutputDir(const std::filesystem::path& dir, const std::vector<std::string>& outputs,
                    bool force, const std::string& forceOption = "--force",
                    const std::string& writer = "");
// Removes this process's lock on `dir` (otherwise removed when the process exits).
void releaseOutputDir(const std::filesystem::path& dir);
// The executable that wrote a run's config.yaml: "<name>" from its "# <name> resolved
// configuration" line, or "" if it has none.
std::string runConfigWriter(const std::filesystem::path& config);
// The running executable's file name.
std::string executableName();

// A fresh identifier for one run: UTC time, process id and random bits. A run writes it into
// its config.yaml ("# run_id: ...") and its summary.json ("run_id"), so a summary can be
// matched to the config it was produced with.
std::string newRunId();

// SIGINT, SIGTERM and SIGHUP set a flag that long loops poll. With exitOnSecond a second
// signal exits at once (130); without it, signals are only counted (a parent that must reap
// its children). SIGPIPE is ignored: output into a closed pipe fails quietly and the run goes
// on. Install it first thing in main, before anything a signal could cut short.
void installInterruptHandler(bool exitOnSecond = true);
bool interruptRequested();
int interruptCount();

// Prints "simulated time, rate, estimated time left" to stderr at most every `period`. With a
// `unit` (e.g. "runs") it counts that instead of simulated seconds: "3 / 8 runs".
class Progress {
 public:
  Progress(std::string label, double endTime, bool enabled, double periodSeconds = 2.0,
           std::string unit = "");
  void update(double simTime, const std::string& extra = "");
  void finish(double simTime, const std::string& extra = "");
  // A better end than the one given at construction, once the run knows it.
  void setEndTime(double endTime) { endTime_ = endTime; }
  double wallSeconds() const;

 private:
  std::string label_;
  std::string unit_;
  double endTime_;
  bool enabled_;
  double period_;
  std::chrono::steady_clock::time_point start_, last_;
};

std::string formatDuration(double seconds);

}  // namespace rm
