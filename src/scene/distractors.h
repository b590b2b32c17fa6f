// Things in the water that are not the diver and move: a swaying plant (periodic, inside the
// kick band, the wrong colour), a kelp bed swaying in the surge, fish crossing (their tails
// beat too) and marine snow. Each is a closed-form function of time.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "scene/scene_config.h"
#include "scene/scene_geometry.h"
#include "scene/scene_random.h"
#include "scene/seafloor.h"
#include "scene/water_optics.h"

namespace divertrack {

// Something drawn this frame: a convex solid and its colour, sorted with the diver by range.
struct Drawable {
  std::vector<Vec3> pts;
  cv::Scalar color;
  cv::Scalar highlight;  // upper-half cap colour, when `shaded`
  bool shaded = false;
  double range = 0.0;
  double surface = 0.0;  // caustics weight 0..255
  int group = 0;  // which object (0 diver, 1 plant, then fish, then kelp stalks): blurred together;
                  // -1: static, not blurred
};

class Distractors {
 public:
  static constexpr int kFishSlots = 4, kMaxKelp = 8;
  // Blur groups: 0 the diver, 1 the plant, then the fish, the kelp stalks, and the buddy last.
  static constexpr int kBuddyGroup = 2 + kFishSlots + kMaxKelp;
  static constexpr int kGroups = kBuddyGroup + 1;

  void Configure(const SceneConfig &config, const SceneLayout &layout, double half_view,
                 double aspect);
  // Appends this frame's plant, kelp and fish solids to `out` (storage reused from `*used` on).
  // Ranges (shading, drawing order) are from `eye`, the camera's position.
  void Build(double t, const WaterOptics &optics, const Vec3 &eye, std::vector<Drawable> *out,
             size_t *used) const;
  // Where kelp stalk `i` has its root and its tip at time t (world), for tests.
  size_t kelp_count() const { return kelp_.size(); }
  void KelpEnds(size_t i, double t, Vec3 *root, Vec3 *tip) const;
  // Marine snow, drawn last (in front of everything at its range it is so small it hardly
  // matters): bright specks, the near ones big, soft and faint.
  void DrawSnow(double t, const SceneCamera &cam, const WaterOptics &optics, cv::Mat &rgb) const;

 private:
  struct Frond {
    double dx, dz, length, width, lean, phase, gain;
  };
  struct Stalk {
    Vec3 root;
    double length, width, lean, gain;
  };
  struct FishSlot {
    double period, offset;
  };
  struct Particle {
    Vec3 p0, v;
    float size, bright;
  };
  SceneConfig config_;
  SceneLayout layout_;
  double half_view_ = 0.7, aspect_ = 1.5;
  Vec3 plant_root_;
  Albedo plant_albedo_{0.2f, 0.22f, 0.06f};
  std::vector<Frond> fronds_;
  SmoothSignal plant_wander_;
  double SwayPhase(double t) const;
  // The stalk's segment joints at time t into `joints` (kKelpSegments + 1 points).
  void KelpJoints(const Stalk &s, double t, Vec3 *joints) const;
  std::vector<Stalk> kelp_;
  std::vector<FishSlot> fish_;
  std::vector<Particle> snow_;
  Vec3 current_;
};

}  // namespace divertrack
