// Running the clumped-mill scene to completion and writing its outputs.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "clumped_mill/clumped_mill.hpp"
#include "run/run_loop.hpp"

namespace rm {

using RunOptions = SceneRunOptions<ClumpedMillScene>;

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
