// What the clumped mill writes (Scene 1, clumped_mill.hpp): its impacts CSV and summary into
// the run's folder (the names are clumped_mill_spec.hpp's), the paper's first impacts it is
// compared with, and its console report.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "clumped_mill/clumped_mill.hpp"

namespace rm {

struct RunContext;

std::string impactsCsv(const std::vector<FirstImpact>& impacts);
nlohmann::json clumpedMillSummaryJson(const ClumpedMillSpec& spec, const ClumpedMillResult& r);
// Says how many ribbons missed (no contact within run.follow_time) and what that means.
std::string missesMessage(const ClumpedMillSummary& s);

// Writes impacts.csv and summary.json into context.outDir, then prints the console report: the
// status line, the top and bottom impacts with their speeds, the paper's average, and the cost.
void reportClumpedMill(const RunContext& context, const ClumpedMillSpec& spec,
                       const ClumpedMillResult& r);

}  // namespace rm
