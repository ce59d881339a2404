// The renderer and its recorders: known states render to the expected pixels, frame counts
// follow the schedule, and observing a run does not change it.
#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "clumped_mill/clumped_mill_report.hpp"
#include "clumped_mill/clumped_mill_snapshot.hpp"
#include "engine/body_state.hpp"
#include "renderer.hpp"
#include "scene_outputs.hpp"

namespace rm {
namespace {

// A 0.1 m cube about the origin in a 400 x 400 image without annotations: the 2 % margins
// leave 384 px for 0.1 m, so 3840 px/m, and the cube's centre maps to the image centre.
constexpr double kScale = 3840.0;
Eigen::AlignedBox3d cube() {
  return {Eigen::Vector3d(-0.05, -0.05, -0.05), Eigen::Vector3d(0.05, 0.05, 0.05)};
}
RenderStyle plainStyle() {
  RenderStyle s;
  s.width = 400;
  s.height = 400;
  s.annotate = false;
  s.supersample = 1;  // one sample per pixel: exact coverage; see the supersampled test
  return s;
}

// Brightness k of a pixel meant to be k * colour, read in the colour's strongest channel (the
// least quantised).
double brightness(const cv::Vec3b& p, const cv::Vec3b& colour) {
  int m = 0;
  for (int i = 1; i < 3; ++i) {
    if (colour[i] > colour[m]) m = i;
  }
  return static_cast<double>(p[m]) / colour[m];
}

struct Coverage {
  double pixels = 0;  // pixels mostly covered by the disc (more than half-way from background)
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  int outside = 0;  // changed pixels farther than radius + 1 px from the expected centre
};

Coverage coverage(const cv::Mat& img, const Eigen::Vector2d& centre, double radiusPx,
                  const cv::Vec3b& colour) {
  const cv::Vec3b bg = backgroundColour();
  Coverage c;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      if (p == bg) continue;
      const Eigen::Vector2d q(x + 0.5, y + 0.5);
      if ((q - centre).norm() > radiusPx + 1.0) ++c.outside;
      // Fraction of the way from background to the darkest shade of the colour, in the
      // channel where they differ most.
      int k = 0;
      for (int i = 1; i < 3; ++i) {
        if (std::abs(bg[i] - Renderer::kAmbient * colour[i]) >
            std::abs(bg[k] - Renderer::kAmbient * colour[k]))
          k = i;
      }
      const double f = (bg[k] - p[k]) / (bg[k] - Renderer::kAmbient * colour[k]);
      if (f > 0.5) {
        c.pixels += 1;
        c.centroid += q;
      }
    }
  }
  if (c.pixels > 0) c.centroid /= c.pixels;
  return c;
}

// With one sample per pixel and with 2 x 2 supersampling (the default).
TEST(Renderer, OneSphereCoversItsDiscInItsColourInEveryView) {
  for (int ss : {1, 2}) {
    SCOPED_TRACE("supersample " + std::to_string(ss));
    RenderStyle style = plainStyle();
    style.supersample = ss;
    const Renderer renderer(cube(), style);
    const double tol = ss == 1 ? 1.0 : 1.5;  // averaging rounded samples adds up to 0.5
    SceneSnapshot scene;
    SphereSnapshot s;
    s.centre = Eigen::Vector3d(0.01, 0.02, -0.015);
    s.radius = 0.005;  // 19.2 px
    s.group = 3;
    scene.spheres.push_back(s);
    const double r = s.radius * kScale;
    // End view: +y right, +z up. Side view: +x right, +z up. Pixel = 200 + 3840 * offset.
    const Eigen::Vector2d endCentre(200 + kScale * 0.02, 200 + kScale * 0.015);
    const Eigen::Vector2d sideCentre(200 + kScale * 0.01, 200 + kScale * 0.015);
    for (auto [view, expected] :
         {std::pair{View::End, endCentre}, std::pair{View::Side, sideCentre}}) {
      SCOPED_TRACE(viewName(view));
      EXPECT_NEAR(renderer.camera(view).pixelsPerMetre(), kScale, 1e-9);
      EXPECT_LT((renderer.camera(view).project(s.centre) - expected).norm(), 1e-9);
      const cv::Mat img = renderer.render(scene, view);
      const cv::Vec3b colour = groupColour(3);
      const Coverage c = coverage(img, expected, r, colour);
      // The pixel count of a disc differs from pi r^2 by about its perimeter's worth of
      // partial pixels at most; antialiased edges put it far closer.
      EXPECT_NEAR(c.pixels, std::numbers::pi * r * r, 2 * std::numbers::pi * r * 0.25);
      EXPECT_LT((c.centroid - expected).norm(), 0.25);
      EXPECT_EQ(c.outside, 0);
      // Fully covered pixels are the colour scaled by a brightness in [kAmbient, 1], and the
      // brightest (facing the light) is the colour itself.
      int brightest = 0;
      for (int y = 0; y < img.rows; ++y) {
        for (int x = 0; x < img.cols; ++x) {
          const Eigen::Vector2d q(x + 0.5, y + 0.5);
          if ((q - expected).norm() > r - 1.0) continue;
          const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
          const double k = brightness(p, colour);
          EXPECT_GE(k, Renderer::kAmbient - 0.01);
          EXPECT_LE(k, 1.0 + 1e-9);
          for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], k * colour[i], tol) << x << "," << y;
          brightest = std::max(brightest, static_cast<int>(p[2]));
        }
      }
      EXPECT_GE(brightest, colour[2] - 3);  // red is group 3's strongest channel
    }
  }
}

TEST(Renderer, NearerSphereIsDrawnOverFartherWhateverTheInputOrder) {
  const Renderer renderer(cube(), plainStyle());
  SceneSnapshot scene;
  SphereSnapshot far, near;
  far.centre = Eigen::Vector3d(-0.02, 0, 0);  // the end view looks from +x
  far.radius = 0.004;
  far.group = 1;
  near = far;
  near.centre.x() = 0.02;
  near.group = 0;
  scene.spheres = {near, far};
  for (int order = 0; order < 2; ++order) {
    const cv::Mat img = renderer.render(scene, View::End);
    // The centre pixel is bright: it is the near sphere's colour scaled, not the far one's.
    const cv::Vec3b p = img.at<cv::Vec3b>(200, 200);
    const cv::Vec3b c = groupColour(0);
    const double k = brightness(p, c);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], k * c[i], 1.0);
    std::swap(scene.spheres[0], scene.spheres[1]);
  }
}

TEST(Renderer, ABoxInFrontHidesASphereAndABrokenBondIsMarked) {
  const Renderer renderer(cube(), plainStyle());
  SceneSnapshot scene;
  SphereSnapshot s;
  s.centre = Eigen::Vector3d(-0.02, 0, 0);
  s.radius = 0.004;
  scene.spheres = {s};
  const cv::Vec3b sphereCentre = renderer.render(scene, View::End).at<cv::Vec3b>(200, 200);
  // A box whose centre lies behind the sphere's (x = -0.03 < -0.02; the end view looks from
  // +x) but whose front face (x = 0.015) is in front of it: sorting by centres would draw the
  // sphere over the box; the depth test hides it.
  scene.boxes.push_back({Eigen::Vector3d(-0.03, 0, 0), Eigen::Vector3d(0.045, 0.01, 0.01)});
  const cv::Vec3b hidden = renderer.render(scene, View::End).at<cv::Vec3b>(200, 200);
  EXPECT_NE(hidden, sphereCentre);
  EXPECT_LE(std::abs(int(hidden[0]) - int(hidden[2])), 40);  // grey steel, not the blue sphere
  // Two spheres side by side (side view) with a broken bond: red at the bond's midpoint.
  SceneSnapshot pair;
  SphereSnapshot a = s, b = s;
  a.centre = Eigen::Vector3d(-0.01, 0, 0);
  b.centre = Eigen::Vector3d(0.01, 0, 0);
  a.radius = b.radius = 0.003;
  pair.spheres = {a, b};
  pair.bonds.push_back({0, 1, 0.0, true});
  const cv::Vec3b mid = renderer.render(pair, View::Side).at<cv::Vec3b>(200, 200);
  EXPECT_GT(mid[2], 150);
  EXPECT_LT(mid[0], 100);
  EXPECT_LT(mid[1], 100);
}

TEST(Renderer, SpeedColouringUsesTheColourBarEnds) {
  EXPECT_EQ(speedColour(0.0, 5.0), speedColour(-1.0, 5.0));
  EXPECT_EQ(speedColour(5.0, 5.0), speedColour(50.0, 5.0));
  EXPECT_NE(speedColour(0.0, 5.0), speedColour(5.0, 5.0));
  RenderStyle style = plainStyle();
  style.colour = ColourBy::Speed;
  const Renderer renderer(cube(), style);
  SceneSnapshot scene;
  SphereSnapshot s;
  s.radius = 0.005;
  s.velocity = Eigen::Vector3d(3, 0, 4);  // 5 m/s: the top of the bar
  scene.spheres.push_back(s);
  const cv::Mat img = renderer.render(scene, View::End);
  const cv::Vec3b top = speedColour(5.0, 5.0);
  const Coverage c = coverage(img, Eigen::Vector2d(200, 200), s.radius * kScale, top);
  EXPECT_NEAR(c.pixels, std::numbers::pi * std::pow(s.radius * kScale, 2), 30.0);
}

// A short clumped-mill case: two ribbons, removed at their first impact, with idle jumps
// before and between releases.
ClumpedMillSpec smallMill() {
  ClumpedMillSpec spec;
  spec.feeder.ribbon_count = 2;
  spec.feeder.interval = 0.3;
  spec.follow_time = 0.4;
  spec.seed = 7;
  return spec;
}

TEST(ClumpedMillSnapshot, RebuildsSkippedIdleTimeExactly) {
  ClumpedMillScene scene(smallMill());
  ASSERT_TRUE(scene.skipIdleTime());  // jumps to the first release (random phase > 0)
  const double release = scene.time();
  ASSERT_GT(release, 0.0);
  scene.step();
  const SceneSnapshot now = clumpedMillSnapshot(scene, scene.time());
  EXPECT_EQ(now.time, scene.time());
  EXPECT_EQ(now.spheres.size(), scene.clump().bodyFrameCentres().size());
  const SceneSnapshot before = clumpedMillSnapshot(scene, 0.5 * release);
  EXPECT_EQ(before.time, 0.5 * release);
  EXPECT_TRUE(before.spheres.empty());
  ASSERT_EQ(before.bars.size(), 4u);
  // Bar 0 at the rotor angle of that time: phase 45 deg + omega t.
  const double a =
      45.0 * std::numbers::pi / 180.0 + 50.0 * 2 * std::numbers::pi / 60.0 * 0.5 * release;
  EXPECT_NEAR(before.bars[0].a.y(), 0.175 * std::cos(a), 1e-12);
  EXPECT_NEAR(before.bars[0].a.z(), 0.175 * std::sin(a), 1e-12);
  // The live sphere centres are the body's pose applied to the template.
  const Eigen::Vector3d c0 = scene.clump().bodyFrameCentres()[0];
  const Eigen::Vector3d p = bodyState(scene.live()[0].body).pointAt(c0);
  EXPECT_NEAR((now.spheres[0].centre - p).norm(), 0.0, 1e-15);
}

int filesIn(const std::filesystem::path& dir, const std::string& ext) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.path().extension() == ext;
  return n;
}

TEST(SceneOutputs, FramesFollowTheIntervalAndLeaveThePhysicsBitIdentical) {
  const ClumpedMillSpec spec = smallMill();
  RunOptions quiet;
  quiet.progress = false;
  const ClumpedMillResult plain = runClumpedMill(spec, quiet);
  ASSERT_EQ(plain.status, RunStatus::Finished);

  const auto out = std::filesystem::temp_directory_path() / "ribbonmill_test_render";
  std::filesystem::remove_all(out);
  OutputSpec outputs;
  outputs.frames.enabled = true;
  outputs.frames.interval = 0.02;
  outputs.frames.width = 160;
  outputs.frames.height = 120;
  outputs.frames.view_side = true;
  outputs.frames.video = true;  // end and side MP4s, checked below when an encoder exists
  outputs.vtk.enabled = true;
  outputs.vtk.interval = 0.1;
  ClumpedMillResult observed;
  std::vector<std::string> notes;
  {
    SceneOutputs observers(out, outputs, clumpedMillViewBounds(spec));
    RunOptions options = quiet;
    options.observer = [&observers](const ClumpedMillScene& scene) {
      observers.observe(scene.time(), [&scene](double t) { return clumpedMillSnapshot(scene, t); });
    };
    observed = runClumpedMill(spec, options);
    notes = observers.finish();
  }
  // Bit-identical physics: the same CSV text (printed to 5-6 digits) and the same doubles.
  EXPECT_EQ(impactsCsv(observed.impacts), impactsCsv(plain.impacts));
  ASSERT_EQ(observed.impacts.size(), plain.impacts.size());
  for (std::size_t i = 0; i < plain.impacts.size(); ++i) {
    EXPECT_EQ(observed.impacts[i].time, plain.impacts[i].time);
    EXPECT_EQ(observed.impacts[i].speed, plain.impacts[i].speed);
    EXPECT_EQ(observed.impacts[i].point, plain.impacts[i].point);
  }
  EXPECT_EQ(observed.steps, plain.steps);
  EXPECT_EQ(observed.simulated_time, plain.simulated_time);

  // One frame per interval from t = 0 to the end of the run, inclusive.
  const double T = observed.simulated_time;
  int expectedFrames = 0;
  for (int k = 0; k * 0.02 <= T; ++k) ++expectedFrames;
  EXPECT_GT(expectedFrames, 10);
  EXPECT_EQ(filesIn(out / "frames" / "end", ".png"), expectedFrames);
  EXPECT_EQ(filesIn(out / "frames" / "side", ".png"), expectedFrames);
  // The MP4 holds every frame (OpenCV reads it back), unless this OpenCV has no encoder, which
  // the run must then say.
  for (const char* view : {"end", "side"}) {
    const auto mp4 = out / "frames" / (std::string(view) + ".mp4");
    if (!std::filesystem::exists(mp4)) {
      bool said = false;
      for (const auto& n : notes) said |= n.find("no MP4") != std::string::npos;
      EXPECT_TRUE(said) << "no " << mp4 << " and no note saying why";
      continue;
    }
    cv::VideoCapture video(mp4.string());
    ASSERT_TRUE(video.isOpened());
    int frames = 0;
    cv::Mat f;
    while (video.read(f)) {
      EXPECT_EQ(f.cols, 160);
      EXPECT_EQ(f.rows, 120);
      ++frames;
    }
    EXPECT_EQ(frames, expectedFrames) << view;
  }
  int expectedVtk = 0;
  for (int k = 0; k * 0.1 <= T; ++k) ++expectedVtk;
  EXPECT_EQ(filesIn(out / "vtk", ".vtp"), 2 * expectedVtk + 1);  // spheres, bars; mill.vtp
  EXPECT_TRUE(std::filesystem::exists(out / "vtk" / "spheres.pvd"));
  std::filesystem::remove_all(out);
}

TEST(OutputSpec, RejectsIntervalsShorterThanAStepAndNoViews) {
  OutputSpec o;
  o.frames.enabled = true;
  o.frames.interval = 1e-5;
  EXPECT_THROW(o.validate(1e-4), std::invalid_argument);
  o.frames.interval = 0.01;
  EXPECT_NO_THROW(o.validate(1e-4));
  o.frames.view_end = false;
  EXPECT_THROW(o.validate(1e-4), std::invalid_argument);
}

}  // namespace
}  // namespace rm
