// A camera on a moving vehicle (issue 17): the world stays where it is while the camera turns
// and moves through it. The fixed camera's frames are not changed by the pose's existence.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/dive_scene.h"
#include "scene/diver_model.h"

namespace divertrack {
namespace {

constexpr int kW = 320, kH = 240;

SceneTruth TruthFrom(DiveScene *scene, int64_t frame, const Vec3 &position, double yaw) {
  scene->SetCameraPose(position, yaw);
  SceneTruth t;
  scene->RenderRgb(frame, &t);
  return t;
}

double CentreX(const Box &b) {
  return b.x + 0.5 * b.width;
}

TEST(CameraPose, AtTheOriginItIsTheFixedCamera) {
  SceneConfig c = ScenarioConfig(Scenario::kReef);
  c.seed = 3;
  DiveScene fixed, posed;
  ASSERT_TRUE(fixed.Configure(c, kW, kH, 30, 1));
  ASSERT_TRUE(posed.Configure(c, kW, kH, 30, 1));
  posed.SetCameraPose(Vec3{}, 0.0);
  SceneTruth a, b;
  const cv::Mat fa = fixed.RenderRgb(40, &a).clone();
  const cv::Mat fb = posed.RenderRgb(40, &b).clone();
  EXPECT_EQ(a.diver.x, b.diver.x);
  EXPECT_EQ(a.diver.width, b.diver.width);
  // The background is rendered anew rather than copied, through the same arithmetic.
  EXPECT_LE(cv::norm(fa, fb, cv::NORM_INF), 1.0);
}

TEST(CameraPose, TurningRightMovesTheDiverLeftByTheAngle) {
  SceneConfig c = ScenarioConfig(Scenario::kOpenWater);
  c.seed = 5;
  c.distance_swing = 0.0;
  DiveScene scene;
  ASSERT_TRUE(scene.Configure(c, kW, kH, 30, 1));
  const SceneTruth ahead = TruthFrom(&scene, 60, Vec3{}, 0.0);
  ASSERT_TRUE(ahead.visible);
  const double yaw = 8.0 * M_PI / 180.0;
  const SceneTruth turned = TruthFrom(&scene, 60, Vec3{}, yaw);
  ASSERT_TRUE(turned.visible);
  // A pinhole 70 degrees across: f = 160 / tan(35 deg); the shift is about f tan(yaw).
  const double f = 0.5 * kW / std::tan(35.0 * M_PI / 180.0);
  const double shift = CentreX(ahead.diver) - CentreX(turned.diver);
  EXPECT_NEAR(shift, f * std::tan(yaw), 0.25 * f * std::tan(yaw));
  const SceneTruth left = TruthFrom(&scene, 60, Vec3{}, -yaw);
  EXPECT_GT(CentreX(left.diver), CentreX(ahead.diver));
}

TEST(CameraPose, ClosingInMakesTheDiverLargerAndTheFloorStays) {
  SceneConfig c = ScenarioConfig(Scenario::kOpenWater);
  c.seed = 5;
  c.distance_swing = 0.0;
  c.snow = c.noise = c.caustics = c.fish = false;
  DiveScene scene;
  ASSERT_TRUE(scene.Configure(c, kW, kH, 30, 1));
  const SceneTruth far = TruthFrom(&scene, 60, Vec3{}, 0.0);
  const SceneTruth near = TruthFrom(&scene, 60, Vec3{0, 0, 1.0}, 0.0);
  ASSERT_TRUE(far.visible && near.visible);
  // 1 m closer: the truth's distance is 1 m less, and the diver (whose fins, nearer still,
  // grow more than the hips) at least distance / (distance - 1) larger.
  EXPECT_NEAR(near.distance, far.distance - 1.0, 1e-9);
  EXPECT_GT(double(near.diver.height) / far.diver.height,
            0.95 * far.distance / (far.distance - 1.0));

  // The floor is the world's: moving the camera up by 0.5 m moves its horizon-side rows
  // little and its near rows a lot; the frames differ.
  scene.SetCameraPose(Vec3{}, 0.0);
  const cv::Mat a = scene.RenderRgb(60, nullptr).clone();
  scene.SetCameraPose(Vec3{0, -0.5, 0}, 0.0);
  const cv::Mat b = scene.RenderRgb(60, nullptr).clone();
  EXPECT_GT(cv::norm(a, b, cv::NORM_L1) / (kW * kH), 1.0);
  scene.ClearCameraPose();
  const cv::Mat fixed = scene.RenderRgb(60, nullptr).clone();
  EXPECT_EQ(cv::norm(a, fixed, cv::NORM_INF), 0.0);
}

// A boulder between the camera and the diver hides them from the truth (every point of theirs
// behind it is dropped); from beside it the diver is in view again.
TEST(CameraPose, ABoulderBetweenTheCameraAndTheDiverHidesThem) {
  SceneConfig c = ScenarioConfig(Scenario::kOpenWater);
  c.seed = 2;
  c.route = true;
  c.snow = c.fish = c.noise = false;
  DiverModel diver;
  diver.Configure(c, std::tan(35.0 * M_PI / 180.0));
  ASSERT_FALSE(diver.route().boulders().empty());
  const RouteBoulder &b = diver.route().boulders().front();
  const int64_t frame = std::llround(b.time * 30.0);
  const Vec3 hips = diver.route().At(frame / 30.0).hips;
  // The camera beyond the boulder, on the line from the diver through its centre, a little
  // below the diver (the line of sight through the boulder's thick middle) and facing them.
  const double dx = b.centre.x - hips.x, dz = b.centre.z - hips.z, d = std::hypot(dx, dz);
  auto facing = [&](const Vec3 &cam) { return std::atan2(hips.x - cam.x, hips.z - cam.z); };
  const Vec3 behind{b.centre.x + dx / d * (b.radius + 2.5), hips.y + 0.4,
                    b.centre.z + dz / d * (b.radius + 2.5)};
  DiveScene scene;
  ASSERT_TRUE(scene.Configure(c, kW, kH, 30, 1));
  const SceneTruth hidden = TruthFrom(&scene, frame, behind, facing(behind));
  EXPECT_FALSE(hidden.visible);
  EXPECT_TRUE(hidden.diver.empty());
  // Moved sideways until the line of sight passes the boulder: in view.
  const Vec3 aside{behind.x - dz / d * (b.radius + 3.0), behind.y,
                   behind.z + dx / d * (b.radius + 3.0)};
  const SceneTruth seen = TruthFrom(&scene, frame, aside, facing(aside));
  EXPECT_TRUE(seen.visible);
  EXPECT_GT(seen.diver.width, 4);
}

}  // namespace
}  // namespace divertrack
