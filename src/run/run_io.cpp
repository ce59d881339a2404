#include "run/run_io.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace rm {

std::string readFileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot read");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeFileAtomic(const std::filesystem::path& path, const std::string& content) {
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << content;
    out.flush();
    if (!out) throw std::runtime_error("write failed: " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                             ec.message());
  }
}

void prepareOutputDir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw std::runtime_error("cannot create output folder " + dir.string() +
                             (ec ? ": " + ec.message() : ""));
  }
}

void claimOutputDir(const std::filesystem::path& dir, const std::vector<std::string>& outputs,
                    bool force, const std::string& forceOption) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw std::invalid_argument("output folder " + dir.string() + " is a file, not a folder");
  }
  if (fs::is_directory(dir, ec) && !fs::is_empty(dir, ec)) {
    std::vector<std::string> present;
    for (const auto& e : fs::directory_iterator(dir, ec)) present.push_back(e.path().filename());
    std::sort(present.begin(), present.end());
    if (!force) {
      std::string list;
      for (std::size_t i = 0; i < present.size() && i < 5; ++i) {
        list += (i ? ", " : "") + present[i];
      }
      if (present.size() > 5) list += ", ...";
      throw std::invalid_argument("output folder " + dir.string() + " is not empty (" + list +
                                  "): give a new folder, or " + forceOption +
                                  " to replace the run in it");
    }
    for (const auto& name : present) {
      const bool ours = std::find(outputs.begin(), outputs.end(), name) != outputs.end() ||
                        name.find(".tmp.") != std::string::npos;
      if (!ours) continue;
      fs::remove_all(dir / name, ec);
      if (ec) {
        throw std::invalid_argument("cannot clear " + (dir / name).string() + ": " + ec.message());
      }
    }
  }
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw std::invalid_argument("cannot create output folder " + dir.string() +
                                (ec ? ": " + ec.message() : ""));
  }
}

std::string newRunId() {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  std::random_device rd;
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s-%d-%08x", stamp, static_cast<int>(::getpid()), rd());
  return buf;
}

namespace {
std::atomic<int> gSignals{0};
std::atomic<bool> gExitOnSecond{true};
extern "C" void onSignal(int) {
  if (gSignals.fetch_add(1) > 0 && gExitOnSecond.load()) std::_Exit(130);
}
}  // namespace

void installInterruptHandler(bool exitOnSecond) {
  gExitOnSecond = exitOnSecond;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
}

bool interruptRequested() {
  return gSignals.load(std::memory_order_relaxed) > 0;
}

int interruptCount() {
  return gSignals.load(std::memory_order_relaxed);
}

std::string formatDuration(double s) {
  if (!(s >= 0) || s > 1e7) return "?";
  const long total = static_cast<long>(s + 0.5);
  char buf[32];
  if (total >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", total / 3600, (total / 60) % 60);
  } else if (total >= 60) {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", total / 60, total % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  }
  return buf;
}

Progress::Progress(std::string label, double endTime, bool enabled, double periodSeconds)
    : label_(std::move(label)),
      endTime_(endTime),
      enabled_(enabled),
      period_(periodSeconds),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

double Progress::wallSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double simTime, const std::string& extra) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < period_) return;
  last_ = now;
  const double wall = wallSeconds();
  const double rate = simTime > 0 ? wall / simTime : 0.0;  // wall s per simulated s
  const double left = simTime > 0 ? (endTime_ - simTime) * rate : -1.0;
  char buf[256];
  std::snprintf(buf, sizeof buf, "[%s] t = %.2f / %.2f s simulated, %.2f wall s per sim s, ",
                label_.c_str(), simTime, endTime_, rate);
  std::cerr << buf << "elapsed " << formatDuration(wall) << ", left <= " << formatDuration(left)
            << (extra.empty() ? "" : ", ") << extra << "\n";
}

void Progress::finish(double simTime, const std::string& extra) {
  if (!enabled_) return;
  char buf[256];
  std::snprintf(buf, sizeof buf, "[%s] done: %.2f s simulated in ", label_.c_str(), simTime);
  std::cerr << buf << formatDuration(wallSeconds()) << (extra.empty() ? "" : ", ") << extra << "\n";
}

}  // namespace rm
