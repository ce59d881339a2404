#include "frame_recorder.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/config.hpp"
#include "run/run_io.hpp"

namespace rm {

void FrameSpec::registerParams(ParamSet& p, const std::string& prefix) {
  p.flag(prefix + ".enabled", &enabled, "write PNG frames to frames/<view>/ (and MP4s)");
  p.real(prefix + ".interval", &interval, "s", "simulated time between frames", 1e-5, 1e4);
  p.integer(prefix + ".width", &width, "px", "frame width", 64, 8192);
  p.integer(prefix + ".height", &height, "px", "frame height", 64, 8192);
  p.integer(prefix + ".supersample", &supersample, "-",
            "render at this many times the size and average down (antialiasing)", 1, 4);
  p.flag(prefix + ".views.end", &view_end, "end view along the mill axis (paper Figs 4, 7)");
  p.flag(prefix + ".views.side", &view_side, "side view from -y");
  p.flag(prefix + ".views.oblique", &view_oblique, "oblique 3D view");
  p.choice(prefix + ".colour", &colour, {{"ribbon", ColourBy::Group}, {"speed", ColourBy::Speed}},
           "colour spheres by ribbon/fragment id or by speed (with a colour bar)");
  p.real(prefix + ".speed_max", &speed_max, "m/s", "speed at the top of the colour bar", 1e-3, 1e3);
  p.flag(prefix + ".video", &video, "also write frames/<view>.mp4 when an encoder is available");
  p.real(prefix + ".fps", &fps, "1/s", "frames per second of the MP4", 1.0, 240.0);
}

std::vector<View> FrameSpec::views() const {
  std::vector<View> v;
  if (view_end) v.push_back(View::End);
  if (view_side) v.push_back(View::Side);
  if (view_oblique) v.push_back(View::Oblique);
  return v;
}

RenderStyle FrameSpec::style() const {
  RenderStyle s;
  s.width = width;
  s.height = height;
  s.supersample = supersample;
  s.colour = colour;
  s.speed_max = speed_max;
  return s;
}

bool OutputSchedule::next(double t, double* due) {
  const double d = static_cast<double>(next_) * interval_;
  if (d > t + 1e-9) return false;
  *due = d;
  ++next_;
  return true;
}

void writePng(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", image, buf)) throw std::runtime_error("cannot encode " + path.string());
  writeFileAtomic(path, std::string(buf.begin(), buf.end()));
}

FrameRecorder::FrameRecorder(const std::filesystem::path& outDir, const FrameSpec& spec,
                             const Eigen::AlignedBox3d& bounds)
    : outDir_(outDir / "frames"),
      spec_(spec),
      renderer_(bounds, spec.style()),
      views_(spec.views()),
      schedule_(spec.interval) {
  if (views_.empty()) {
    throw std::invalid_argument("render.views: at least one of end, side, oblique must be true");
  }
  for (View v : views_) {
    prepareOutputDir(outDir_ / viewName(v));
    std::unique_ptr<cv::VideoWriter> video;
    if (spec.video) {
      // MPEG-4 part 2 ("mp4v") is in every FFmpeg build; H.264 needs an optional encoder.
      const auto path = outDir_ / (std::string(viewName(v)) + ".partial.mp4");
      video = std::make_unique<cv::VideoWriter>(path.string(),
                                                cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                                                spec.fps, cv::Size(spec.width, spec.height));
      if (!video->isOpened()) {
        notes_.push_back(std::string("no MP4 for the ") + viewName(v) +
                         " view: this OpenCV has no MPEG-4 encoder (FFmpeg backend); PNG frames "
                         "are written");
        video.reset();
        std::error_code ec;
        std::filesystem::remove(path, ec);
      }
    }
    videos_.push_back(std::move(video));
  }
}

FrameRecorder::~FrameRecorder() {
  try {
    finish();
  } catch (...) {
  }
}

void FrameRecorder::observe(double time, const SnapshotAt& snapshotAt) {
  double due = 0;
  while (schedule_.next(time, &due)) {
    const SceneSnapshot snap = snapshotAt(due);
    char name[32];
    std::snprintf(name, sizeof name, "%06ld.png", schedule_.count() - 1);
    for (std::size_t k = 0; k < views_.size(); ++k) {
      const cv::Mat img = renderer_.render(snap, views_[k]);
      writePng(outDir_ / viewName(views_[k]) / name, img);
      if (videos_[k]) videos_[k]->write(img);
    }
  }
}

void FrameRecorder::finish() {
  if (finished_) return;
  finished_ = true;
  for (std::size_t k = 0; k < views_.size(); ++k) {
    if (!videos_[k]) continue;
    videos_[k]->release();
    const std::string view = viewName(views_[k]);
    std::error_code ec;
    std::filesystem::rename(outDir_ / (view + ".partial.mp4"), outDir_ / (view + ".mp4"), ec);
    notes_.push_back(ec ? "cannot finish " + view + ".mp4: " + ec.message()
                        : "wrote frames/" + view + ".mp4 (MPEG-4, " +
                              std::to_string(schedule_.count()) + " frames)");
  }
}

}  // namespace rm
