// A deterministic synthetic dive scene: a diver seen from behind (or crossing, turning,
// gliding, leaving), the water between them and the camera, and the distractors, rendered for
// any frame index into an RGB, YUV or grey destination, with the ground truth of that frame.
// The same seed, configuration, size and rate give the same bytes, frame by frame, in any
// order (every frame is a closed-form function of its time).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "common/box.h"
#include "scene/distractors.h"
#include "scene/diver_model.h"
#include "scene/pixel_output.h"
#include "scene/scene_config.h"
#include "scene/scene_geometry.h"
#include "scene/seafloor.h"
#include "scene/water_effects.h"
#include "scene/water_optics.h"

namespace divertrack {

// Ground truth of one frame, in pixels of the frame.
struct SceneTruth {
  bool visible = false;   // some part of the diver is inside the frame
  bool kicking = false;   // the fins oscillate in this frame (and some fin is in the frame)
  Box diver;              // the visible diver, fins included, clipped to the frame
  Box fins;               // union of both fins, clipped (empty when no fin is in the frame)
  double distance = 0.0;  // m, camera to the diver's hips along the camera's heading
  // World (x right, y down, z ahead of the first frame's camera): the diver's hips and heading
  // (when the scene has a diver), the camera's position and yaw.
  Vec3 hips;
  double heading = 0.0;
  Vec3 camera;
  double camera_yaw = 0.0;
  // The buddy (config.route and config.buddy): as above, for the second diver.
  bool has_buddy = false;
  bool buddy_visible = false;
  Box buddy;
  Vec3 buddy_hips;
  double buddy_heading = 0.0;
};

class DiveScene {
 public:
  // Prepares the scene for frames of this size and rate (fps_n/fps_d frames per second; a
  // non-positive rate counts as 30). Renders the static background only when the config or
  // the size changed. Returns false for sizes below 16x16.
  bool Configure(const SceneConfig &config, int width, int height, int fps_n, int fps_d);
  int width() const { return width_; }
  int height() const { return height_; }
  double TimeOf(int64_t frame) const { return double(frame) * fps_d_ / fps_n_; }

  // Renders frame `frame` into `out` (its format, planes and strides; width/height must match
  // the configured size) and returns its truth.
  SceneTruth Render(int64_t frame, const ImageOut &out);
  // Renders into the internal RGB canvas (R first) and returns it; valid until the next call.
  const cv::Mat &RenderRgb(int64_t frame, SceneTruth *truth);
  // The truth alone, without drawing.
  SceneTruth Truth(int64_t frame);
  // A camera on a moving vehicle (issue 17): frames from now on are seen from `position` (m,
  // in the world of the first frame's camera: x right, y down, z ahead) turned by `yaw` (rad,
  // positive to the right). The background is then rendered afresh for every frame, so the
  // floor, rocks and sponges stay where they are in the world. The diver, plants and fish keep
  // their paths in that world. ClearCameraPose() returns to the fixed camera. Rendering the
  // background per frame costs ~10 ms at 320x240 and ~44 ms at 720x480, against 0.8 and 2.6 ms
  // for the fixed camera (tests/bench/bench_dive_scene.cpp, one AMD EPYC core). Water effects
  // (caustics, shimmer, flicker) stay in screen space.
  void SetCameraPose(const Vec3 &position, double yaw);
  void ClearCameraPose() { posed_ = false; }
  DiverPose Pose(int64_t frame) const { return diver_.Pose(TimeOf(frame)); }
  const Distractors &distractors() const { return distractors_; }

 private:
  void SurgeAt(double t, double *dx, double *dy, double *dz) const;
  // The frame's camera: the surge offset (dx, dy), and the vehicle's pose when there is one.
  SceneCamera FrameCamera(double dx, double dy) const;
  SceneTruth ComputeTruth(const DiverPose &pose, const DiverPose &buddy, const SceneCamera &cam);
  // The box of `parts` seen through `cam` (what no boulder hides), clipped to the frame; the
  // fins' box too when `fins` is given.
  Box VisibleBox(const std::vector<DiverPart> &parts, const SceneCamera &cam, Box *fins);
  // This frame's pose of the lead and of the buddy (moved with the surge's fore-aft).
  void Poses(double t, double dz, DiverPose *lead, DiverPose *buddy) const;
  // A diver's parts as solids to draw (storage reused from `*used` on), blurred as `group`.
  void AddDiver(const std::vector<DiverPart> &parts, int group, const SceneCamera &cam,
                size_t *used);
  // The route's boulders as solids to draw (storage reused from `*used` on).
  void BuildBoulders(const SceneCamera &cam, size_t *used);
  // Drops from `pts` the points a boulder hides from the camera.
  void Unoccluded(const SceneCamera &cam, const std::vector<Vec3> &pts, std::vector<Vec3> *out);

  SceneConfig config_;
  bool configured_ = false;
  int width_ = 0, height_ = 0, margin_ = 0;
  double fps_n_ = 30.0, fps_d_ = 1.0;
  double focal_ = 500.0;
  SceneLayout layout_;
  WaterOptics optics_;
  WaterEffects effects_;
  DiverModel diver_;
  DiverModel buddy_;
  bool has_buddy_ = false;
  Distractors distractors_;
  SmoothSignal surge_wander_;
  double surge_phase_ = 0.0;
  bool posed_ = false;
  Vec3 pose_position_;
  double pose_yaw_ = 0.0;

  cv::Mat background_, background_surface_;  // with margin_ on every side, for surge
  cv::Mat canvas_, surface_;                 // this frame
  std::vector<DiverPart> parts_, buddy_parts_;
  std::vector<Vec3> visible_pts_;
  std::vector<Drawable> drawables_;
  std::vector<size_t> order_;
  std::vector<cv::Rect2f> group_bounds_;
  HullScratch scratch_;
};

bool operator==(const SceneConfig &a, const SceneConfig &b);
inline bool operator!=(const SceneConfig &a, const SceneConfig &b) {
  return !(a == b);
}

}  // namespace divertrack
