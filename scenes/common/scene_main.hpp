// What every scene executable's main (scenes/<scene>/<scene>_main.cpp) does the same way: a
// SceneCommand (run/scene_cli.hpp) whose run the shared outputs observe (render/scene_outputs.hpp:
// frames, MP4s, VTK and the scene's plot script). The main names its scene's own parts (its
// spec, the outputs' defaults, its view, snapshot, run function, report and exit rule); these
// make the command's keys and outputs and its run. Header-only: templates over the scene.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "run/run_loop.hpp"
#include "run/run_record.hpp"
#include "run/scene_cli.hpp"
#include "run/scene_report.hpp"
#include "scene_outputs.hpp"

namespace rm {

// The shared outputs' defaults of a scene seen from the side (the bend test, the drop test, the
// shear cell): frames on, every `interval` s of simulated time, `width` x `height` px, the side
// view only. (The mills keep OutputSpec's own: frames off, the end view.)
inline OutputSpec sideViewOutputs(double interval, int width, int height) {
  OutputSpec outputs;
  outputs.frames.enabled = true;
  outputs.frames.interval = interval;
  outputs.frames.width = width;
  outputs.frames.height = height;
  outputs.frames.view_end = false;
  outputs.frames.view_side = true;
  return outputs;
}

// The command of scene executable `name` whose run the shared outputs observe: the spec's keys
// and the outputs' (render.*, vtk.*), seeded by run.seed; for --force, the run's own `files`,
// the observers' frames/ and vtk/ and what the plot script writes. The main adds sphereCount,
// validate and run (observedRun). `spec` and `outputs` must outlive the command.
template <class Spec>
SceneCommand observedSceneCommand(const std::string& name, const std::string& description,
                                  Spec& spec, OutputSpec& outputs, std::vector<std::string> files) {
  SceneCommand cmd;
  cmd.name = name;
  cmd.description = description;
  cmd.seedKey = "run.seed";
  cmd.registerParams = [&spec, &outputs](ParamSet& p) {
    spec.registerParams(p);
    outputs.registerParams(p);
  };
  files.insert(files.end(), {"frames", "vtk"});
  if (!outputs.plot.output.empty()) files.push_back(outputs.plot.output);
  cmd.outputs = std::move(files);
  return cmd;
}

// Why a finished run's result is incomplete (exit code 4, run/exit_codes.hpp); none if whole.
template <class Result>
using IncompleteRule = std::function<std::optional<std::string>(const Result&)>;

// The run of an observed scene: makes the observers (frames and VTK of `snapshot` within
// `viewBounds(spec)`), calls `run(spec, options)` with options that feed them after every step
// (and show progress unless --quiet), then `report(context, spec, result)`, which writes the
// run's files and summary and prints its console report; then the observers' notes, the plot
// script (render.plots), and the exit code (runExitCode, finished but `incomplete` 4).
// `snapshot(scene)` draws the scene's current state; a scene that can jump over time (the
// clumped mill) takes `snapshot(scene, t)` and draws it at the frame's time t.
template <class Scene, class Spec, class ViewBounds, class Snapshot, class Run, class Report>
std::function<int(const RunContext&)> observedRun(
    const Spec& spec, const OutputSpec& outputs, ViewBounds viewBounds, Snapshot snapshot, Run run,
    Report report,
    IncompleteRule<std::invoke_result_t<Run, const Spec&, SceneRunOptions<Scene>>> incomplete =
        {}) {
  return [&spec, &outputs, viewBounds, snapshot, run, report,
          incomplete](const RunContext& context) {
    SceneOutputs observers(context.outDir, outputs, viewBounds(spec));
    SceneRunOptions<Scene> options;
    options.progress = !context.quiet;
    options.observer = [&observers, &snapshot](const Scene& scene) {
      observers.observe(scene.time(), [&](double t) {
        if constexpr (std::is_invocable_v<const Snapshot&, const Scene&, double>) {
          return snapshot(scene, t);
        } else {
          return snapshot(scene);
        }
      });
    };
    const auto r = run(spec, options);
    report(context, spec, r);
    printReportNotes(observers.finish());
    if (outputs.plots && !outputs.plot.script.empty()) {
      const PlotScript& plot = outputs.plot;
      const std::string path = (std::filesystem::path(context.outDir) / plot.output).string();
      reportPlotScript(
          context.executable,
          runPlotScript(plot.script, {context.outDir, plot.folder ? "--out-dir" : "--out", path}),
          (plot.folder ? "plots in " : "plot ") + path);
    }
    const std::optional<std::string> why = incomplete ? incomplete(r) : std::nullopt;
    return runExitCode(context.executable, r, why.has_value(), why.value_or(""));
  };
}

}  // namespace rm
