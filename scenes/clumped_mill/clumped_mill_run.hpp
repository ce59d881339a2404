// Running the clumped-mill scene to completion and writing its outputs.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "clumped_mill/clumped_mill.hpp"

namespace rm {

struct RunOptions {
  bool progress = true;  // progress lines on stderr
  bool stopOnInterrupt = true;
  // Called with the scene once before the first step and after every step; it may only read
  // the scene (rendering, VTK output), so a run with or without it gives the same numbers.
  std::function<void(const ClumpedMillScene&)> observer;
};

// The run's record (status, cost; run/run_record.hpp) and the scene's results.
struct ClumpedMillResult : RunRecord {
  std::vector<FirstImpact> impacts;
  ClumpedMillSummary summary;
};

// Runs the scene until it finishes, goes unstable or is interrupted.
ClumpedMillResult runClumpedMill(const ClumpedMillSpec& spec, const RunOptions& options);

std::string impactsCsv(const std::vector<FirstImpact>& impacts);
nlohmann::json clumpedMillSummaryJson(const ClumpedMillSpec& spec, const ClumpedMillResult& r);
// Says how many ribbons missed (no contact within run.follow_time) and what that means.
std::string missesMessage(const ClumpedMillSummary& s);

}  // namespace rm
