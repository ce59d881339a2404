// What a scene executable writes besides its results: frames, VTK and plots. One object the
// executable feeds from its run loop's observer; scenes share it.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "frame_recorder.hpp"
#include "vtk_writer.hpp"

namespace rm {

class ParamSet;

// A scene's plot script, which render.plots runs on the run's folder once its results are
// written.
struct PlotScript {
  std::string script;  // from the source root, "scenes/<scene>/plot_<scene>.py"; empty: none
  std::string output;  // what it writes into the run's folder: a folder of figures, or one figure
  bool folder = true;  // output is a folder (the script's --out-dir), else one figure (--out)
};

struct OutputSpec {
  FrameSpec frames;    // render.*
  VtkSpec vtk;         // vtk.*
  bool plots = false;  // render.plots: run the scene's plot script at the end
  PlotScript plot;     // the scene's own (not a key)

  void registerParams(ParamSet& params);
  // Throws std::invalid_argument naming the key when an interval is shorter than a time step
  // (every step would then be written more than once) or no view is chosen.
  void validate(double timeStep) const;
};

class SceneOutputs {
 public:
  SceneOutputs(const std::filesystem::path& outDir, const OutputSpec& spec,
               const Eigen::AlignedBox3d& viewBounds);
  void observe(double time, const SnapshotAt& snapshotAt);
  // Closes the videos; returns one line per thing written or not written.
  std::vector<std::string> finish();

 private:
  std::unique_ptr<FrameRecorder> frames_;
  std::unique_ptr<VtkRecorder> vtk_;
};

// Runs <script>, a path from the source tree's root (a scene's own plot script:
// "scenes/<scene>/plot_<scene>.py"), with Debian's python3 (the one with matplotlib; set at
// configure time by RIBBONMILL_PYTHON). Returns the script's exit status.
int runPlotScript(const std::string& script, const std::vector<std::string>& args);

}  // namespace rm
