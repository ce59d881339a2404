#include "scene_outputs.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

#include "core/config.hpp"

#ifndef RIBBONMILL_PYTHON
#define RIBBONMILL_PYTHON "python3"
#endif
#ifndef RIBBONMILL_SOURCE_DIR
#define RIBBONMILL_SOURCE_DIR "."
#endif

namespace rm {

void OutputSpec::registerParams(ParamSet& p) {
  frames.registerParams(p, "render");
  p.flag("render.plots", &plots, "run the scene's plot script on its outputs at the end");
  vtk.registerParams(p, "vtk");
}

void OutputSpec::validate(double timeStep) const {
  if (frames.enabled && frames.interval < timeStep) {
    throw std::invalid_argument("render.interval = " + formatReal(frames.interval) +
                                " s is shorter than solver.time_step = " + formatReal(timeStep) +
                                " s");
  }
  if (vtk.enabled && vtk.interval < timeStep) {
    throw std::invalid_argument("vtk.interval = " + formatReal(vtk.interval) +
                                " s is shorter than solver.time_step = " + formatReal(timeStep) +
                                " s");
  }
  if (frames.enabled && frames.views().empty()) {
    throw std::invalid_argument(
        "render.views: at least one of render.views.end, .side, .oblique must be true");
  }
}

SceneOutputs::SceneOutputs(const std::filesystem::path& outDir, const OutputSpec& spec,
                           const Eigen::AlignedBox3d& viewBounds) {
  if (spec.frames.enabled)
    frames_ = std::make_unique<FrameRecorder>(outDir, spec.frames, viewBounds);
  if (spec.vtk.enabled) vtk_ = std::make_unique<VtkRecorder>(outDir, spec.vtk);
}

void SceneOutputs::observe(double time, const SnapshotAt& snapshotAt) {
  if (frames_) frames_->observe(time, snapshotAt);
  if (vtk_) vtk_->observe(time, snapshotAt);
}

std::vector<std::string> SceneOutputs::finish() {
  std::vector<std::string> notes;
  if (frames_) {
    frames_->finish();
    notes.push_back("wrote " + std::to_string(frames_->frames()) + " frames per view to frames/");
    for (const auto& n : frames_->notes()) notes.push_back(n);
  }
  if (vtk_) {
    notes.push_back("wrote " + std::to_string(vtk_->outputs()) +
                    " VTK steps to vtk/ (spheres.pvd, bars.pvd, mill.vtp)");
  }
  return notes;
}

namespace {
// Single-quoted for the shell.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

int runPlotScript(const std::string& script, const std::vector<std::string>& args) {
  std::string cmd =
      quoted(RIBBONMILL_PYTHON) + " " + quoted(std::string(RIBBONMILL_SOURCE_DIR) + "/" + script);
  for (const auto& a : args) cmd += " " + quoted(a);
  // What this process printed comes first: with stdout in a file or a pipe it is still in our
  // buffer, and the script's own lines would land above the report they follow.
  std::fflush(stdout);
  std::cout.flush();
  const int status = std::system(cmd.c_str());
  return status;
}

}  // namespace rm
