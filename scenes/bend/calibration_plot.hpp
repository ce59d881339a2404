// Plot of calibration trials: simulated breakage force against bond strength, one colour per
// modulus, with the target and its tolerance band.
#pragma once

#include <string>
#include <vector>

namespace rm {

struct CalibrationPoint {
  double strength = 0;  // Pa
  double force = 0;     // N
  int series = 0;       // modulus index
};

void writeCalibrationPlot(const std::string& path, const std::vector<CalibrationPoint>& points,
                          const std::vector<std::string>& seriesNames, double target,
                          double tolerance);

}  // namespace rm
