// bend_test: Scene 2, the three-point bend test of a bonded ribbon (paper 2.3, 3.2).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "bend_test/bend_test.hpp"
#include "bend_test_snapshot.hpp"
#include "core/config.hpp"
#include "renderer.hpp"
#include "run/exit_codes.hpp"
#include "run/run_io.hpp"
#include "run/scene_cli.hpp"

int main(int argc, char** argv) {
  rm::BendTestSpec spec;
  rm::SceneCommand cmd;
  cmd.name = "bend_test";
  cmd.description =
      "Three-point bend test of a bonded-sphere ribbon (paper 2.3, 3.2): force-displacement "
      "curve, breakage force, broken bonds.";
  cmd.seedKey = "run.seed";
  cmd.registerParams = [&spec](rm::ParamSet& p) { spec.registerParams(p); };
  cmd.outputs = {"force_displacement.csv", "broken_bonds.csv", "frames",
                 "fig11_force_displacement.png"};
  cmd.sphereCount = [&spec] {
    return static_cast<double>(spec.ribbon.spheresLong()) * spec.ribbon.spheresWide();
  };
  cmd.validate = [&spec] { rm::BendTestScene check(spec); };
  cmd.run = [&spec](const rm::RunContext& context) {
    const std::string& outDir = context.outDir;
    rm::BendRunOptions options;
    options.progress = !context.quiet;
    // Side-view frames (the shared renderer) every run.frame_interval of blade travel from
    // touching, and the last: fragments coloured, broken bonds marked.
    const std::filesystem::path frames = std::filesystem::path(outDir) / "frames" / "side";
    int frame = 0;
    double nextFrame = 0;
    std::unique_ptr<rm::Renderer> renderer;
    if (spec.frame_interval > 0) {
      rm::prepareOutputDir(frames);
      options.observer = [&](const rm::BendTestScene& scene) {
        if (scene.displacement() < nextFrame && !scene.done()) return;
        if (!renderer) {
          rm::RenderStyle style;
          style.width = 1200;
          style.height = 360;
          renderer = std::make_unique<rm::Renderer>(rm::bendTestViewBounds(scene), style);
        }
        std::vector<unsigned char> png;
        cv::imencode(".png", renderer->render(rm::bendTestSnapshot(scene), rm::View::Side), png);
        char name[32];
        std::snprintf(name, sizeof name, "%06d.png", frame++);
        rm::writeFileAtomic(frames / name, std::string(png.begin(), png.end()));
        nextFrame = scene.displacement() + spec.frame_interval;
      };
    }
    const rm::BendTestResult r = rm::runBendTest(spec, options);
    const std::filesystem::path out(outDir);
    rm::writeFileAtomic(out / "force_displacement.csv", rm::forceCsv(r.samples));
    rm::writeFileAtomic(out / "broken_bonds.csv", rm::brokenBondsCsv(r.broken));
    const nlohmann::json summary = rm::bendTestSummaryJson(spec, r);
    rm::writeRunSummary(context, summary);
    const auto& ref = summary["reference"];
    std::printf("bend_test: %s (%s), formula %s, %d spheres, %d bonds\n",
                rm::runStatusName(r.status), r.message.c_str(),
                summary["formula"].get<std::string>().c_str(), r.spheres, r.bonds_total);
    std::printf("  peak %.3f N at %.3f mm; beam estimate %.3f N (span %.1f mm), paper %.2f N\n",
                r.peak_force, 1e3 * r.displacement_at_peak,
                ref["beam_estimate_peak_nominal_span_N"].get<double>(), 1e3 * spec.support.span,
                ref["paper_simulated_peak_N"].get<double>());
    std::printf(
        "  elastic slope %.1f N/m; Euler-Bernoulli %.1f N/m (span %.1f mm), %.1f N/m "
        "(effective span %.2f mm)\n",
        r.elastic_slope, ref["euler_bernoulli_slope_nominal_span_N_per_m"].get<double>(),
        1e3 * spec.support.span, ref["euler_bernoulli_slope_effective_span_N_per_m"].get<double>(),
        1e3 * r.effective_span);
    std::printf("  %d bonds broken, %d fragments; dt %.3g s, wall %.1f s, %.3g sphere-steps/s\n",
                static_cast<int>(r.broken.size()), r.fragments, r.bond_time_step, r.wall_seconds,
                summary["sphere_steps_per_s"].get<double>());
    return rm::runExitCode("bend_test", r);
  };
  return rm::runSceneMain(argc, argv, cmd);
}
