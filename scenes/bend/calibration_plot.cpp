#include "bend/calibration_plot.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace rm {

void writeCalibrationPlot(const std::string& path, const std::vector<CalibrationPoint>& points,
                          const std::vector<std::string>& seriesNames, double target,
                          double tolerance) {
  const int W = 800, H = 560, left = 80, right = 30, top = 30, bottom = 60;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  double sMax = 0, fMax = target * (1 + 2 * tolerance);
  for (const auto& p : points) {
    sMax = std::max(sMax, p.strength);
    fMax = std::max(fMax, p.force);
  }
  sMax *= 1.15;
  fMax *= 1.15;
  auto px = [&](double s, double f) {
    return cv::Point(left + static_cast<int>((W - left - right) * s / sMax),
                     H - bottom - static_cast<int>((H - top - bottom) * f / fMax));
  };
  cv::rectangle(img, px(0, target * (1 - tolerance)), px(sMax, target * (1 + tolerance)),
                cv::Scalar(220, 235, 220), cv::FILLED);
  cv::line(img, px(0, target), px(sMax, target), cv::Scalar(0, 120, 0), 1, cv::LINE_AA);
  cv::line(img, px(0, 0), px(sMax, 0), cv::Scalar(0, 0, 0), 1);
  cv::line(img, px(0, 0), px(0, fMax), cv::Scalar(0, 0, 0), 1);
  char buf[96];
  for (int i = 0; i <= 5; ++i) {
    const double s = sMax * i / 5, f = fMax * i / 5;
    std::snprintf(buf, sizeof buf, "%.2f", s / 1e6);
    cv::putText(img, buf, px(s, 0) + cv::Point(-14, 20), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    std::snprintf(buf, sizeof buf, "%.2f", f);
    cv::putText(img, buf, px(0, f) + cv::Point(-55, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::putText(img, "bond strength (MPa)", cv::Point(W / 2 - 80, H - 15), cv::FONT_HERSHEY_SIMPLEX,
              0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "breakage force (N)", cv::Point(5, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  static const cv::Scalar colours[] = {
      {200, 80, 30}, {30, 30, 200}, {30, 150, 30}, {160, 30, 160}, {0, 140, 220}};
  for (const auto& p : points) {
    cv::circle(img, px(p.strength, p.force), 5, colours[p.series % 5], cv::FILLED, cv::LINE_AA);
  }
  for (std::size_t k = 0; k < seriesNames.size(); ++k) {
    cv::circle(img, cv::Point(W - 220, top + 20 + 22 * static_cast<int>(k)), 5, colours[k % 5],
               cv::FILLED, cv::LINE_AA);
    cv::putText(img, seriesNames[k], cv::Point(W - 205, top + 25 + 22 * static_cast<int>(k)),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write plot " + path);
}

}  // namespace rm
